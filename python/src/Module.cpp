// dfdrl's C++ core for Python (docs/python.md): the flow-control environment of a case, several of
// them stepped side by side, and trained policies.  The Gymnasium-shaped classes are in
// python/dfdrl/__init__.py; this file only converts between Eigen and NumPy and releases the GIL
// while the flows step, so that Python threads (and the side-by-side flows) run meanwhile.
#include <memory>
#include <optional>
#include <thread>
#include <vector>

#include <pybind11/eigen.h>
#include <pybind11/pybind11.h>
#include <pybind11/stl.h>
#include <pybind11/stl/filesystem.h>

#include "core/Error.hpp"
#include "core/Version.hpp"
#include "drl/FlowControlEnvironment.hpp"
#include "rl/AgentProperties.hpp"
#include "rl/Checkpoint.hpp"
#include "rl/PolicyExport.hpp"

namespace py = pybind11;
using namespace dfdrl;

namespace {

py::dict toDict(const std::map<std::string, double>& info) {
    py::dict d;
    for (const auto& [key, value] : info)
        d[py::str(key)] = value;
    return d;
}

/// The environments of one case side by side (one for FlowEnv), each a FlowControlEnvironment as
/// dfTrain builds them, with the state lifting of the case's agentProperties when asked for: one
/// history per environment and one set of statistics, as in training (rl/StateLifter.hpp).
class Environments {
public:
    Environments(const std::filesystem::path& caseDir, int count, bool lift) {
        if (count < 1)
            throw InputError(fmt::format("the number of environments must be at least 1, not {}", count));
        for (int i = 0; i < count; ++i)
            envs_.push_back(std::make_unique<FlowControlEnvironment>(caseDir));
        if (lift) {
            const auto properties = rl::AgentProperties::readFile(caseDir / "constant" / "agentProperties");
            lifter_.emplace(envs_.front()->observationSize(), envs_.front()->actionSize(), properties.lifter);
            lifter_->setStreams(count);
        }
        lastActions_.assign(count, Eigen::VectorXd::Zero(actionSize()));
    }

    int count() const { return static_cast<int>(envs_.size()); }
    int sensorCount() const { return envs_.front()->observationSize(); }
    int observationSize() const { return lifter_ ? lifter_->stateSize() : sensorCount(); }
    int actionSize() const { return envs_.front()->actionSize(); }
    Eigen::VectorXd actionScale() const { return envs_.front()->actionScale(); }
    double baselineDrag() const { return envs_.front()->baselineDrag(); }
    double initialTime() const { return envs_.front()->initialTime(); }
    int stepsPerAction() const { return envs_.front()->stepsPerAction(); }
    int actionsPerEpisode() const { return envs_.front()->settings().actionsPerEpisode; }
    std::vector<std::string> describe() const {
        std::vector<std::string> lines = envs_.front()->describe();
        if (lifter_)
            lines.push_back("state: " + lifter_->describe());
        return lines;
    }

    /// Row i: environment i's first observation (its seed: seeds[i], or none).
    Eigen::MatrixXd reset(const std::vector<std::optional<std::uint64_t>>& seeds) {
        std::vector<Eigen::VectorXd> first(count());
        runEach([&](int i) { first[i] = envs_[i]->reset(seeds[i]); });
        Eigen::MatrixXd obs(count(), observationSize());
        for (int i = 0; i < count(); ++i) {
            lastActions_[i].setZero();
            obs.row(i) = lifter_ ? lifter_->reset(first[i], i) : first[i];
        }
        return obs;
    }

    /// Row i of `actions` to environment i (agent units, [-1, 1]; clipped and scaled as in dfTrain).
    std::vector<rl::StepResult> step(const Eigen::MatrixXd& actions) {
        if (actions.rows() != count() || actions.cols() != actionSize())
            throw InputError(
                fmt::format("the actions must be {} × {} (environments × action size), not {} × {}", count(),
                            actionSize(), actions.rows(), actions.cols()));
        std::vector<rl::StepResult> results(count());
        {
            py::gil_scoped_release free;
            runEach([&](int i) { results[i] = envs_[i]->step(actions.row(i).transpose()); });
        }
        for (int i = 0; i < count(); ++i) {
            // The lifter's action columns hold what the agent asked for, clipped as the flow got it.
            lastActions_[i] = actions.row(i).transpose().cwiseMax(-1.0).cwiseMin(1.0);
            if (lifter_)
                results[i].observation = lifter_->push(results[i].observation, lastActions_[i], i);
        }
        return results;
    }

    void freezeStatistics(bool frozen) {
        if (lifter_)
            lifter_->setFrozen(frozen);
    }

private:
    /// f(i) for every environment, each in a thread of its own (the first on this one), as dfTrain.
    template <class F> void runEach(F&& f) {
        std::vector<std::exception_ptr> errors(count());
        auto guarded = [&](int i) {
            try {
                f(i);
            } catch (...) {
                errors[i] = std::current_exception();
            }
        };
        std::vector<std::thread> threads;
        for (int i = 1; i < count(); ++i)
            threads.emplace_back(guarded, i);
        guarded(0);
        for (auto& t : threads)
            t.join();
        for (const auto& e : errors)
            if (e)
                std::rethrow_exception(e);
    }

