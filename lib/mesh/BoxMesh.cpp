#include "mesh/BoxMesh.hpp"

#include <cmath>
#include <random>

#include "core/Error.hpp"
#include "mesh/MeshBuilder.hpp"

namespace dfdrl {

PolyMesh buildBoxMesh(const BoxMeshSettings& s) {
    if (s.nx < 1 || s.ny < 1 || s.nz < 1)
        throw MeshError("box mesh needs at least one cell in each direction");
    if (s.twoD && s.nz != 1)
        throw MeshError("a 2D box mesh is one cell thick (nz = 1)");
    const int nx = s.nx, ny = s.ny, nz = s.nz;
    const Vector h = (s.max - s.min).cwiseQuotient(Vector(nx, ny, nz));

    // Points; the same in-plane displacement on every z level keeps a 2D mesh extrudable.
    std::mt19937_64 rng(s.seed);
    std::uniform_real_distribution<double> u(-1.0, 1.0);
    std::vector<Eigen::Vector2d> shift((nx + 1) * (ny + 1), Eigen::Vector2d::Zero());
    const Vector L = s.max - s.min;
    for (int j = 1; j < ny; ++j)
        for (int i = 1; i < nx; ++i) {
            const double xi = double(i) / nx, eta = double(j) / ny;
            shift[j * (nx + 1) + i] =
                s.randomDistortion
                    ? Eigen::Vector2d(s.distortion * u(rng) * h.x(), s.distortion * u(rng) * h.y())
                    : Eigen::Vector2d(s.distortion * L.x() * std::sin(M_PI * xi) * std::sin(2 * M_PI * eta),
                                      s.distortion * L.y() * std::sin(2 * M_PI * xi) * std::sin(M_PI * eta));
        }
    auto pid = [&](int i, int j, int k) { return static_cast<Label>((k * (ny + 1) + j) * (nx + 1) + i); };
    std::vector<Vector> points;
    points.reserve((nx + 1) * (ny + 1) * (nz + 1));
    for (int k = 0; k <= nz; ++k)
        for (int j = 0; j <= ny; ++j)
            for (int i = 0; i <= nx; ++i) {
                const Eigen::Vector2d d = shift[j * (nx + 1) + i];
                points.emplace_back(s.min.x() + i * h.x() + d.x(), s.min.y() + j * h.y() + d.y(),
                                    s.min.z() + k * h.z());
            }

    std::vector<MeshBuilder::PatchSpec> patches{
        {"left", s.xPatchType}, {"right", s.xPatchType}, {"bottom", s.yPatchType}, {"top", s.yPatchType}};
    if (s.twoD)
        patches.push_back({"frontAndBack", "empty"});
    else {
        patches.push_back({"back", s.zPatchType});
        patches.push_back({"front", s.zPatchType});
    }
    MeshBuilder b(std::move(points), patches);

    // Cells: per (i,j,k) one hex, or two prisms split along the (i,j)-(i+1,j+1) diagonal.
    const int perQuad = s.triangles ? 2 : 1;
    auto cid = [&](int i, int j, int k, int t) {
        return static_cast<Label>(((k * ny + j) * nx + i) * perQuad + t);
    };
    auto faceOrBoundary = [&](std::vector<Label> v, Label a, Label other, Label patch) {
        if (other >= 0)
            b.addInternalFace(v, a, other);
        else
            b.addBoundaryFace(v, a, patch);
    };
    for (int k = 0; k < nz; ++k)
        for (int j = 0; j < ny; ++j)
            for (int i = 0; i < nx; ++i) {
                const Label p00 = pid(i, j, k), p10 = pid(i + 1, j, k), p11 = pid(i + 1, j + 1, k),
                            p01 = pid(i, j + 1, k);
                const Label q00 = pid(i, j, k + 1), q10 = pid(i + 1, j, k + 1),
                            q11 = pid(i + 1, j + 1, k + 1), q01 = pid(i, j + 1, k + 1);
                // Cells touching each side of the quad: for prisms, t = 0 is the lower-right
                // triangle (p00 p10 p11), t = 1 the upper-left one (p00 p11 p01).
                const Label cBottom = cid(i, j, k, 0);
                const Label cRight = cBottom;
                const Label cTop = s.triangles ? cid(i, j, k, 1) : cBottom;
                const Label cLeft = cTop;
                // x- faces (left side), each face added once from the cell on its +x side
                faceOrBoundary({p00, p01, q01, q00}, cLeft, i > 0 ? cid(i - 1, j, k, 0) : -1, 0);
                if (i == nx - 1)
                    b.addBoundaryFace({p10, p11, q11, q10}, cRight, 1);
                // y- faces (bottom side)
                faceOrBoundary({p00, p10, q10, q00}, cBottom,
                               j > 0 ? cid(i, j - 1, k, s.triangles ? 1 : 0) : -1, 2);
                if (j == ny - 1)
                    b.addBoundaryFace({p01, p11, q11, q01}, cTop, 3);
                // z faces
                const Label backPatch = 4, frontPatch = s.twoD ? 4 : 5;
                if (s.triangles) {
                    b.addInternalFace({p00, p11, q11, q00}, cid(i, j, k, 0), cid(i, j, k, 1));
                    for (int t = 0; t < 2; ++t) {
                        const std::vector<Label> lo =
                            t == 0 ? std::vector<Label>{p00, p10, p11} : std::vector<Label>{p00, p11, p01};
                        const std::vector<Label> hi =
                            t == 0 ? std::vector<Label>{q00, q10, q11} : std::vector<Label>{q00, q11, q01};
                        faceOrBoundary(lo, cid(i, j, k, t), k > 0 ? cid(i, j, k - 1, t) : -1, backPatch);
                        if (k == nz - 1)
                            b.addBoundaryFace(hi, cid(i, j, k, t), frontPatch);
                    }
                } else {
                    faceOrBoundary({p00, p10, p11, p01}, cBottom, k > 0 ? cid(i, j, k - 1, 0) : -1,
                                   backPatch);
                    if (k == nz - 1)
                        b.addBoundaryFace({q00, q10, q11, q01}, cBottom, frontPatch);
                }
            }
    return b.build();
}

} // namespace dfdrl
