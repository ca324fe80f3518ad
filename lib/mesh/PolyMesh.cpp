#include "mesh/PolyMesh.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include "core/Error.hpp"

namespace dfdrl {

PolyMesh::PolyMesh(std::vector<Vector> points, FaceList faces, std::vector<Label> owner,
                   std::vector<Label> neighbour, std::vector<Patch> patches)
    : points_(std::move(points)), faces_(std::move(faces)), owner_(std::move(owner)),
      neighbour_(std::move(neighbour)), patches_(std::move(patches)) {
    checkTopology();
    computeGeometry();
    checkGeometry();
    computeSolutionDirections();
}

Label PolyMesh::findPatch(const std::string& name) const {
    for (std::size_t i = 0; i < patches_.size(); ++i)
        if (patches_[i].name == name)
            return static_cast<Label>(i);
    return -1;
}

void PolyMesh::checkTopology() const {
    const Label nF = faces_.size();
    if (static_cast<Label>(owner_.size()) != nF)
        throw MeshError(fmt::format("owner has {} entries but there are {} faces", owner_.size(), nF));
    if (static_cast<Label>(neighbour_.size()) > nF)
        throw MeshError(
            fmt::format("neighbour has {} entries, more than the {} faces", neighbour_.size(), nF));
    Label maxCell = -1;
    for (Label f = 0; f < nF; ++f) {
        if (owner_[f] < 0)
            throw MeshError(fmt::format("face {}: owner cell {} is negative", f, owner_[f]));
        maxCell = std::max(maxCell, owner_[f]);
        const auto face = faces_[f];
        if (face.size() < 3)
            throw MeshError(fmt::format("face {} has {} vertices (at least 3 needed)", f, face.size()));
        for (Label v : face)
            if (v < 0 || v >= nPoints())
                throw MeshError(fmt::format("face {}: vertex {} is out of range [0, {})", f, v, nPoints()));
    }
    for (Label f = 0; f < nInternalFaces(); ++f) {
        if (neighbour_[f] < 0)
            throw MeshError(fmt::format("internal face {}: neighbour cell {} is negative", f, neighbour_[f]));
        if (neighbour_[f] == owner_[f])
            throw MeshError(
                fmt::format("internal face {}: owner and neighbour are both cell {}", f, owner_[f]));
        maxCell = std::max(maxCell, neighbour_[f]);
    }
    const_cast<PolyMesh*>(this)->nCells_ = maxCell + 1;

    Label expectedStart = nInternalFaces();
    for (const Patch& p : patches_) {
        if (p.start != expectedStart)
            throw MeshError(fmt::format("patch '{}': startFace {} but the previous patch ends at face {}",
                                        p.name, p.start, expectedStart));
        if (p.size < 0 || p.end() > nF)
            throw MeshError(fmt::format("patch '{}': faces {}..{} are beyond the {} faces of the mesh",
                                        p.name, p.start, p.end() - 1, nF));
        expectedStart = p.end();
    }
    if (expectedStart != nF)
        throw MeshError(fmt::format("faces {}..{} belong to no patch (boundary faces start at {})",
                                    expectedStart, nF - 1, nInternalFaces()));
    // every cell must have at least 4 faces for a closed polyhedron
    std::vector<int> nCellFaces(nCells_, 0);
    for (Label f = 0; f < nF; ++f)
        ++nCellFaces[owner_[f]];
    for (Label f = 0; f < nInternalFaces(); ++f)
        ++nCellFaces[neighbour_[f]];
    for (Label c = 0; c < nCells_; ++c)
        if (nCellFaces[c] < 4)
            throw MeshError(fmt::format("cell {} has only {} faces: it cannot be closed", c, nCellFaces[c]));
}

void PolyMesh::computeGeometry() {
    const Label nF = nFaces();
    faceCentres_.assign(nF, Vector::Zero());
    faceAreas_.assign(nF, Vector::Zero());
    for (Label f = 0; f < nF; ++f) {
        const auto face = faces_[f];
        if (face.size() == 3) {
            const Vector& a = points_[face[0]];
            const Vector& b = points_[face[1]];
            const Vector& c = points_[face[2]];
            faceCentres_[f] = (a + b + c) / 3.0;
            faceAreas_[f] = 0.5 * (b - a).cross(c - a);
            continue;
        }
        Vector estimate = Vector::Zero();
        for (Label v : face)
            estimate += points_[v];
        estimate /= static_cast<double>(face.size());
        Vector sumN = Vector::Zero();
        Vector sumAc = Vector::Zero();
        double sumA = 0.0;
        for (std::size_t i = 0; i < face.size(); ++i) {
            const Vector& p = points_[face[i]];
            const Vector& q = points_[face[(i + 1) % face.size()]];
            const Vector c = p + q + estimate;
            const Vector n = (q - p).cross(estimate - p);
            sumN += n;
            sumAc += n.norm() * c;
            sumA += n.norm();
        }
        faceCentres_[f] = sumA > 0 ? Vector(sumAc / (3.0 * sumA)) : estimate;
        faceAreas_[f] = 0.5 * sumN;
    }

    // Cell centre estimate: mean of face centres; then pyramid decomposition.
    cellCentres_.assign(nCells_, Vector::Zero());
    cellVolumes_.assign(nCells_, 0.0);
    std::vector<Vector> estimate(nCells_, Vector::Zero());
    std::vector<int> count(nCells_, 0);
    auto addFace = [&](Label f, Label c) {
        estimate[c] += faceCentres_[f];
        ++count[c];
    };
    for (Label f = 0; f < nF; ++f)
        addFace(f, owner_[f]);
    for (Label f = 0; f < nInternalFaces(); ++f)
        addFace(f, neighbour_[f]);
    for (Label c = 0; c < nCells_; ++c)
        estimate[c] /= count[c];

    std::vector<Vector> sumVc(nCells_, Vector::Zero());
    auto pyramid = [&](Label f, Label c, double sign) {
        const double v = sign * faceAreas_[f].dot(faceCentres_[f] - estimate[c]); // 3 x pyramid volume
        sumVc[c] += v * (0.75 * faceCentres_[f] + 0.25 * estimate[c]);
        cellVolumes_[c] += v;
    };
    for (Label f = 0; f < nF; ++f)
        pyramid(f, owner_[f], 1.0);
    for (Label f = 0; f < nInternalFaces(); ++f)
        pyramid(f, neighbour_[f], -1.0);
    for (Label c = 0; c < nCells_; ++c) {
        cellCentres_[c] = std::abs(cellVolumes_[c]) > 0 ? Vector(sumVc[c] / cellVolumes_[c]) : estimate[c];
        cellVolumes_[c] /= 3.0;
    }
}

void PolyMesh::checkGeometry() const {
    for (Label c = 0; c < nCells_; ++c)
        if (!(cellVolumes_[c] > 0.0))
            throw MeshError(fmt::format("cell {} (centre ({:g} {:g} {:g})) has non-positive volume {:g}", c,
                                        cellCentres_[c].x(), cellCentres_[c].y(), cellCentres_[c].z(),
                                        cellVolumes_[c]));
    // closedness: the area vectors of a closed cell sum to zero
    std::vector<Vector> sumS(nCells_, Vector::Zero());
    std::vector<double> sumMag(nCells_, 0.0);
    for (Label f = 0; f < nFaces(); ++f) {
        sumS[owner_[f]] += faceAreas_[f];
        sumMag[owner_[f]] += faceAreas_[f].norm();
    }
    for (Label f = 0; f < nInternalFaces(); ++f) {
        sumS[neighbour_[f]] -= faceAreas_[f];
        sumMag[neighbour_[f]] += faceAreas_[f].norm();
    }
    for (Label c = 0; c < nCells_; ++c)
        if (sumS[c].norm() > 1e-6 * sumMag[c])
            throw MeshError(fmt::format("cell {} is not closed: its face area vectors sum to {:g} (relative)",
                                        c, sumS[c].norm() / sumMag[c]));
    // orientation: internal faces point from owner to neighbour
    for (Label f = 0; f < nInternalFaces(); ++f) {
        const Vector d = cellCentres_[neighbour_[f]] - cellCentres_[owner_[f]];
        if (d.dot(faceAreas_[f]) <= 0.0)
            throw MeshError(fmt::format("internal face {} points from its neighbour {} to its owner {} "
                                        "(wrong orientation or severe non-orthogonality)",
                                        f, neighbour_[f], owner_[f]));
    }
}

void PolyMesh::computeSolutionDirections() {
    // A direction is absent when the mesh is one cell thick in it and those faces are empty.
    Vector emptyNormal = Vector::Zero();
    bool anyEmpty = false;
    for (const Patch& p : patches_) {
        if (p.type != "empty")
            continue;
        for (Label f = p.start; f < p.end(); ++f) {
            emptyNormal += faceAreas_[f].cwiseAbs();
            anyEmpty = true;
        }
    }
    solutionD_ = Eigen::Vector3i(1, 1, 1);
    if (!anyEmpty)
        return;
    const double total = emptyNormal.sum();
    for (int d = 0; d < 3; ++d)
        if (emptyNormal[d] > 0.5 * total)
            solutionD_[d] = 0;
}

Vector PolyMesh::boundsMin() const {
    Vector m = Vector::Constant(std::numeric_limits<double>::max());
    for (const Vector& p : points_)
        m = m.cwiseMin(p);
    return m;
}

Vector PolyMesh::boundsMax() const {
    Vector m = Vector::Constant(std::numeric_limits<double>::lowest());
    for (const Vector& p : points_)
        m = m.cwiseMax(p);
    return m;
}

const std::vector<std::vector<Label>>& PolyMesh::cellFaces() const {
    if (cellFaces_.empty() && nCells_ > 0) {
        cellFaces_.assign(nCells_, {});
        for (Label f = 0; f < nFaces(); ++f)
            cellFaces_[owner_[f]].push_back(f);
        for (Label f = 0; f < nInternalFaces(); ++f)
            cellFaces_[neighbour_[f]].push_back(f);
    }
    return cellFaces_;
}

bool PolyMesh::pointInCell(const Vector& x, Label c) const {
    for (Label f : cellFaces()[c]) {
        const double s = faceAreas_[f].dot(x - faceCentres_[f]);
        const bool outward = owner_[f] == c;
        const double tol = 1e-12 * faceAreas_[f].norm();
        if ((outward && s > tol) || (!outward && s < -tol))
            return false;
    }
    return true;
}

Label PolyMesh::findCell(const Vector& x) const {
    if (nCells_ == 0)
        return -1;
    // Start at the nearest cell centre, then walk towards x through the face whose plane x lies
    // furthest outside of; this converges on convex meshes and is bounded by nCells steps.
    Label best = 0;
    double bestD = (cellCentres_[0] - x).squaredNorm();
    for (Label c = 1; c < nCells_; ++c) {
        const double d = (cellCentres_[c] - x).squaredNorm();
        if (d < bestD) {
            bestD = d;
            best = c;
        }
    }
    Label c = best;
    for (Label step = 0; step < nCells_; ++step) {
        Label exitFace = -1;
        double worst = 0.0;
        for (Label f : cellFaces()[c]) {
            const double sign = owner_[f] == c ? 1.0 : -1.0;
            const double s = sign * faceAreas_[f].dot(x - faceCentres_[f]) / faceAreas_[f].norm();
            if (s > worst + 1e-12) {
                worst = s;
                exitFace = f;
            }
        }
        if (exitFace < 0)
            return c;
        if (exitFace >= nInternalFaces())
            return -1; // leaves through the boundary
        c = owner_[exitFace] == c ? neighbour_[exitFace] : owner_[exitFace];
    }
    return -1;
}

} // namespace dfdrl
