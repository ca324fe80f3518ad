#pragma once
// Wall-clock stopwatches, one per phase of an algorithm (as in MFEM's Navier miniapp).
#include <chrono>
#include <map>
#include <string>

namespace dfdrl {

class Stopwatch {
public:
    void start() { t0_ = Clock::now(); }
    void stop() {
        total_ += std::chrono::duration<double>(Clock::now() - t0_).count();
        ++count_;
    }
    double seconds() const { return total_; }
    long count() const { return count_; }

private:
    using Clock = std::chrono::steady_clock;
    Clock::time_point t0_{};
    double total_ = 0.0;
    long count_ = 0;
};

/// Named stopwatches; ScopedTimer adds the lifetime of a scope to one of them.
class PhaseTimers {
public:
    Stopwatch& operator[](const std::string& phase) { return watches_[phase]; }
    const std::map<std::string, Stopwatch>& all() const { return watches_; }

private:
    std::map<std::string, Stopwatch> watches_;
};

class ScopedTimer {
public:
    explicit ScopedTimer(Stopwatch& w) : w_(w) { w_.start(); }
    ~ScopedTimer() { w_.stop(); }
    ScopedTimer(const ScopedTimer&) = delete;
    ScopedTimer& operator=(const ScopedTimer&) = delete;

private:
    Stopwatch& w_;
};

double wallTime(); // seconds since an arbitrary start, for ETAs and banners
/// A duration for progress lines: "4m07s", "1h02m".
std::string formatDuration(double seconds);

} // namespace dfdrl
