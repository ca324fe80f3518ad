// What the Python module's tests compare with (tests/python/moduleTest.py): an episode of a case's
// FlowControlEnvironment driven from C++ as dfTrain drives it, every number printed exactly.
//
//   pythonEnvironmentReference episode CASE STATE SEED A1 A2 ...
//       STATE sensors: the readings; agent: the state of constant/agentProperties' lifter (reset
//       with the first reading, then pushed with each reading and the action before it).  Prints
//       the first observation, then per action: reward, truncated, the observation.
//   pythonEnvironmentReference policy CASE FILE SEED ACTIONS
//       Writes a policy file FILE with a freshly initialised actor (the case's networks, seeded) and
//       the case's lifter, then runs it deterministically for ACTIONS actions as dfEval does and
//       prints each action.
#include <cstdio>
#include <string>

#include "drl/FlowControlEnvironment.hpp"
#include "rl/AgentProperties.hpp"
#include "rl/Checkpoint.hpp"

using namespace dfdrl;

namespace {
void print(const Eigen::VectorXd& v) {
    for (Eigen::Index i = 0; i < v.size(); ++i)
        std::printf("%s%.17g", i ? " " : "", v[i]);
    std::printf("\n");
}

rl::StateLifter caseLifter(const std::string& caseDir, const FlowControlEnvironment& env) {
    const auto properties = rl::AgentProperties::readFile(caseDir + "/constant/agentProperties");
    return rl::StateLifter(env.observationSize(), env.actionSize(), properties.lifter);
}

int episode(int argc, char** argv) {
    const std::string caseDir = argv[2], state = argv[3];
    FlowControlEnvironment env(caseDir);
    rl::StateLifter lifter = caseLifter(caseDir, env);
    const bool lift = state == "agent";
    Eigen::VectorXd obs = env.reset(std::stoull(argv[4]));
    print(lift ? lifter.reset(obs) : obs);
    for (int k = 5; k < argc; ++k) {
        const Eigen::VectorXd action = Eigen::VectorXd::Constant(1, std::stod(argv[k]));
        const rl::StepResult r = env.step(action);
        std::printf("%.17g %d\n", r.reward, r.truncated ? 1 : 0);
        print(lift ? lifter.push(r.observation, action.cwiseMax(-1.0).cwiseMin(1.0)) : r.observation);
    }
    return 0;
}

int policy(char** argv) {
    const std::string caseDir = argv[2], file = argv[3];
    FlowControlEnvironment env(caseDir);
    rl::StateLifter lifter = caseLifter(caseDir, env);
    const auto properties = rl::AgentProperties::readFile(caseDir + "/constant/agentProperties");
    rl::Rng rng(std::stoull(argv[4]));
    rl::GaussianActor<rl::Real> actor(lifter.stateSize(), env.actionSize(), properties.sac.actorHidden, rng);
    rl::writePolicy(file, actor, lifter);
    lifter.setFrozen(true);
    Eigen::VectorXd state = lifter.reset(env.reset(0));
    for (int k = 0; k < std::stoi(argv[5]); ++k) {
        const Eigen::VectorXd action = actor.deterministic(state.cast<rl::Real>()).col(0).cast<double>();
        print(action);
        state = lifter.push(env.step(action).observation, action);
    }
    return 0;
}
} // namespace

int main(int argc, char** argv) {
    const std::string mode = argc > 1 ? argv[1] : "";
    if (mode == "episode" && argc >= 5)
        return episode(argc, argv);
    if (mode == "policy" && argc == 6)
        return policy(argv);
    std::fprintf(
        stderr, "usage: pythonEnvironmentReference episode CASE STATE SEED A... | policy CASE FILE SEED N\n");
    return 2;
}
