#pragma once
// A coarse copy of the Re100 tutorial (4 509 cells) for the plant tests; developedCase() also
// runs it uncontrolled to t = 4 (≈ 3 shedding periods), once for all test processes of this
// build (ctest runs each test in its own process, several at a time): the result is kept in
// the build tree, guarded by a file lock, and redone when the applications are rebuilt or
// the tutorial changes.
#include <fcntl.h>
#include <sys/file.h>
#include <unistd.h>

#include <filesystem>
#include <stdexcept>

#include "../apps/AppTestSupport.hpp"

namespace dfdrl::test {

/// A coarse meshed copy of the tutorial, named per process (ctest runs tests side by side).
inline std::filesystem::path copyOfCoarseTutorial(const std::string& name) {
    RunResult mesh;
    const std::filesystem::path dir =
        coarseTutorialCopy("plant_" + name + "_" + std::to_string(::getpid()), mesh);
    if (mesh.status != 0)
        throw std::runtime_error("cylinderMesh failed:\n" + mesh.output);
    return dir;
}

/// The uncontrolled coarse flow developed to t = 4, written at t = 4 with its force history.
inline const std::filesystem::path& developedCase() {
    namespace fs = std::filesystem;
    static const fs::path dir = [] {
        const fs::path d = fs::path(DFDRL_BINARY_DIR) / "tests/plantCases/developed";
        const fs::path marker = d / "developed.complete";
        fs::create_directories(d.parent_path());
        const int lock = ::open((d.parent_path() / "developed.lock").c_str(), O_CREAT | O_RDWR, 0644);
        if (lock < 0 || ::flock(lock, LOCK_EX) != 0)
            throw std::runtime_error("cannot lock " + d.parent_path().string());
        auto built = std::max(fs::last_write_time(binDir / "cylinderFoamDRL"),
                              fs::last_write_time(binDir / "cylinderMesh"));
        for (const auto& entry : fs::recursive_directory_iterator(re100Tutorial))
            built = std::max(built, entry.last_write_time());
        if (!fs::exists(marker) || fs::last_write_time(marker) < built) {
            const fs::path fresh = copyOfCoarseTutorial("developing");
            substituteInFile(fresh / "system/controlDict", "endTime: 8", "endTime: 4");
            substituteInFile(fresh / "system/controlDict", "writeInterval: 1 ", "writeInterval: 4 ");
            const RunResult r = run((binDir / "cylinderFoamDRL").string() + " -case " + fresh.string());
            if (r.status != 0)
                throw std::runtime_error("cylinderFoamDRL failed:\n" + r.output);
            fs::remove_all(d);
            fs::copy(fresh, d, fs::copy_options::recursive);
            fs::remove_all(fresh);
            std::ofstream(marker) << "t = 4\n";
        }
        ::flock(lock, LOCK_UN);
        ::close(lock);
        return d;
    }();
    return dir;
}

/// A fresh copy of the developed case (tests that run from it must not share outputs).
inline std::filesystem::path copyOfDevelopedCase(const std::string& name) {
    namespace fs = std::filesystem;
    const fs::path dir =
        fs::temp_directory_path() / ("dfdrl_plant_" + name + "_" + std::to_string(::getpid()));
    fs::remove_all(dir);
    fs::copy(developedCase(), dir, fs::copy_options::recursive);
    fs::remove(dir / "developed.complete");
    return dir;
}

/// The last line of a file that is not a comment: a force file's last row.
inline std::string lastDataLine(const std::filesystem::path& file) {
    std::istringstream in(readFile(file));
    std::string last;
    for (std::string line; std::getline(in, line);)
        if (!line.empty() && line[0] != '#')
            last = line;
    return last;
}

/// constant/agentProperties of a short training: 4 episodes on 2 environments, small networks, a few
/// random actions first, so that the last episodes update the agent.
inline const char* shortTrainingAgent = "state:\n  type: dynamicFeature\n  history: 4\n"
                                        "sac:\n  actorHidden: [16, 16]\n  criticHidden: [16, 16]\n"
                                        "  batchSize: 8\n  warmupSteps: 6\n"
                                        "training:\n  episodes: 4\n  environments: 2\n"
                                        "  checkpointInterval: 4\n  evaluationInterval: 4\n  seed: 5\n";

} // namespace dfdrl::test
