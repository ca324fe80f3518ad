#pragma once
// A file of a test's own under the build tree (build/tests/<folder>/<name>), its folder made.
#include <filesystem>
#include <string>

namespace dfdrl::test {

inline std::filesystem::path scratchFile(const std::string& folder, const std::string& name) {
    const std::filesystem::path dir = std::filesystem::path(DFDRL_BINARY_DIR) / "tests" / folder;
    std::filesystem::create_directories(dir);
    return dir / name;
}

} // namespace dfdrl::test