    std::vector<std::unique_ptr<FlowControlEnvironment>> envs_;
    std::optional<rl::StateLifter> lifter_;
    std::vector<Eigen::VectorXd> lastActions_;
};

py::tuple stepTuple(const std::vector<rl::StepResult>& results, int observationSize) {
    const auto n = static_cast<Eigen::Index>(results.size());
    Eigen::MatrixXd obs(n, observationSize);
    Eigen::VectorXd reward(n);
    std::vector<bool> terminated(n), truncated(n);
    py::list infos;
    for (Eigen::Index i = 0; i < n; ++i) {
        obs.row(i) = results[i].observation;
        reward[i] = results[i].reward;
        terminated[i] = results[i].terminated;
        truncated[i] = results[i].truncated;
        infos.append(toDict(results[i].info));
    }
    // Moved, the two arrays become NumPy's without a copy (pybind11 hands them over with a capsule).
    return py::make_tuple(std::move(obs), std::move(reward), terminated, truncated, infos);
}

/// A policy file run as dfEval runs it: its lifter, with the statistics it was trained with (frozen),
/// turns the sensor readings into states, and the action is the deterministic tanh(mu).
struct Controller {
    explicit Controller(const std::filesystem::path& file) : policy(rl::readPolicy(file)) {
        policy.lifter.setFrozen(true);
    }
    /// The first action of an episode, from its first observation.
    Eigen::VectorXd reset(const Eigen::VectorXd& observation) {
        check(observation);
        return decide(policy.lifter.reset(observation));
    }
    /// The next action, from the observation that followed the last one.
    Eigen::VectorXd act(const Eigen::VectorXd& observation) {
        check(observation);
        if (last.size() == 0)
            throw InputError(
                "Controller.act before Controller.reset: an episode starts with reset(observation)");
        return decide(policy.lifter.push(observation, last));
    }

    rl::Policy policy;
    Eigen::VectorXd last;

private:
    void check(const Eigen::VectorXd& observation) const {
        if (observation.size() != policy.observationSize())
            throw InputError(fmt::format("the policy reads {} sensors, not {}", policy.observationSize(),
                                         observation.size()));
    }
    Eigen::VectorXd decide(const Eigen::VectorXd& state) {
        last = policy.actor.deterministic(state.cast<rl::Real>()).col(0).cast<double>();
        return last;
    }
};

} // namespace

PYBIND11_MODULE(_dfdrl, m) {
    m.doc() =
        "dfdrl's C++ core: the flow-control environments of a case and trained policies (docs/python.md)";
    m.attr("__version__") = std::string(buildVersion());

    // Bad input raises Python's ValueError with the C++ message (file:line:key), I/O trouble OSError.
    py::register_exception<InputError>(m, "InputError", PyExc_ValueError);
    py::register_exception<IOError>(m, "IOError", PyExc_OSError);
    py::register_exception<MeshError>(m, "MeshError", PyExc_ValueError);
    py::register_exception<DivergenceError>(m, "DivergenceError", PyExc_RuntimeError);

    py::class_<Environments>(m, "Environments")
        .def(py::init<const std::filesystem::path&, int, bool>(), py::arg("case"), py::arg("count"),
             py::arg("lift"))
        .def_property_readonly("count", &Environments::count)
        .def_property_readonly("sensor_count", &Environments::sensorCount)
        .def_property_readonly("observation_size", &Environments::observationSize)
        .def_property_readonly("action_size", &Environments::actionSize)
        .def_property_readonly("action_scale", &Environments::actionScale)
        .def_property_readonly("baseline_drag", &Environments::baselineDrag)
        .def_property_readonly("initial_time", &Environments::initialTime)
        .def_property_readonly("steps_per_action", &Environments::stepsPerAction)
        .def_property_readonly("actions_per_episode", &Environments::actionsPerEpisode)
        .def("describe", &Environments::describe)
        .def("reset", &Environments::reset, py::arg("seeds"))
        .def(
            "step",
            [](Environments& e, const Eigen::MatrixXd& actions) {
                return stepTuple(e.step(actions), e.observationSize());
            },
            py::arg("actions"))
        .def("freeze_statistics", &Environments::freezeStatistics, py::arg("frozen"));

    py::class_<Controller>(m, "Controller")
        .def(py::init<const std::filesystem::path&>(), py::arg("file"))
        .def_property_readonly("observation_size",
                               [](const Controller& c) { return c.policy.observationSize(); })
        .def_property_readonly("action_size", [](const Controller& c) { return c.policy.actionSize(); })
        .def_property_readonly("state_size", [](const Controller& c) { return c.policy.lifter.stateSize(); })
        .def("reset", &Controller::reset, py::arg("observation"))
        .def("act", &Controller::act, py::arg("observation"))
        .def("describe", [](const Controller& c) { return c.policy.lifter.describe(); });

    m.def(
        "export_policy",
        [](const std::filesystem::path& policy, const std::filesystem::path& json) {
            if (!rl::isExportedPolicy(json))
                throw InputError(fmt::format("'{}': an exported policy's name ends in .json", json.string()));
            rl::exportPolicy(rl::readPolicy(policy), json);
        },
        py::arg("policy"), py::arg("json"),
        "Writes a policy file (or an export) as JSON + NumPy weights, as the policyExport application does.");
}
