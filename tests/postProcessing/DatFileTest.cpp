// DatFile, the rows of every function object: a write that fails (a full disk) is an error naming the file.
#include <gtest/gtest.h>

#include <fstream>
#include <unistd.h>

#include "../ErrorMessage.hpp"

#include "postProcessing/FunctionObject.hpp"

using namespace dfdrl;
using dfdrl::test::errorOf;
namespace fs = std::filesystem;

TEST(DatFile, FailedWriteIsAnErrorNamingTheFile) {
    const fs::path dir = fs::temp_directory_path() / ("dfdrl_datFile_" + std::to_string(::getpid()));
    fs::remove_all(dir);
    fs::create_directories(dir);
    fs::create_symlink("/dev/full", dir / "coefficient.dat");
    DatFile file(dir / "coefficient.dat", {"Force coefficients"}, {"Time", "Cd"});
    const std::string message = errorOf<IOError>([&] { file.writeRow(0.0, {3.2}); });
    EXPECT_NE(message.find((dir / "coefficient.dat").string() + ": write failed"), std::string::npos)
        << message;
}

TEST(DatFile, WritesTheHeaderAndTheRows) {
    const fs::path dir = fs::temp_directory_path() / ("dfdrl_datFileRows_" + std::to_string(::getpid()));
    fs::remove_all(dir);
    DatFile file(dir / "a/p.dat", {"Probes"}, {"Time", "p0"});
    file.writeRow(0.5, {1.25});
    file.writeRow(1.0, {-2.0});
    std::ifstream in(dir / "a/p.dat");
    std::stringstream text;
    text << in.rdbuf();
    EXPECT_EQ(text.str(), "# Probes\n# Time\tp0\n0.5\t1.25\n1\t-2\n");
}
