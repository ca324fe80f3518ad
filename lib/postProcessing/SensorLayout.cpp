#include "postProcessing/SensorLayout.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include "core/TextMatch.hpp"
#include "mesh/Azimuth.hpp"

namespace dfdrl {

std::string toString(SensorKind kind) {
    return kind == SensorKind::surface ? "surface" : "field";
}

std::string toString(SensorQuantity quantity) {
    return quantity == SensorQuantity::U ? "U" : "p";
}

namespace {

SensorQuantity readQuantity(const Dictionary& d) {
    return d.getChoiceOr("quantity", "p", {"p", "U"}) == "U" ? SensorQuantity::U : SensorQuantity::p;
}

Sensor surfaceSensor(const std::string& name, double theta, const CylinderGeometry& cylinder) {
    return {name, pointAtPaperAzimuth(cylinder.centre, cylinder.radius(), theta), SensorKind::surface,
            SensorQuantity::p, theta};
}

SensorLayout readPatchProbes(const Dictionary& d) {
    std::vector<std::string> patches = d.get<std::vector<std::string>>("patches");
    if (patches.empty())
        throw d.error("patches", "the list of wall patches is empty");
    const std::vector<Vector> points = d.get<std::vector<Vector>>("points");
    if (points.empty())
        throw d.error("points", "the list of sensor points is empty");
    const std::vector<std::string> names = d.getOr<std::vector<std::string>>("names", {});
    if (d.has("names")) {
        if (names.size() != points.size())
            throw d.error("names", fmt::format("{} names for {} points: give one per point, or none for "
                                               "patch0, patch1, …",
                                               names.size(), points.size()));
        for (std::size_t i = 0; i < names.size(); ++i) {
            // a name heads the column p_<name> of tab-separated files
            if (names[i].empty() || names[i].find_first_of(" \t\n") != std::string::npos)
                throw d.error("names", fmt::format("name {} ('{}') is empty or holds a space", i, names[i]));
            for (std::size_t j = 0; j < i; ++j)
                if (names[j] == names[i])
                    throw d.error("names", fmt::format("the name '{}' is given twice (points {} and {})",
                                                       names[i], j, i));
        }
    }
    SensorLayout layout = patchProbeLayout(points, std::move(patches), names);
    layout.positionsSource = d.location("points");
    layout.patchesSource = d.location("patches");
    return layout;
}

} // namespace

SensorLayout SensorLayout::read(const Dictionary& d) {
    const std::string name = d.getChoice("layout", {"L_I", "L_II", "L_III", "points", "patchProbes"});
    if (name == "patchProbes")
        return readPatchProbes(d);
    if (name == "points") {
        const std::vector<Vector> points = d.get<std::vector<Vector>>("points");
        if (points.empty())
            throw d.error("points", "the list of sensor points is empty");
        SensorLayout layout = pointLayout(points, readQuantity(d));
        layout.positionsSource = d.location("points");
        return layout;
    }

    CylinderGeometry cylinder;
    cylinder.centre = d.getOr<Vector>("centre", cylinder.centre);
    cylinder.diameter = d.getInRangeOr("diameter", cylinder.diameter, 1e-300, 1e300);
    SensorLayout layout;
    if (name == "L_I") {
        layout = wakeProbeLayout(readQuantity(d), cylinder);
    } else {
        cylinder.wallPatches = d.getOr<std::vector<std::string>>("wallPatches", cylinder.wallPatches);
        if (cylinder.wallPatches.empty())
            throw d.error("wallPatches", "the list of wall patches is empty");
        if (name == "L_II") {
            const int n = d.get<int>("N");
            if (n < 1)
                throw d.error("N", fmt::format("N = {}: the layout needs at least one sensor", n));
            layout = surfaceRingLayout(n, cylinder);
        } else {
            const double theta = d.get<double>("theta");
            if (!(theta >= 0.0 && theta < 360.0)) // 360° is 0°: one name per position
                throw d.error("theta", fmt::format("θ = {:g}° is outside [0°, 360°)", theta));
            layout = singleSurfaceLayout(theta, cylinder);
        }
        layout.wallPatchesSource = d.location("wallPatches");
    }
    layout.positionsSource = d.location("centre");
    return layout;
}

SensorLayout SensorLayout::readFile(const std::filesystem::path& file) {
    const Dictionary d = Dictionary::readFile(file);
    SensorLayout layout = read(d);
    d.checkAllRead();
    return layout;
}

SensorLayout wakeProbeLayout(SensorQuantity quantity, const CylinderGeometry& cylinder) {
    std::vector<Vector> offsets; // in units of D; the order of SensorLayout.hpp
    for (double r : {0.75, 1.0})
        for (int k = 0; k < 36; ++k) {
            const double phi = degreesToRadians(10.0 * k);
            offsets.emplace_back(r * std::cos(phi), r * std::sin(phi), 0.0);
        }
    const auto grid = [&offsets](const std::vector<double>& xs, const std::vector<double>& ys) {
        for (double x : xs)
            for (double y : ys)
                offsets.emplace_back(x, y, 0.0);
    };
    grid({-0.25, 0.0, 0.25, 0.5, 0.75, 1.0}, {-1.5, -1.0, 1.0, 1.5});
    grid({0.75, 1.0}, {-0.5, 0.0, 0.5});
    std::vector<double> wakeX, wakeY;
    for (int i = 0; i < 7; ++i) {
        wakeX.push_back(1.5 + 0.5 * i);
        wakeY.push_back(-1.5 + 0.5 * i);
    }
    grid(wakeX, wakeY);

    SensorLayout layout;
    layout.name = "L_I";
    layout.cylinder = cylinder;
    std::vector<Vector> distinct;
    for (const Vector& o : offsets) {
        // the rings' points come from cos/sin: equal up to round-off
        const bool seen = std::any_of(distinct.begin(), distinct.end(),
                                      [&o](const Vector& q) { return (q - o).norm() < 1e-9; });
        if (seen)
            continue;
        distinct.push_back(o);
        const std::string name = fmt::format("probe{}", layout.sensors.size());
        layout.sensors.push_back(
            {name, cylinder.centre + cylinder.diameter * o, SensorKind::field, quantity});
    }
    DFDRL_ASSERT(layout.sensors.size() == 147);
    return layout;
}

SensorLayout surfaceRingLayout(int n, const CylinderGeometry& cylinder) {
    DFDRL_ASSERT(n >= 1);
    SensorLayout layout;
    layout.name = "L_II";
    layout.cylinder = cylinder;
    for (int i = 1; i <= n; ++i)
        layout.sensors.push_back(surfaceSensor(fmt::format("surface{}", i), 360.0 * i / (n + 1), cylinder));
    return layout;
}

SensorLayout singleSurfaceLayout(double theta, const CylinderGeometry& cylinder) {
    DFDRL_ASSERT(theta >= 0.0 && theta < 360.0);
    SensorLayout layout;
    layout.name = "L_III";
    layout.cylinder = cylinder;
    layout.sensors.push_back(surfaceSensor("surface1", theta, cylinder));
    return layout;
}

SensorLayout pointLayout(std::vector<Vector> points, SensorQuantity quantity) {
    SensorLayout layout;
    layout.name = "points";
    for (std::size_t i = 0; i < points.size(); ++i)
        layout.sensors.push_back({fmt::format("point{}", i), points[i], SensorKind::field, quantity});
    return layout;
}

SensorLayout patchProbeLayout(const std::vector<Vector>& points, std::vector<std::string> patches,
                              const std::vector<std::string>& names) {
    DFDRL_ASSERT(!patches.empty() && (names.empty() || names.size() == points.size()));
    SensorLayout layout;
    layout.name = "patchProbes";
    layout.patches = std::move(patches);
    for (std::size_t i = 0; i < points.size(); ++i)
        layout.sensors.push_back({names.empty() ? fmt::format("patch{}", i) : names[i], points[i],
                                  SensorKind::surface, SensorQuantity::p});
    return layout;
}

std::string describe(const Sensor& s) {
    std::string text = fmt::format("{} ({:g} {:g} {:g}) {} {}", s.name, s.position.x(), s.position.y(),
                                   s.position.z(), toString(s.kind), toString(s.quantity));
    if (std::isfinite(s.theta))
        text += fmt::format(" theta {:g}", s.theta);
    else if (!s.patch.empty())
        text += fmt::format(" patch {}", s.patch);
    return text;
}

namespace {

/// The patch `name`, or an InputError at `source` listing the mesh's patches.
const Patch& meshPatch(const PolyMesh& mesh, const std::string& name, const SourceLocation& source) {
    const Label id = mesh.findPatch(name);
    if (id >= 0)
        return mesh.patches()[id];
    std::vector<std::string> patchNames;
    for (const Patch& patch : mesh.patches())
        patchNames.push_back(patch.name);
    const std::string close = closestMatch(name, patchNames);
    throw InputError(source, fmt::format("the mesh has no patch '{}'{}; its patches are: {}", name,
                                         close.empty() ? "" : fmt::format(" (did you mean '{}'?)", close),
                                         fmt::join(patchNames, ", ")));
}

struct WallFace {
    double theta; // paper azimuth of the face centre [deg]
    Label face;
};

/// The faces of the layout's wall patches, sorted by azimuth.
std::vector<WallFace> wallFaces(const PolyMesh& mesh, const SensorLayout& layout) {
    const CylinderGeometry& cylinder = layout.cylinder;
    if (mesh.nSolutionDimensions() != 2)
        throw InputError(layout.positionsSource,
                         "surface sensors on the circle need a 2D mesh (one cell thick); patchProbes "
                         "place them on any mesh");
    std::vector<WallFace> faces;
    for (const std::string& name : cylinder.wallPatches) {
        const Patch& patch = meshPatch(mesh, name, layout.wallPatchesSource);
        for (Label f = patch.start; f < patch.end(); ++f) {
            const Vector& x = mesh.faceCentres()[f];
            // a polygonal wall's face centres lie just inside the circle; far off means a wrong frame
            const double r = (x - cylinder.centre).head<2>().norm();
            if (std::abs(r - cylinder.radius()) > 0.05 * cylinder.radius())
                throw InputError(
                    layout.positionsSource,
                    fmt::format("face {} of the wall patch '{}' is {:g} from the centre ({:g} {:g}), "
                                "not D/2 = {:g}: centre or diameter do not fit the mesh",
                                f, name, r, cylinder.centre.x(), cylinder.centre.y(), cylinder.radius()));
            faces.push_back({paperAzimuthOf(x, cylinder.centre), f});
        }
    }
    if (faces.size() < 2)
        throw InputError(layout.wallPatchesSource, "the wall patches have fewer than two faces");
    std::sort(faces.begin(), faces.end(),
              [](const WallFace& a, const WallFace& b) { return a.theta < b.theta; });
    return faces;
}

/// The point of segment ab nearest to x.
Vector nearestOnSegment(const Vector& x, const Vector& a, const Vector& b) {
    const Vector ab = b - a;
    const double length2 = ab.squaredNorm();
    const double t = length2 > 0.0 ? std::clamp((x - a).dot(ab) / length2, 0.0, 1.0) : 0.0;
    return a + t * ab;
}

/// The point of triangle abc nearest to x: x's projection onto the triangle's plane if it falls
/// inside (all three barycentric weights non-negative), else the nearest point of its edges.  The
/// projection is taken as the vertices' weighted sum, so that it lies exactly on an axis-aligned face.
Vector nearestOnTriangle(const Vector& x, const Vector& a, const Vector& b, const Vector& c) {
    const Vector n = (b - a).cross(c - a);
    const double area2 = n.squaredNorm();
    if (area2 > 0.0) {
        const Vector p = x - (x - a).dot(n) / area2 * n;
        // the weight of each vertex: the signed area of the sub-triangle opposite it, over the whole
        const double wa = (c - b).cross(p - b).dot(n) / area2;
        const double wb = (a - c).cross(p - c).dot(n) / area2;
        const double wc = 1.0 - wa - wb;
        if (wa >= 0.0 && wb >= 0.0 && wc >= 0.0)
            return wa * a + wb * b + wc * c;
    }
    Vector best = nearestOnSegment(x, a, b);
    for (const Vector& y : {nearestOnSegment(x, b, c), nearestOnSegment(x, c, a)})
        if ((y - x).squaredNorm() < (best - x).squaredNorm())
            best = y;
    return best;
}

struct WallPoint {
    Label face = -1;
    std::size_t patch = 0; // index into the layout's patches
    Vector point;          // on the face
    double distance = std::numeric_limits<double>::infinity();
};

/// The faces of the layout's `patches`, checked: each exists, is a wall and has faces.
std::vector<std::pair<Label, std::size_t>> patchFaces(const PolyMesh& mesh, const SensorLayout& layout) {
    std::vector<std::pair<Label, std::size_t>> faces; // (face, patch index)
    for (std::size_t k = 0; k < layout.patches.size(); ++k) {
        const Patch& patch = meshPatch(mesh, layout.patches[k], layout.patchesSource);
        // a wall or a plain patch (the paper's jets are patches in the cylinder's wall); not empty,
        // symmetry, cyclic or wedge patches, which hold no surface
        if (patch.type != "wall" && patch.type != "patch") {
            std::vector<std::string> surfaces;
            for (const Patch& p : mesh.patches())
                if (p.type == "wall" || p.type == "patch")
                    surfaces.push_back(p.name);
            throw InputError(layout.patchesSource,
                             fmt::format("the patch '{}' is of type {}: patch probes lie on wall or patch "
                                         "patches; the mesh's are: {}",
                                         patch.name, patch.type, fmt::join(surfaces, ", ")));
        }
        if (patch.size == 0)
            throw InputError(layout.patchesSource, fmt::format("the patch '{}' has no faces", patch.name));
        for (Label f = patch.start; f < patch.end(); ++f)
            faces.emplace_back(f, k);
    }
    return faces;
}

/// The point of the faces nearest to x.  Directions the mesh does not resolve (z in 2D) are left
/// out: x is moved to each face centre's plane in them, so a 2D sensor may be given at any z.
WallPoint nearestWallPoint(const PolyMesh& mesh, const std::vector<std::pair<Label, std::size_t>>& faces,
                           const Vector& x) {
    const Vector solved = mesh.solutionDirections().cast<double>();
    const auto& X = mesh.points();
    WallPoint best;
    for (const auto& [f, k] : faces) {
        const Vector& centre = mesh.faceCentres()[f];
        const Vector q = solved.cwiseProduct(x) + (Vector::Ones() - solved).cwiseProduct(centre);
        const auto face = mesh.faces()[f];
        for (std::size_t i = 0; i < face.size(); ++i) {
            // the face's triangles about its centre, as PolyMesh measures it
            const Vector y = nearestOnTriangle(q, centre, X[face[i]], X[face[(i + 1) % face.size()]]);
            const double d = (y - q).norm();
            if (d < best.distance)
                best = {f, k, y, d};
        }
    }
    return best;
}

/// The largest distance between two vertices of face f, in the directions the mesh resolves.
double faceSize(const PolyMesh& mesh, Label f) {
    const Vector solved = mesh.solutionDirections().cast<double>();
    const auto face = mesh.faces()[f];
    double size = 0.0;
    for (std::size_t i = 0; i < face.size(); ++i)
        for (std::size_t j = i + 1; j < face.size(); ++j)
            size =
                std::max(size, solved.cwiseProduct(mesh.points()[face[i]] - mesh.points()[face[j]]).norm());
    return size;
}

} // namespace

SensorArray::SensorArray(const PolyMesh& mesh, SensorLayout layout)
    : mesh_(mesh), layout_(std::move(layout)), stencils_(layout_.sensors.size()),
      cells_(layout_.sensors.size()) {
    const std::vector<Sensor>& sensors = layout_.sensors;

    std::vector<Vector> fieldPoints;
    std::vector<std::size_t> fieldSensors;
    bool anyOnCircle = false, anyOnPatches = false;
    for (std::size_t i = 0; i < sensors.size(); ++i) {
        if (sensors[i].kind == SensorKind::field) {
            fieldPoints.push_back(sensors[i].position);
            fieldSensors.push_back(i);
        } else if (std::isfinite(sensors[i].theta)) {
            anyOnCircle = true;
        } else {
            anyOnPatches = true;
        }
    }
    if (!fieldPoints.empty()) {
        const PointInterpolator interpolator(mesh, fieldPoints, layout_.positionsSource.str());
        for (std::size_t k = 0; k < fieldSensors.size(); ++k) {
            stencils_[fieldSensors[k]] = interpolator.stencils()[k];
            cells_[fieldSensors[k]] = {interpolator.cells()[k]};
        }
    }

    if (anyOnCircle) {
        const std::vector<WallFace> faces = wallFaces(mesh, layout_);
        const auto byTheta = [](double theta, const WallFace& f) { return theta < f.theta; };
        for (std::size_t i = 0; i < sensors.size(); ++i) {
            if (sensors[i].kind != SensorKind::surface || !std::isfinite(sensors[i].theta))
                continue;
            // the faces A, B with θ_A ≤ θ < θ_B, cyclically
            const double theta = sensors[i].theta;
            const auto next = std::upper_bound(faces.begin(), faces.end(), theta, byTheta);
            const WallFace& b = next == faces.end() ? faces.front() : *next;
            const WallFace& a = next == faces.begin() ? faces.back() : *(next - 1);
            const double t = wrapDegrees(theta - a.theta) / wrapDegrees(b.theta - a.theta);
            const Label cellA = mesh.owner()[a.face], cellB = mesh.owner()[b.face];
            stencils_[i] =
                PointStencil::blend(PointStencil::extrapolation(mesh, cellA, sensors[i].position),
                                    PointStencil::extrapolation(mesh, cellB, sensors[i].position), t);
            cells_[i] = {cellA, cellB};
        }
    }

    if (anyOnPatches) {
        const std::vector<std::pair<Label, std::size_t>> faces = patchFaces(mesh, layout_);
        const Vector solved = mesh.solutionDirections().cast<double>();
        for (std::size_t i = 0; i < sensors.size(); ++i) {
            Sensor& s = layout_.sensors[i];
            if (s.kind != SensorKind::surface || std::isfinite(s.theta))
                continue;
            const WallPoint w = nearestWallPoint(mesh, faces, s.position);
            // the sensor reads at the nearest point, keeping the given coordinates the mesh does not resolve
            const Vector foot =
                solved.cwiseProduct(w.point) + (Vector::Ones() - solved).cwiseProduct(s.position);
            const double size = faceSize(mesh, w.face);
            if (w.distance > size)
                throw InputError(
                    layout_.positionsSource,
                    fmt::format("point {} ({:g} {:g} {:g}) is {:.3g} from the patches [{}] (nearest: ({:.4g} "
                                "{:.4g} {:.4g}) on face {} of '{}'), more than that face's size {:.3g}: a "
                                "sensor must lie on the patches",
                                i, s.position.x(), s.position.y(), s.position.z(), w.distance,
                                fmt::join(layout_.patches, ", "), foot.x(), foot.y(), foot.z(), w.face,
                                layout_.patches[w.patch], size));
            s.position = foot;
            s.patch = layout_.patches[w.patch];
            const Label cell = mesh.owner()[w.face];
            stencils_[i] = PointStencil::extrapolation(mesh, cell, s.position);
            cells_[i] = {cell};
        }
    }

    for (const Sensor& s : sensors) {
        if (s.quantity == SensorQuantity::U) {
            columns_.push_back("Ux_" + s.name);
            columns_.push_back("Uy_" + s.name);
        } else {
            columns_.push_back("p_" + s.name);
        }
    }
}

Eigen::VectorXd SensorArray::sample(const VolField& p, const VolField& U) const {
    DFDRL_ASSERT(&p.mesh() == &mesh_ && &U.mesh() == &mesh_);
    Eigen::VectorXd readings(nReadings());
    Eigen::Index k = 0;
    for (std::size_t i = 0; i < stencils_.size(); ++i) {
        if (layout_.sensors[i].quantity == SensorQuantity::U) {
            readings[k++] = stencils_[i].evaluate(U, 0);
            readings[k++] = stencils_[i].evaluate(U, 1);
        } else {
            readings[k++] = stencils_[i].evaluate(p, 0);
        }
    }
    return readings;
}

namespace {

SensorLayout functionObjectLayout(const Dictionary& d, const FunctionObjectContext& ctx) {
    if (d.has("layout"))
        return SensorLayout::read(d);
    return SensorLayout::readFile(ctx.caseDir / "constant" / "sensorProperties");
}

std::vector<std::string> headerLines(const SensorLayout& layout) {
    std::vector<std::string> lines{"Sensors: layout " + layout.name};
    for (std::size_t i = 0; i < layout.sensors.size(); ++i)
        lines.push_back(fmt::format("Sensor {} {}", i, describe(layout.sensors[i])));
    return lines;
}

std::vector<std::string> withTime(std::vector<std::string> columns) {
    columns.insert(columns.begin(), "Time");
    return columns;
}

} // namespace

Sensors::Sensors(const std::string& name, const Dictionary& d, const FunctionObjectContext& ctx)
    : FunctionObject(name), array_(ctx.mesh, functionObjectLayout(d, ctx)),
      file_(ctx.outputDir / "sensors.dat", headerLines(array_.layout()), withTime(array_.columnNames())) {}

void Sensors::execute(const FlowView& flow) {
    const Eigen::VectorXd readings = array_.sample(flow.p, flow.U);
    file_.writeRow(flow.time, std::vector<double>(readings.data(), readings.data() + readings.size()));
}

} // namespace dfdrl
