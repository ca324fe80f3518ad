#pragma once
// Console output.  Applications print through these so that a test can silence them.
#include <fmt/format.h>
#include <string>

namespace dfdrl::log {

enum class Level { quiet, normal, verbose };
void setLevel(Level level);
Level level();

void writeLine(const std::string& line);    // stdout, at Level::normal
void writeWarning(const std::string& line); // stderr, always

template <class... T> void info(fmt::format_string<T...> f, T&&... args) {
    if (level() != Level::quiet)
        writeLine(fmt::format(f, std::forward<T>(args)...));
}

template <class... T> void warning(fmt::format_string<T...> f, T&&... args) {
    writeWarning(fmt::format(f, std::forward<T>(args)...));
}

} // namespace dfdrl::log
