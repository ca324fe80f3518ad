#include "postProcessing/Probes.hpp"

#include <Eigen/Dense>

namespace dfdrl {

namespace {

/// Index of the patch holding boundary face f.
Label patchOfFace(const PolyMesh& mesh, Label f) {
    for (Label k = 0; k < static_cast<Label>(mesh.patches().size()); ++k)
        if (f >= mesh.patches()[k].start && f < mesh.patches()[k].end())
            return k;
    return -1;
}

} // namespace

PointStencil PointStencil::extrapolation(const PolyMesh& mesh, Label P, const Vector& x) {
    // Least squares over the neighbour values φ_k at offsets d_k (weights w_k = 1/|d_k|²):
    //     ∇φ_P = M⁻¹ Σ_k w_k d_k (φ_k − φ_P),   M = Σ_k w_k d_k d_kᵀ,
    // so φ_P + ∇φ_P·r = (1 − Σ_k a_k) φ_P + Σ_k a_k φ_k with a_k = w_k (M⁻¹ r)·d_k.
    // Directions the mesh does not resolve (z in 2D) carry no gradient.
    const Label nI = mesh.nInternalFaces();
    const auto& C = mesh.cellCentres();
    const Eigen::Vector3i& solD = mesh.solutionDirections();
    struct Neighbour {
        Label index; // cell, or boundary face − nI
        bool onBoundary;
        Vector wd; // w_k d_k
    };
    std::vector<Neighbour> neighbours;
    Eigen::Matrix3d M = Eigen::Matrix3d::Zero();
    for (Label f : mesh.cellFaces()[P]) {
        Neighbour n{};
        Vector d;
        if (f < nI) {
            n.index = mesh.owner()[f] == P ? mesh.neighbour()[f] : mesh.owner()[f];
            d = C[n.index] - C[P];
        } else {
            if (mesh.patches()[patchOfFace(mesh, f)].type == "empty")
                continue;
            n.index = f - nI;
            n.onBoundary = true;
            d = mesh.faceCentres()[f] - C[P];
        }
        const double w = 1.0 / d.squaredNorm();
        for (int k = 0; k < 3; ++k)
            if (!solD[k])
                d[k] = 0.0;
        M += w * d * d.transpose();
        n.wd = w * d;
        neighbours.push_back(n);
    }
    for (int k = 0; k < 3; ++k)
        if (!solD[k])
            M(k, k) = 1.0;
    const Vector s = M.ldlt().solve(x - C[P]);

    PointStencil stencil;
    double sum = 0.0;
    for (const Neighbour& n : neighbours) {
        const double a = s.dot(n.wd);
        (n.onBoundary ? stencil.boundary_ : stencil.cells_).emplace_back(n.index, a);
        sum += a;
    }
    stencil.cells_.emplace_back(P, 1.0 - sum);
    return stencil;
}

PointStencil PointStencil::blend(const PointStencil& a, const PointStencil& b, double t) {
    PointStencil out;
    for (const auto& [index, w] : a.cells_)
        out.cells_.emplace_back(index, (1.0 - t) * w);
    for (const auto& [index, w] : b.cells_)
        out.cells_.emplace_back(index, t * w);
    for (const auto& [index, w] : a.boundary_)
        out.boundary_.emplace_back(index, (1.0 - t) * w);
    for (const auto& [index, w] : b.boundary_)
        out.boundary_.emplace_back(index, t * w);
    return out;
}

double PointStencil::evaluate(const VolField& field, int c) const {
    const Eigen::MatrixXd& cells = field.cells();
    const Eigen::MatrixXd& boundary = field.boundary();
    double v = 0.0;
    for (const auto& [index, w] : cells_)
        v += w * cells(index, c);
    for (const auto& [index, w] : boundary_)
        v += w * boundary(index, c);
    return v;
}

PointInterpolator::PointInterpolator(const PolyMesh& mesh, std::vector<Vector> points,
                                     const std::string& context)
    : points_(std::move(points)) {
    for (std::size_t i = 0; i < points_.size(); ++i) {
        const Label c = mesh.findCell(points_[i]);
        if (c < 0)
            throw InputError(fmt::format("{}: point {} ({:g} {:g} {:g}) is outside the mesh", context, i,
                                         points_[i].x(), points_[i].y(), points_[i].z()));
        cells_.push_back(c);
        stencils_.push_back(PointStencil::extrapolation(mesh, c, points_[i]));
    }
}

Eigen::MatrixXd PointInterpolator::sample(const VolField& field) const {
    const int nc = field.nComponents();
    Eigen::MatrixXd out(points_.size(), nc);
    for (std::size_t i = 0; i < stencils_.size(); ++i)
        for (int c = 0; c < nc; ++c)
            out(i, c) = stencils_[i].evaluate(field, c);
    return out;
}

Probes::Probes(const std::string& name, const Dictionary& d, const FunctionObjectContext& ctx)
    : FunctionObject(name), fields_(d.get<std::vector<std::string>>("fields")),
      interpolator_(ctx.mesh, d.get<std::vector<Vector>>("probeLocations"),
                    d.location("probeLocations").str()) {
    std::vector<std::string> header;
    for (std::size_t i = 0; i < interpolator_.points().size(); ++i) {
        const Vector& x = interpolator_.points()[i];
        header.push_back(fmt::format("Probe {} ({:g} {:g} {:g})", i, x.x(), x.y(), x.z()));
    }
    for (const std::string& f : fields_) {
        if (f != "p" && f != "U")
            throw d.error("fields", fmt::format("unknown field '{}'; valid choices are: U, p", f));
        std::vector<std::string> columns{"Time"};
        for (std::size_t i = 0; i < interpolator_.points().size(); ++i) {
            if (f == "U")
                for (const char* c : {"x", "y", "z"})
                    columns.push_back(fmt::format("U{}_{}", c, i));
            else
                columns.push_back(fmt::format("{}_{}", f, i));
        }
        files_.push_back(std::make_unique<DatFile>(ctx.outputDir / (f + ".dat"), header, columns));
    }
}

void Probes::execute(const FlowView& flow) {
    for (std::size_t k = 0; k < fields_.size(); ++k) {
        const Eigen::MatrixXd v = interpolator_.sample(fields_[k] == "U" ? flow.U : flow.p);
        std::vector<double> ordered; // probe-major: U of probe 0 (x y z), then probe 1, ...
        for (Eigen::Index i = 0; i < v.rows(); ++i)
            for (Eigen::Index c = 0; c < v.cols(); ++c)
                ordered.push_back(v(i, c));
        files_[k]->writeRow(flow.time, ordered);
    }
}

} // namespace dfdrl
