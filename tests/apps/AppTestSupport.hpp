#pragma once
// Running the built applications from tests, and editing copies of case files.
#include <array>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <regex>
#include <sstream>
#include <string>

namespace dfdrl::test {

inline const std::filesystem::path binDir = std::filesystem::path(DFDRL_BINARY_DIR) / "bin";
inline const std::filesystem::path re100Tutorial =
    std::filesystem::path(DFDRL_SOURCE_DIR) / "tutorials/cylinder2D/Re100";

struct RunResult {
    int status;
    std::string output; // stdout and stderr
};

/// Runs a shell command and collects its output and exit status.
inline RunResult run(const std::string& command) {
    RunResult r{0, ""};
    FILE* p = popen((command + " 2>&1").c_str(), "r");
    std::array<char, 4096> buf{};
    while (fgets(buf.data(), buf.size(), p))
        r.output += buf.data();
    r.status = pclose(p);
    return r;
}

inline std::string readFile(const std::filesystem::path& f) {
    std::ifstream in(f);
    std::stringstream ss;
    ss << in.rdbuf();
    return ss.str();
}

/// Replaces every match of the regular expression `pattern` in the file.
inline void substituteInFile(const std::filesystem::path& f, const std::string& pattern,
                             const std::string& replacement) {
    const std::string text = std::regex_replace(readFile(f), std::regex(pattern), replacement);
    std::ofstream(f) << text;
}

/// Makes the cylinder wall of the field file `U` (0/U or a time folder's) a rotatingWallVelocity at
/// rest about the cylinder's axis, following the signal `omega`: a noSlip wall until an actuator turns it.
inline void makeCylinderRotate(const std::filesystem::path& U) {
    substituteInFile(U, "(cylinder\\s*\\{\\s*)type\\s+noSlip;",
                     "$1type rotatingWallVelocity; origin (0.2 0.2 0); axis (0 0 1); omega 0; signal omega;");
}

/// The actuators of the coarse tutorial with its cylinder turning (makeCylinderRotate): the jets and the
/// rotation, in constant/controlProperties' words, to replace its `actuation` entry with.
inline const char* jetsAndRotation = "actuators:\n"
                                     "  - name: jets\n"
                                     "    signal: jet\n"
                                     "    maxAmplitude: 1.5\n"
                                     "  - name: rotation\n"
                                     "    signal: omega\n"
                                     "    maxAmplitude: 20    # [rad/s]: the wall at ωD/2 = 1 = Ū\n"
                                     "actionInterval: 0.025\n";

/// Replaces the `actuation` entry of a tutorial copy's constant/controlProperties with `actuators`.
inline void replaceActuation(const std::filesystem::path& caseDir, const std::string& actuators) {
    substituteInFile(caseDir / "constant/controlProperties", "actuation:\n(  .*\n){4}", actuators);
}

/// A copy of the Re100 tutorial in the temporary folder, meshed with the coarse preset by
/// cylinderMesh, whose result goes to `mesher`.
inline std::filesystem::path coarseTutorialCopy(const std::string& name, RunResult& mesher) {
    const std::filesystem::path dir = std::filesystem::temp_directory_path() / ("dfdrl_" + name);
    std::filesystem::remove_all(dir);
    std::filesystem::copy(re100Tutorial, dir, std::filesystem::copy_options::recursive);
    run((dir / "Allclean").string()); // the tutorial may have been run in place
    substituteInFile(dir / "system/cylinderMeshDict", "preset: gridII", "preset: coarse");
    mesher = run((binDir / "cylinderMesh").string() + " -case " + dir.string());
    return dir;
}

} // namespace dfdrl::test
