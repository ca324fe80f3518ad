#include "io/NpzArchive.hpp"

#include <fstream>

#include <gtest/gtest.h>

#include "../ErrorMessage.hpp"
#include "../Scratch.hpp"
#include "core/Error.hpp"

namespace dfdrl {
namespace {

namespace fs = std::filesystem;

fs::path scratch(const std::string& name) {
    return test::scratchFile("io/npz", name);
}

TEST(NpzArchive, WritesAndReadsBackFloatArraysOfAnyShapeExactly) {
    const std::map<std::string, NpyArray> arrays = {
        {"W0", {{2, 3}, {1.5, -2.25, 3.0, 0.1f, 1e-30f, -7.0}, true}},
        {"b0", {{3}, {0.5, 0.25, -0.125}, true}},
        {"m", {{1, 4}, {0.1, 1.0 / 3.0, 2e300, -0.0}, false}},
        {"scalar", {{}, {42.0}, false}},
    };
    const fs::path file = scratch("roundTrip.npz");
    writeNpz(file, arrays);
    const auto back = readNpz(file);
    ASSERT_EQ(back.size(), arrays.size());
    for (const auto& [name, a] : arrays) {
        ASSERT_TRUE(back.count(name)) << name;
        EXPECT_EQ(back.at(name).shape, a.shape) << name;
        EXPECT_EQ(back.at(name).isFloat32, a.isFloat32) << name;
        for (std::size_t k = 0; k < a.values.size(); ++k) // float32 members hold the float nearest each value
            EXPECT_EQ(back.at(name).values[k], a.isFloat32 ? double(float(a.values[k])) : a.values[k])
                << name;
    }
}

TEST(NpzArchive, RefusesWhatIsNoArchiveAndACorruptedMember) {
    const fs::path text = scratch("notAZip.npz");
    std::ofstream(text) << "W0 = [1, 2, 3]\n";
    EXPECT_TRUE(
        test::contains(test::errorOf<IOError>([&] { readNpz(text); }), "notAZip.npz: not a zip archive"));
    EXPECT_TRUE(test::contains(test::errorOf<IOError>([&] { readNpz(scratch("missing.npz")); }),
                               "missing.npz: cannot be opened"));

    const fs::path file = scratch("corrupted.npz");
    writeNpz(file, {{"W0", {{2}, {1.0, 2.0}, true}}});
    std::fstream f(file, std::ios::in | std::ios::out | std::ios::binary);
    f.seekp(30 + 6 + 64 + 2); // into W0's data: past the local header, the name and the .npy header
    f.put('\x7f');
    f.close();
    EXPECT_TRUE(test::contains(test::errorOf<IOError>([&] { readNpz(file); }),
                               "corrupted.npz member W0.npy: checksum mismatch"));
}

} // namespace
} // namespace dfdrl
