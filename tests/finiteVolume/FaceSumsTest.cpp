// Face sums (finiteVolume/FaceSums.hpp) equal the plain scatter over the faces, for all faces
// and for a list of some of them, with either sign on the neighbour side.
#include <gtest/gtest.h>

#include <cmath>

#include "finiteVolume/FaceSums.hpp"
#include "mesh/BoxMesh.hpp"

using namespace dfdrl;

namespace {

double faceValue(Label f, int k) {
    return std::sin(0.7 * f + 1.3 * k) + 0.1 * k;
}

void expectSameAsScatter(const PolyMesh& mesh, const std::vector<Label>* faces) {
    const Label n = mesh.nCells();
    std::vector<double> flux(n, 0.0), shared(n, 0.0), fluxRef(n, 0.0), sharedRef(n, 0.0);
    accumulateFaceSums<2>(
        mesh, {flux.data(), shared.data()}, {-1.0, 1.0},
        [](Label f, Label, Label, double* v) {
            v[0] = faceValue(f, 0);
            v[1] = faceValue(f, 1);
        },
        faces);
    std::vector<Label> all;
    for (Label f = 0; f < mesh.nInternalFaces(); ++f)
        all.push_back(f);
    for (const Label f : faces ? *faces : all) {
        const Label P = mesh.owner()[f], N = mesh.neighbour()[f];
        fluxRef[P] += faceValue(f, 0);
        fluxRef[N] -= faceValue(f, 0);
        sharedRef[P] += faceValue(f, 1);
        sharedRef[N] += faceValue(f, 1);
    }
    for (Label c = 0; c < n; ++c) {
        EXPECT_NEAR(flux[c], fluxRef[c], 1e-13) << "cell " << c;
        EXPECT_NEAR(shared[c], sharedRef[c], 1e-13) << "cell " << c;
    }
}

} // namespace

TEST(FaceSums, AllFacesMatchTheScatter) {
    BoxMeshSettings s;
    s.nx = 5;
    s.ny = 4;
    s.triangles = true;
    expectSameAsScatter(buildBoxMesh(s), nullptr);
}

TEST(FaceSums, FaceListMatchesTheScatter) {
    BoxMeshSettings s;
    s.nx = 5;
    s.ny = 4;
    const PolyMesh mesh = buildBoxMesh(s);
    std::vector<Label> every3rd;
    for (Label f = 1; f < mesh.nInternalFaces(); f += 3)
        every3rd.push_back(f);
    expectSameAsScatter(mesh, &every3rd);
}
