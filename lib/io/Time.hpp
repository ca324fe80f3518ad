#pragma once
// A case's time, as OpenFOAM's Time: the clock (Δt, the step index and the time) and the schedule of
// system/controlDict (from when to when, when to write).  One object, owned by whoever runs the flow
// (a FlowCase, a test), is stepped by the solver and read by the runner, so that the solver's step
// times, the steps to run, the write steps and the folder names all come from the same numbers.
#include <algorithm>
#include <cmath>
#include <string>

#include "core/Error.hpp"

namespace dfdrl {

class Dictionary;

class Time {
public:
    /// A clock at time 0, step 0, stepping by deltaT, with the default schedule (tests).
    explicit Time(double deltaT);
    /// controlDict's deltaT and schedule; errors name file:line:key.  The clock is at 0 until the case
    /// sets its start time.
    static Time read(const Dictionary& controlDict);

    // The clock.  The step times are origin + index Δt, not a running sum, so that a restart (or a
    // restored state) evaluates time-dependent conditions at the same times, to the bit, as the run
    // that wrote it.
    double value() const { return value_; }
    long timeIndex() const { return index_; }
    double deltaT() const { return deltaT_; }
    /// tⁿ⁺¹, where the step being taken evaluates its boundary conditions.
    double nextValue() const { return origin_ + static_cast<double>(index_ + 1) * deltaT_; }
    /// The clock at time t, step `index` (a start, a restored state).
    void setTime(double t, long index);
    /// One step on: the solver's, at the end of each time step.
    void increment() {
        ++index_;
        value_ = origin_ + static_cast<double>(index_) * deltaT_;
    }
    /// The index of the step nearest to time t (a start time's).
    long nearestIndex(double t) const { return std::lround(t / deltaT_); }
    /// n Δt: step n's time counted from 0, the same in a run and in its restart (whose clock starts at
    /// the time folder's rounded name).
    double stepTime(long index) const { return static_cast<double>(index) * deltaT_; }

    // The schedule (docs/case-format.md, system/controlDict).
    const std::string& startFrom() const { return startFrom_; } // startTime | latestTime
    double startTime() const { return startTime_; }             // controlDict's, for startFrom startTime
    double endTime() const { return endTime_; }
    double writeInterval() const { return writeInterval_; } // simulated time between written time folders
    int reportInterval() const { return reportInterval_; }  // steps between progress lines
    int timePrecision() const { return timePrecision_; }    // significant digits of time folder names
    const std::string& stopAt() const { return stopAt_; }   // endTime | steadyState
    double steadyTolerance() const { return steadyTolerance_; }

    /// Steps from now to endTime (0 past it).
    long stepsToEnd() const { return std::max(0L, std::lround((endTime_ - value_) / deltaT_)); }
    /// Steps between written times: writeInterval / Δt, at least 1.
    long writeEvery() const { return std::max(1L, std::lround(writeInterval_ / deltaT_)); }
    /// The current step is a writeInterval's (a run also writes its last step and a steady one).
    bool isWriteStep() const { return index_ % writeEvery() == 0; }
    /// stopAt steadyState, and the flow's max |∂u/∂t| / max |u| (1/time) at or below the tolerance.
    bool isSteady(double velocityRate) const {
        return stopAt_ == "steadyState" && velocityRate <= steadyTolerance_;
    }
    /// The time folder name of now, or of time t (timePrecision significant digits).
    std::string timeName() const { return timeName(value_); }
    std::string timeName(double t) const;

    /// Refuses (at controlDict's deltaT) a run from startTime to endTime of more steps than a long
    /// counts, or where t + Δt == t: a typo.
    void checkStepCount(double startTime) const;
    /// Refuses (at controlDict's timePrecision) a precision too small to tell the write times of a run
    /// from startTime apart (a later time would replace an earlier folder, or the start time's).
    void checkTimePrecision(double startTime) const;

private:
    double deltaT_;
    double value_ = 0.0;
    long index_ = 0;
    double origin_ = 0.0; // the step times are origin_ + index_ Δt

    std::string startFrom_ = "latestTime";
    double startTime_ = 0.0;
    double endTime_ = 1.0;
    double writeInterval_ = 1.0;
    int reportInterval_ = 100;
    int timePrecision_ = 8;
    std::string stopAt_ = "endTime"; // steadyState: at endTime or as soon as the flow is steady
    double steadyTolerance_ = 1e-6;
    SourceLocation deltaTLocation_, timePrecisionLocation_; // for the checks, made after reading
};

/// interval / Δt, when that is a whole number of at least 1 (to 1e-6); InputError at `where`, naming the
/// interval `name`, otherwise.
int wholeTimeSteps(double interval, double deltaT, const std::string& name, const SourceLocation& where);

} // namespace dfdrl
