#include "io/Time.hpp"

#include "io/CaseDirectory.hpp"
#include "io/Dictionary.hpp"

namespace dfdrl {

namespace {

const double maxSteps = 1e12; // time steps of a run: a year at 30 000 steps per second

} // namespace

Time::Time(double deltaT) : deltaT_(deltaT) {}

Time Time::read(const Dictionary& d) {
    Time t(0.0); // deltaT last, after the schedule (the order its errors come in)
    d.getOr<std::string>("application", "");
    t.startFrom_ = d.getChoiceOr("startFrom", t.startFrom_, {"startTime", "latestTime"});
    t.startTime_ = d.getOr<double>("startTime", 0.0);
    t.endTime_ = d.get<double>("endTime");
    if (!(t.endTime_ > t.startTime_))
        throw d.error("endTime",
                      fmt::format("endTime {:g} must be after startTime {:g}", t.endTime_, t.startTime_));
    t.writeInterval_ = d.getInRange("writeInterval", 0.0, 1e300);
    t.reportInterval_ = d.getAtLeastOr<int>("reportInterval", t.reportInterval_, 1);
    t.timePrecision_ = d.getAtLeastOr<int>("timePrecision", t.timePrecision_, 1);
    t.stopAt_ = d.getChoiceOr("stopAt", t.stopAt_, {"endTime", "steadyState"});
    if (const auto steady = d.optionalSubDict("steadyState")) {
        t.steadyTolerance_ = steady->getInRange("tolerance", 1e-300, 1e300);
        steady->checkAllRead();
    }
    t.deltaT_ = d.getInRange("deltaT", 1e-300, 1e300);
    t.deltaTLocation_ = d.location("deltaT");
    t.timePrecisionLocation_ = d.location("timePrecision");
    return t;
}

void Time::setTime(double t, long index) {
    value_ = t;
    index_ = index;
    origin_ = t - static_cast<double>(index) * deltaT_;
    if (std::abs(origin_) <= 1e-9 * deltaT_)
        origin_ = 0.0;
}

std::string Time::timeName(double t) const {
    return CaseDirectory::timeName(t, timePrecision_);
}

void Time::checkStepCount(double startTime) const {
    if (!(std::max(std::abs(startTime), std::abs(endTime_)) / deltaT_ <= maxSteps))
        throw InputError(deltaTLocation_, fmt::format("deltaT {:g} makes more than {:g} steps from time 0 to "
                                                      "endTime {:g}",
                                                      deltaT_, maxSteps, endTime_));
}

void Time::checkTimePrecision(double startTime) const {
    // Consecutive names are compared up front.
    const long first = nearestIndex(startTime);
    const long last = first + std::max(0L, std::lround((endTime_ - startTime) / deltaT_));
    const long every = writeEvery();
    double previous = startTime;
    for (long i = (first / every + 1) * every, index = first; index < last; i += every) {
        index = std::min(i, last); // the last step is always written
        const double time = startTime + static_cast<double>(index - first) * deltaT_;
        const std::string name = timeName(time);
        if (name == timeName(previous))
            throw InputError(timePrecisionLocation_,
                             fmt::format("{} significant digits cannot tell the times {:.10g} and {:.10g} "
                                         "apart (both would be the folder '{}', the later replacing the "
                                         "earlier): raise timePrecision",
                                         timePrecision_, previous, time, name));
        previous = time;
    }
}

int wholeTimeSteps(double interval, double deltaT, const std::string& name, const SourceLocation& where) {
    const double ratio = interval / deltaT;
    const long steps = std::lround(ratio);
    if (steps < 1 || std::abs(ratio - static_cast<double>(steps)) > 1e-6 * ratio)
        throw InputError(where, fmt::format("{} {:g} is not a whole number of time steps of {:g}", name,
                                            interval, deltaT));
    return static_cast<int>(steps);
}

} // namespace dfdrl
