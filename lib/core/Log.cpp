#include "core/Log.hpp"
#include "core/Timer.hpp"

#include <algorithm>
#include <atomic>
#include <cmath>
#include <cstdio>

namespace dfdrl {

namespace {
std::atomic<log::Level> currentLevel{log::Level::normal};
const auto programStart = std::chrono::steady_clock::now();
} // namespace

double wallTime() {
    return std::chrono::duration<double>(std::chrono::steady_clock::now() - programStart).count();
}

namespace log {
void setLevel(Level l) {
    currentLevel = l;
}
Level level() {
    return currentLevel;
}
void writeLine(const std::string& line) {
    std::fputs(line.c_str(), stdout);
    std::fputc('\n', stdout);
    std::fflush(stdout);
}
void writeWarning(const std::string& line) {
    std::fputs(("Warning: " + line + "\n").c_str(), stderr);
}
} // namespace log

std::string formatDuration(double seconds) {
    const long s = std::lround(std::max(0.0, seconds));
    return s >= 3600 ? fmt::format("{}h{:02d}m", s / 3600, (s / 60) % 60)
                     : fmt::format("{}m{:02d}s", s / 60, s % 60);
}

} // namespace dfdrl
