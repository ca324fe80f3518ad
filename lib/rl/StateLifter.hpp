#pragma once
// Dynamic-feature lifting of the observation stream into the agent's state (the paper's S_t, §2.2, and
// Algorithm 1, S_t <- g({s_1..s_{t+1}} u {a_1..a_t})):
//
//         | alpha z(s_{t-M+1})   beta a_{t-M+1} |   M rows (history, default 30), oldest first;
//   S_t = |        ...                ...       |   i sensor columns, then j action columns
//         | alpha z(s_t)         beta a_t       |
//
// flattened row-major: S[r (i + j) + c] is row r (r = 0 the oldest, M - 1 the newest), column c (c < i a
// sensor, c >= i an action).  The paper writes M + 1 rows for "M backtracking steps" while its Table A2 and
// code use a 30 x 2 state; here M is the number of rows.  s_t is the observation after action a_t.
// z standardises each sensor column, in one of three ways (StateLifterSettings::standardisation):
//   window   over the M rows of the state itself: z(s) = (s - mean_M) / std_M (population std, a constant
//            column becomes 0), as the paper's code does (DRLinFluids' DF example fits sklearn's
//            StandardScaler to the 30-row window at every step).  Stationary by construction, nothing to
//            store, but it discards each sensor's level and amplitude; needs M >= 2.
//   running  with the running mean and sample standard deviation of every reading pushed (Welford, across
//            episodes and streams).  The replay buffer gets the *stored* state, whose sensor columns are the
//            raw readings, and the agent standardises with transform() when it samples a minibatch, so that
//            old and new transitions are always scaled alike (as SB3's VecNormalize with off-policy
//            algorithms); the state returned for acting is transform() of the stored one.
//   none     z(s) = s.
// With window and none the stored state is the state (transform() is the identity).  Frozen statistics
// (evaluation, deployment) no longer change.  The paper stresses per-sensor standardisation for surface
// pressures, whose fluctuations are small next to the wake's.
// "Vanilla" DRL (direct sensor feedback) is the same code with M = 1 and no action columns.
#include "rl/BinaryFile.hpp"

namespace dfdrl::rl {

enum class Standardisation { none, window, running };
/// "none", "window", "running"; and back (InputError listing the valid names).
std::string standardisationName(Standardisation s);
Standardisation standardisationFromName(const std::string& name);

/// Maps stored states (replay buffer) to the agent's: agent = scale .* (stored - shift), entry by entry.
/// Empty vectors are the identity.
struct StateTransform {
    Eigen::VectorXd shift, scale;

    bool identity() const { return shift.size() == 0; }
    Eigen::VectorXd apply(const Eigen::Ref<const Eigen::VectorXd>& stored) const;
};

struct StateLifterSettings {
    int history = 30;                                           // M, rows of the lifted state
    double sensorScale = 1.0;                                   // alpha
    double actionScale = 1.0;                                   // beta
    bool includeActions = true;                                 // the j action columns
    Standardisation standardisation = Standardisation::running; // z

    /// M = 1, no action columns: the state is the (standardised, scaled) current observation.
    static StateLifterSettings vanilla();
};

class StateLifter {
public:
    StateLifter(int nSensors, int nActions, const StateLifterSettings& settings = {});

    int nSensors() const { return static_cast<int>(mean_.size()); }
    int nActions() const { return nActions_; }
    int nColumns() const { return nSensors() + (settings_.includeActions ? nActions_ : 0); }
    int stateSize() const { return settings_.history * nColumns(); }
    const StateLifterSettings& settings() const { return settings_; }

    /// Several environments side by side: one history per stream, one set of statistics for all, so that
    /// every environment's states are scaled alike.  Resets every history (they belong to episodes).
    void setStreams(int n);
    int nStreams() const { return static_cast<int>(histories_.size()); }

    /// Starts an episode of `stream`: every row holds the first reading, the actions are zero.  Returns the
    /// state.
    Eigen::VectorXd reset(const Eigen::Ref<const Eigen::VectorXd>& firstObservation, int stream = 0);
    /// Appends the observation that followed `lastAction` (agent side, in [-1, 1]); returns the state.
    Eigen::VectorXd push(const Eigen::Ref<const Eigen::VectorXd>& observation,
                         const Eigen::Ref<const Eigen::VectorXd>& lastAction, int stream = 0);
    /// The current state of `stream` (as last returned, with the current statistics).
    Eigen::VectorXd state(int stream = 0) const;
    /// What the replay buffer stores for the current state of `stream`: transform().apply() of it is state().
    Eigen::VectorXd storedState(int stream = 0) const;
    /// Stored state -> state with the current statistics (the identity unless running).
    StateTransform transform() const;
    void setFrozen(bool frozen) { frozen_ = frozen; }
    bool frozen() const { return frozen_; }
    long nReadings() const { return count_; }
    const Eigen::VectorXd& mean() const { return mean_; }
    /// Sample standard deviation per sensor (1 while fewer than two readings).
    Eigen::VectorXd standardDeviation() const;
    /// Welford's sums of squared deviations from the mean: standardDeviation() = sqrt(m2 / (count − 1)).
    const Eigen::VectorXd& sumOfSquaredDeviations() const { return m2_; }
    /// A lifter with these statistics (nReadings(), mean(), sumOfSquaredDeviations() of another), e.g. one
    /// read back from an exported policy (rl/PolicyExport.hpp); InputError for sizes that do not fit.
    static StateLifter withStatistics(int nSensors, int nActions, const StateLifterSettings& settings,
                                      long count, const Eigen::VectorXd& mean, const Eigen::VectorXd& m2);

    /// Settings, sizes and statistics; the history belongs to an episode and starts again at reset().
    void write(BinaryWriter& out) const;
    /// Reads what write() wrote, or a lifter written before the standardisation modes (whose running
    /// statistics were baked into the stored states: legacyStandardised() is then true; it acts as running).
    static StateLifter read(BinaryReader& in);
    bool legacyStandardised() const { return legacy_; }
    /// Same sensors, actions, state layout and standardisation (the scales may differ).
    bool sameLayout(const StateLifter& other) const;
    /// "3 sensors, 1 action, 30 history rows, state size 120", for messages.
    std::string describe() const;

private:
    void record(const Eigen::Ref<const Eigen::VectorXd>& observation);
    /// 1 / sigma per sensor with a guard for constant sensors (running).
    Eigen::VectorXd inverseStandardDeviation() const;

    StateLifterSettings settings_;
    int nActions_;
    // Per stream, the last M raw readings and actions as a ring of rows; row `newest` is the latest.
    struct History {
        Eigen::MatrixXd sensors, actions;
        int newest = 0;
    };
    History& history(int stream);
    const History& history(int stream) const;
    std::vector<History> histories_;
    bool frozen_ = false;
    bool legacy_ = false;
    long count_ = 0;
    Eigen::VectorXd mean_, m2_; // Welford: mean and sum of squared deviations
};

} // namespace dfdrl::rl
