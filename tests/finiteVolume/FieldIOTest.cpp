// readVolField's checks of what a field file claims to be: class, object, dimensions and the
// condition types that must agree with the mesh's patch types.
#include <gtest/gtest.h>

#include <fstream>

#include "../ErrorMessage.hpp"

#include "finiteVolume/FieldIO.hpp"
#include "mesh/BoxMesh.hpp"

using namespace dfdrl;
using dfdrl::test::errorOf;

namespace {

const char* goodU = R"foam(FoamFile { version 2.0; format ascii; class volVectorField; object U; }
dimensions [0 1 -1 0 0 0 0];
internalField uniform (0 0 0);
boundaryField
{
    "(left|right|bottom|top)" { type zeroGradient; }
    frontAndBack { type empty; }
}
)foam";

/// The message of reading `text` as the field U of a 2 × 2 box (patches left right bottom top, and an
/// empty frontAndBack).
std::string errorReadingU(const std::string& text, const std::string& from, const std::string& to) {
    BoxMeshSettings s;
    s.nx = s.ny = 2;
    const PolyMesh mesh = buildBoxMesh(s);
    // a folder per test: ctest runs them side by side
    const std::filesystem::path file = std::filesystem::path(DFDRL_BINARY_DIR) / "tests" /
                                       ::testing::UnitTest::GetInstance()->current_test_info()->name() /
                                       "fieldIO_U";
    std::filesystem::create_directories(file.parent_path());
    std::string edited = text;
    const auto at = edited.find(from);
    EXPECT_NE(at, std::string::npos) << from;
    edited.replace(at, from.size(), to);
    std::ofstream(file) << edited;
    return errorOf([&] { readVolField(file, "U", mesh, 3, velocityDimensions); });
}

} // namespace

TEST(FieldIO, TheUnchangedFileReads) {
    EXPECT_EQ(errorReadingU(goodU, "U;", "U;"), "(nothing thrown of the expected type)");
}

TEST(FieldIO, ClassMustBeTheFieldsClass) {
    const std::string m = errorReadingU(goodU, "volVectorField", "volScalarField");
    EXPECT_NE(m.find("fieldIO_U:1:FoamFile.class: class 'volScalarField': the field U is a volVectorField"),
              std::string::npos)
        << m;
}

TEST(FieldIO, ObjectMustBeTheFieldsName) {
    const std::string m = errorReadingU(goodU, "object U;", "object p;");
    EXPECT_NE(m.find("fieldIO_U:1:FoamFile.object: object 'p'"), std::string::npos) << m;
}

TEST(FieldIO, DimensionsMustBeTheFields) {
    const std::string m = errorReadingU(goodU, "[0 1 -1 0 0 0 0]", "[0 2 -2 0 0 0 0]");
    EXPECT_NE(
        m.find("fieldIO_U:2:dimensions: [0 2 -2 0 0 0 0] are not the dimensions of U: [0 1 -1 0 0 0 0]"),
        std::string::npos)
        << m;
}

TEST(FieldIO, ConstraintTypesMustMatchTheMeshPatchType) {
    const std::string onPatch = errorReadingU(goodU, "\"(left|right|bottom|top)\" { type zeroGradient; }",
                                              "\"(left|right|bottom)\" { type zeroGradient; }\n"
                                              "top { type symmetryPlane; }");
    EXPECT_NE(
        onPatch.find("boundaryField.top.type: patch 'top' is of mesh type 'patch': its condition must not be "
                     "'symmetryPlane'"),
        std::string::npos)
        << onPatch;
    const std::string onEmpty =
        errorReadingU(goodU, "frontAndBack { type empty; }", "frontAndBack { type zeroGradient; }");
    EXPECT_NE(onEmpty.find("its condition must be 'empty'"), std::string::npos) << onEmpty;
}
