#pragma once
// The cylinder as an RL environment (paper §2.1, §3.2–3.3), in the shape of Gymnasium's Env
// (rl/Environment.hpp):
//
//   FlowControlEnvironment env(caseDir);
//   Eigen::VectorXd s = env.reset();               // the stored developed flow, bit for bit
//   rl::StepResult r = env.step(a);                // a in [−1, 1]^n: actuator k at a_k · maxAmplitude_k
//   // r.observation: the sensor readings at the end of the action period
//   // r.reward: C_D,baseline − ⟨C_D⟩_T − w |⟨C_L⟩_T| over the last T: the action period, or
//   //           rewardWindow (control/Reward.hpp)
//   // r.info: Cd, Cl, ClSquared, ClAbs (means over the period's time steps), time, and per
//   //         actuator its amplitude and report at the end (Actuators::addInfo: `amplitude`
//   //         and `Qstar`, jet1's, for the paper's jets alone; `amplitude_<name>`, `Qstar_<name>`,
//   //         ... for several)
//   // r.truncated after actionsPerEpisode actions
//
// The case is a normal case folder: mesh, fields, a stored uncontrolled state (a time folder
// written by cylinderFoamDRL) and its force history, constant/sensorProperties (the layout,
// postProcessing/SensorLayout.hpp) and constant/controlProperties with `actuation` or
// `actuators` (control/Actuators.hpp; one action component per actuator) and
//
//   environment:
//     initialTime: 20          # the stored developed state to reset to (default: latest time)
//     actionsPerEpisode: 100
//     liftWeight: 0.1          # w of the reward
//     rewardWindow: 0.025      # T of the reward's means ⟨·⟩_T: the last T of simulated time, a whole
//                              # number of steps (default: actionInterval, the paper's).  A T longer
//                              # than an action reaches back into the previous actions, and at an
//                              # episode's start into the stored run's forces before initialTime.
//     baselineWindow: 2        # C_D,baseline: mean C_D of the stored run over whole lift
//                              # periods in [initialTime − window, initialTime]
//
// The environment writes nothing into the case: its function objects are off, and the forces
// for the reward are computed from controlDict's forceCoeffs settings.  Every environment owns
// its flow, actuators and sensors, so several can step side by side in threads.
#include <filesystem>
#include <optional>

#include "control/Actuators.hpp"
#include "control/Reward.hpp"
#include "postProcessing/SensorLayout.hpp"
#include "rl/Environment.hpp"
#include "run/FlowCase.hpp"

namespace dfdrl {

struct EnvironmentSettings {
    std::optional<double> initialTime; // none: the case's latest time
    int actionsPerEpisode = 100;
    double liftWeight = 0.1;
    double baselineWindow = 2.0;
    SourceLocation baselineWindowLocation; // for the error when the stored run is shorter
    std::optional<double> rewardWindow;    // none: the action interval
    SourceLocation rewardWindowLocation;

    static EnvironmentSettings read(const Dictionary& d);
};

/// The `environment` and the actuators' entries of the case's constant/controlProperties (all
/// optional; `controller` is cylinderFoamDRL's and ignored).
std::pair<EnvironmentSettings, ActuationSettings>
readEnvironmentProperties(const std::filesystem::path& caseDir);

class FlowControlEnvironment : public rl::Environment {
public:
    /// Reads the case (see above); errors name file:line:key.
    explicit FlowControlEnvironment(const std::filesystem::path& caseDir);
    /// The same, with the two settings already read (from constant/controlProperties).
    FlowControlEnvironment(const std::filesystem::path& caseDir, const EnvironmentSettings& settings,
                           const ActuationSettings& actuation);

    int observationSize() const override { return static_cast<int>(sensors_.nReadings()); }
    int actionSize() const override { return actuators_.size(); }
    Eigen::VectorXd actionScale() const override;

    const EnvironmentSettings& settings() const { return settings_; }
    const ActuationSettings& actuation() const { return actuation_; }
    const Actuators& actuators() const { return actuators_; }
    int stepsPerAction() const { return stepsPerAction_; }
    /// The time steps whose forces the reward averages (rewardWindow / Δt).
    int rewardSamples() const { return rewardSamples_; }
    double baselineDrag() const { return reward_.baselineCd; }
    double initialTime() const { return initial_.time; }
    const SensorArray& sensors() const { return sensors_; }
    const FlowCase& flowCase() const { return case_; }
    /// One line each, for banners.
    std::vector<std::string> describe() const;

private:
    FlowControlEnvironment(const std::filesystem::path& caseDir,
                           const std::pair<EnvironmentSettings, ActuationSettings>& settings)
        : FlowControlEnvironment(caseDir, settings.first, settings.second) {}
    Eigen::VectorXd resetEpisode(std::optional<std::uint64_t> seed) override;
    rl::StepResult stepPhysical(const Eigen::VectorXd& action) override;
    ForceCoefficients forces() const;
    Eigen::VectorXd observe() const;
    /// The last rewardSamples_ samples of C_D and C_L of the stored run up to initialTime, InputError
    /// naming the force file when it has fewer or they are not one per time step.
    void keepStoredSamples(const ForceHistory& history);
    /// Appends this action's samples to the reward's window, drops those older than it, and rewards it.
    double rewardOverWindow();

    EnvironmentSettings settings_;
    ActuationSettings actuation_;
    FlowCase case_;
    Actuators actuators_;
    int stepsPerAction_;
    int rewardSamples_;
    SensorArray sensors_;
    ForceCoeffsSettings forceSettings_;
    std::vector<Label> forcePatches_;
    RewardSettings reward_;
    FlowState initial_;
    Eigen::VectorXd initialAmplitudes_;
    int actions_ = 0;
    std::vector<double> cd_, cl_;             // the current action period's samples
    std::vector<double> storedCd_, storedCl_; // the reward window's start at a reset: the stored run's
    std::vector<double> windowCd_, windowCl_; // the reward's window, oldest first
};

} // namespace dfdrl
