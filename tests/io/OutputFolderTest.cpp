// Output folders: a program replaces only what it made (its marker), and never writes into or
// over the case it reads.
#include <gtest/gtest.h>

#include <fstream>
#include <unistd.h>

#include "../ErrorMessage.hpp"

#include "io/OutputFolder.hpp"

using namespace dfdrl;
using dfdrl::test::errorOf;
namespace fs = std::filesystem;

namespace {

/// A minimal case with settings, a mesh, a time folder and a training, in its own temporary folder.
fs::path scratchCase(const std::string& name) {
    const fs::path parent =
        fs::temp_directory_path() / ("dfdrl_outputFolder_" + name + std::to_string(::getpid()));
    fs::remove_all(parent);
    const fs::path dir = parent / "case";
    for (const char* sub : {"system", "constant/polyMesh", "0", "5", "training", "notes"})
        fs::create_directories(dir / sub);
    for (const char* file :
         {"system/controlDict", "constant/polyMesh/points", "5/U", "training/policy", "notes/a"})
        std::ofstream(dir / file) << "keep\n";
    return dir;
}

} // namespace

TEST(OutputFolder, CreatesMarksAndReplacesItsOwn) {
    const fs::path dir = scratchCase("own") / "evaluation";
    replaceOutputFolder(dir, "dfEval", "-output");
    EXPECT_TRUE(fs::exists(dir / outputFolderMarker));
    std::ofstream(dir / "old") << "from the first run\n";
    replaceOutputFolder(dir, "dfEval", "-output");
    EXPECT_FALSE(fs::exists(dir / "old"));
    EXPECT_TRUE(fs::exists(dir / outputFolderMarker));
}

TEST(OutputFolder, RefusesToClearAFolderItDidNotMake) {
    const fs::path dir = scratchCase("foreign");
    for (const fs::path& target : {dir / "training", dir / "notes"}) {
        const std::string message = errorOf([&] { replaceOutputFolder(target, "dfEval", "-output"); });
        EXPECT_NE(message.find(target.string()), std::string::npos) << message;
        EXPECT_NE(message.find("-output"), std::string::npos) << message;
    }
    // Another program's output is not this one's either.
    replaceOutputFolder(dir / "sweepEntry", "probeSweep", "the sweep entry");
    std::ofstream(dir / "sweepEntry/log") << "keep\n";
    EXPECT_NE(errorOf([&] { replaceOutputFolder(dir / "sweepEntry", "dfEval", "-output"); }), "");
    EXPECT_TRUE(fs::exists(dir / "training/policy"));
    EXPECT_TRUE(fs::exists(dir / "notes/a"));
    EXPECT_TRUE(fs::exists(dir / "sweepEntry/log"));
    // A file is not a folder to replace; an empty folder is taken as it is.
    EXPECT_NE(
        errorOf([&] { replaceOutputFolder(dir / "notes/a", "dfEval", "-output"); }).find("not a folder"),
        std::string::npos);
    fs::create_directories(dir / "empty");
    replaceOutputFolder(dir / "empty", "dfEval", "-output");
    EXPECT_TRUE(fs::exists(dir / "empty" / outputFolderMarker));
}

TEST(OutputFolder, RefusesThePlacesTheCaseOwns) {
    const fs::path dir = scratchCase("place");
    const auto refused = [&](const fs::path& out) {
        return errorOf([&] { checkOutputFolderPlace(out, dir, "-output"); });
    };
    for (const fs::path& out :
         {dir, dir.parent_path(), dir / "..", fs::path("/"), dir / "system", dir / "constant",
          dir / "constant/polyMesh", dir / "5", dir / "7", dir / "training/eval", dir / "notes/eval"}) {
        const std::string message = refused(out);
        EXPECT_NE(message.find("-output '" + out.string() + "'"), std::string::npos)
            << out << ": " << message;
    }
    // A new folder in the case, one inside a marked output, or one elsewhere.
    checkOutputFolderPlace(dir / "evaluation", dir, "-output");
    checkOutputFolderPlace(dir / "training", dir, "-output"); // replaceOutputFolder refuses it: not dfEval's
    replaceOutputFolder(dir / "evaluation", "dfEval", "-output");
    checkOutputFolderPlace(dir / "evaluation/again", dir, "-output");
    checkOutputFolderPlace(dir.parent_path() / "beside", dir, "-output");
}

TEST(OutputFolder, PathIsWithinResolvesLinksAndDots) {
    const fs::path dir = scratchCase("within");
    fs::create_directory_symlink(dir / "training", dir.parent_path() / "link");
    EXPECT_TRUE(pathIsWithin(dir.parent_path() / "link/policy", dir / "training"));
    EXPECT_TRUE(pathIsWithin(dir / "training/../system", dir));
    EXPECT_FALSE(pathIsWithin(dir / "../case2", dir));
    EXPECT_FALSE(pathIsWithin(dir / "system", dir / "sys"));
}
