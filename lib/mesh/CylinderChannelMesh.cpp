#include "mesh/CylinderChannelMesh.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <numbers>
#include <numeric>
#include <optional>
#include <unordered_map>

#include "core/Error.hpp"
#include "io/Dictionary.hpp"
#include "mesh/Azimuth.hpp"
#include "mesh/Renumber.hpp"

namespace dfdrl {

namespace {

// ---------------------------------------------------------------------------------------------
// One-dimensional node distributions: n intervals on [a, b], n + 1 nodes, both ends exact.
// ---------------------------------------------------------------------------------------------

/// Nodes a, a + h_0, a + h_0 + h_1, ... rescaled so the last one is exactly b.
std::vector<double> nodesFromSpacings(double a, double b, const std::vector<double>& spacing) {
    double sum = 0.0;
    for (double h : spacing)
        sum += h;
    std::vector<double> x(spacing.size() + 1);
    x[0] = a;
    double run = 0.0;
    for (std::size_t k = 0; k + 1 < spacing.size(); ++k) {
        run += spacing[k];
        x[k + 1] = a + (b - a) * (run / sum);
    }
    x.back() = b;
    return x;
}

std::vector<double> uniformNodes(double a, double b, int n) {
    return nodesFromSpacings(a, b, std::vector<double>(n, 1.0));
}

/// Ratio g of a geometric series of n spacings starting at h0 that adds up to `length`
/// (g < 1 when n h0 > length).  Needs h0 < length for n > 1.
double geometricRatio(double length, int n, double h0) {
    const double target = length / h0;
    if (n == 1 || std::abs(target - n) <= 1e-12 * n)
        return 1.0;
    auto seriesSum = [n](double g) {
        double s = 0.0, term = 1.0;
        for (int k = 0; k < n; ++k, term *= g)
            s += term;
        return s;
    };
    // The sum increases with g; at g = 0 it is 1 < target, at g = target^(1/(n-1)) it is >= target.
    double lo = target > n ? 1.0 : 0.0;
    double hi = target > n ? std::pow(target, 1.0 / (n - 1)) : 1.0;
    for (int it = 0; it < 200 && hi - lo > 1e-15 * hi; ++it) {
        const double mid = 0.5 * (lo + hi);
        (seriesSum(mid) < target ? lo : hi) = mid;
    }
    return 0.5 * (lo + hi);
}

/// n intervals on [a, b] whose first one (at a) is h0, the others growing (or shrinking)
/// geometrically.  `key` names the cell count in the error when h0 leaves no room for them.
std::vector<double> geometricNodes(double a, double b, int n, double h0, const char* key) {
    if (n > 1 && !(h0 < b - a))
        throw InputError(
            fmt::format("cylinder channel mesh: {} = {} cells do not fit in {:g} m next to the O-grid "
                        "square's cells of {:g} m (use 1, or a smaller resolution.boxHalfWidth)",
                        key, n, b - a, h0));
    const double g = geometricRatio(b - a, n, h0);
    // Neighbouring cells differing by more than a factor of two, or cells of one block ranging
    // over more than a factor of 50 (too many cells: they shrink towards nothing), are no grading.
    const double range = std::pow(std::max(g, 1.0 / g), n - 1);
    if (g < 0.5 || g > 2.0 || range > 50.0)
        throw InputError(
            fmt::format("cylinder channel mesh: {} = {} cells over {:g} m, starting from the O-grid "
                        "square's cells of {:g} m, would change size by a factor {:.3g} per cell ({:.3g} "
                        "over the block); choose a count nearer {:.0f}",
                        key, n, b - a, h0, g, range, (b - a) / h0));
    std::vector<double> h(n);
    for (int k = 0; k < n; ++k)
        h[k] = h0 * std::pow(g, k);
    return nodesFromSpacings(a, b, h);
}

/// As geometricNodes(), with the prescribed spacing h1 at the end b instead.
std::vector<double> geometricNodesToEnd(double a, double b, int n, double h1, const char* key) {
    const std::vector<double> fromEnd = geometricNodes(0.0, b - a, n, h1, key);
    std::vector<double> x(n + 1);
    for (int k = 0; k <= n; ++k)
        x[k] = b - fromEnd[n - k];
    x[0] = a;
    x[n] = b;
    return x;
}

/// n intervals on [a, b] starting with spacing h0 and ending with h1.  The logarithm of the
/// spacing is quadratic in the interval index,
///     h_k = h0 exp(k α + β k (k − n + 1)),   α = ln(h1/h0) / (n − 1),
/// so both ends are exact, the growth ratio varies linearly (smoothly) along the line, and the
/// spacings sum to b − a for one β (the sum decreases monotonically in β).  Empty when no such
/// distribution exists (b − a <= h0 + h1 with n >= 3).
std::optional<std::vector<double>> twoSidedNodes(double a, double b, int n, double h0, double h1) {
    const double length = b - a;
    if (n == 1)
        return std::vector<double>{a, b};
    if (n == 2)
        return std::vector<double>{a, a + length * h0 / (h0 + h1), b};
    if (std::abs(h0 - length / n) <= 1e-12 * h0 && std::abs(h1 - length / n) <= 1e-12 * h1)
        return uniformNodes(a, b, n);
    if (length <= (h0 + h1) * (1.0 + 1e-9))
        return std::nullopt;
    const double alpha = std::log(h1 / h0) / (n - 1);
    auto spacings = [&](double beta) {
        std::vector<double> h(n);
        for (int k = 0; k < n; ++k)
            h[k] = h0 * std::exp(k * alpha + beta * k * (k - n + 1.0));
        return h;
    };
    auto total = [&](double beta) {
        double s = 0.0;
        for (int k = 0; k < n; ++k)
            s += h0 * std::exp(k * alpha + beta * k * (k - n + 1.0));
        return s;
    };
    // Interior exponents reach |β| (n−1)²/4; ±60 brackets any sensible length.
    const double betaMax = 240.0 / ((n - 1.0) * (n - 1.0));
    double lo = -betaMax, hi = betaMax;
    if (total(lo) < length || total(hi) > length)
        return std::nullopt;
    for (int it = 0; it < 200 && hi - lo > 1e-14 * betaMax; ++it) {
        const double mid = 0.5 * (lo + hi);
        (total(mid) > length ? lo : hi) = mid;
    }
    return nodesFromSpacings(a, b, spacings(0.5 * (lo + hi)));
}

// ---------------------------------------------------------------------------------------------
// Division of the cylinder wall
// ---------------------------------------------------------------------------------------------

/// A jet arc in math angles [deg]: from `lo` to `lo + width`, counter-clockwise.
struct MathArc {
    double lo;
    double width;
    Label patch; // index among the jets
};

std::vector<MathArc> jetMathArcs(const std::vector<JetArc>& jets) {
    std::vector<MathArc> arcs;
    for (std::size_t k = 0; k < jets.size(); ++k) {
        const double centre = paperAzimuthToMathAngle(jets[k].theta);
        arcs.push_back({wrapDegrees(centre - 0.5 * jets[k].width), jets[k].width, static_cast<Label>(k)});
    }
    std::sort(arcs.begin(), arcs.end(), [](const MathArc& x, const MathArc& y) { return x.lo < y.lo; });
    return arcs;
}

/// The wall nodes of the O-grid ring.  Node 0 is the corner node nearest to φ = −45°, and the
/// nodes go counter-clockwise; corner[k] is the node joined to the k-th corner of the square
/// (k = 0..3 at φ ≈ −45°, 45°, 135°, 225°; corner[4] = nNodes closes the loop).
struct WallDivision {
    std::vector<double> phi;      // math angle [rad], increasing (unwrapped) from phi[0]
    std::vector<Label> facePatch; // per wall face (node i to i+1): -1 = cylinder, else jet index
    std::array<Label, 5> corner{};

    Label size() const { return static_cast<Label>(phi.size()); }
};

/// The wall division.  Jet-arc ends are nodes and each jet has `cellsAcrossJet` equal faces.
/// The diagonals φ = −45°, 45°, 135°, 225° are nodes too unless they fall inside a jet or
/// within half a face of a jet end (then the corner line starts at the nearest node instead,
/// so the jets never move).  The pieces in between get about 360°/cellsAroundCylinder per
/// face, graded smoothly from the jet spacing where they meet a jet.
WallDivision divideWall(const CylinderChannelSettings& s) {
    const double target = 360.0 / s.cellsAroundCylinder;
    const std::vector<MathArc> arcs = jetMathArcs(s.jets);

    // Break points around the circle, as (angle, spacing wanted there, jet starting there or -1).
    struct Break {
        double angle;   // [deg], in [start, start + 360)
        double spacing; // face size wanted next to this point outside jets
        Label jet;      // the jet whose arc starts here, or -1
    };
    const double start = arcs.empty() ? -45.0 : arcs.front().lo;
    auto unwrap = [&](double deg) { return start + wrapDegrees(deg - start); };
    std::vector<Break> breaks;
    for (const MathArc& arc : arcs) {
        const double h = arc.width / s.cellsAcrossJet;
        breaks.push_back({unwrap(arc.lo), h, arc.patch});
        breaks.push_back({unwrap(arc.lo) + arc.width, h, -1});
    }
    for (int k = 0; k < 4; ++k) {
        const double corner = unwrap(-45.0 + 90.0 * k);
        bool keep = true;
        for (const MathArc& arc : arcs) {
            double d = wrapDegrees(corner - arc.lo); // from the arc start, counter-clockwise
            if (d < arc.width + 0.5 * target || d > 360.0 - 0.5 * target)
                keep = false;
        }
        if (keep)
            breaks.push_back({corner, target, -1});
    }
    std::sort(breaks.begin(), breaks.end(), [](const Break& x, const Break& y) { return x.angle < y.angle; });

    std::vector<double> deg{breaks.front().angle}; // node angles, increasing
    std::vector<Label> patches;                    // per face
    for (std::size_t m = 0; m < breaks.size(); ++m) {
        const Break& from = breaks[m];
        const Break& to =
            m + 1 < breaks.size() ? breaks[m + 1] : Break{breaks.front().angle + 360.0, 0.0, -1};
        const double spacingTo = m + 1 < breaks.size() ? to.spacing : breaks.front().spacing;
        const double length = to.angle - from.angle;
        if (length <= 1e-9)
            continue; // touching jets
        std::vector<double> nodes;
        if (from.jet >= 0) {
            nodes = uniformNodes(from.angle, to.angle, s.cellsAcrossJet);
        } else {
            const int n = std::max(1, static_cast<int>(std::lround(length / target)));
            const std::optional<std::vector<double>> graded =
                twoSidedNodes(from.angle, to.angle, n, from.spacing, spacingTo);
            nodes = graded ? *graded : uniformNodes(from.angle, to.angle, n);
        }
        deg.insert(deg.end(), nodes.begin() + 1, nodes.end());
        patches.insert(patches.end(), nodes.size() - 1, from.jet);
    }
    deg.pop_back(); // the loop closes on the first node

    // Corners: the nodes nearest to the diagonals (exactly on them unless a jet is in the way).
    const Label n = static_cast<Label>(deg.size());
    std::array<Label, 4> corner{};
    for (int k = 0; k < 4; ++k) {
        double best = 1e300;
        for (Label i = 0; i < n; ++i) {
            double d = wrapDegrees(deg[i] - (-45.0 + 90.0 * k));
            d = std::min(d, 360.0 - d);
            if (d < best) {
                best = d;
                corner[k] = i;
            }
        }
    }
    // Rotate so that corner 0 is node 0.
    WallDivision w;
    const Label shift = corner[0];
    w.phi.resize(n);
    w.facePatch.resize(n);
    for (Label i = 0; i < n; ++i) {
        const Label old = (i + shift) % n;
        w.phi[i] = degreesToRadians(deg[old] + (i + shift >= n ? 360.0 : 0.0));
        w.facePatch[i] = patches[old];
    }
    for (int k = 0; k < 4; ++k)
        w.corner[k] = (corner[k] - shift + n) % n;
    w.corner[4] = n;
    for (int k = 0; k < 4; ++k)
        if (w.corner[k + 1] - w.corner[k] < 2)
            throw InputError(
                fmt::format("cylinder channel mesh: the cylinder's {} faces do not reach all four sides "
                            "of the O-grid square with two faces each (jets too wide or "
                            "resolution.cellsAroundCylinder too small)",
                            n));
    return w;
}

// ---------------------------------------------------------------------------------------------
// Nodes, merged across blocks by their exact coordinates
// ---------------------------------------------------------------------------------------------

/// Blocks that share an edge build its nodes from the same coordinate arrays, so shared nodes
/// have bitwise-identical coordinates and can be merged by an exact lookup.
class NodeSet {
public:
    Label add(double x, double y) {
        const Key k{bits(x), bits(y)};
        const auto [it, inserted] = index_.try_emplace(k, static_cast<Label>(xy_.size()));
        if (inserted)
            xy_.push_back({x, y});
        return it->second;
    }
    /// A node that must exist already (an edge shared with a block built before).
    Label existing(double x, double y) const {
        const auto it = index_.find(Key{bits(x), bits(y)});
        if (it == index_.end())
            throw MeshError(
                fmt::format("cylinder channel mesh: block edges do not match at ({:.17g}, {:.17g})", x, y));
        return it->second;
    }
    /// A node nobody else shares (ring interior, cylinder wall).
    Label addUnique(double x, double y) {
        xy_.push_back({x, y});
        return static_cast<Label>(xy_.size()) - 1;
    }
    const std::vector<std::array<double, 2>>& coordinates() const { return xy_; }

private:
    struct Key {
        std::uint64_t x, y;
        bool operator==(const Key&) const = default;
    };
    struct KeyHash {
        std::size_t operator()(const Key& k) const {
            return std::hash<std::uint64_t>()(k.x * 0x9E3779B97F4A7C15ull ^ k.y);
        }
    };
    static std::uint64_t bits(double v) {
        v = v == 0.0 ? 0.0 : v; // -0.0 and 0.0 are the same node
        std::uint64_t b;
        std::memcpy(&b, &v, sizeof b);
        return b;
    }
    std::unordered_map<Key, Label, KeyHash> index_;
    std::vector<std::array<double, 2>> xy_;
};

// ---------------------------------------------------------------------------------------------
// The O-grid ring: one grid line per wall node, from the wall to the square
// ---------------------------------------------------------------------------------------------

using Point2 = Eigen::Vector2d;

/// How strongly the ring's lines turn to meet the square at right angles.  A line that meets
/// side k at side coordinate s ∈ [−1, 1] (corner to corner) arrives at angle
/// β = 45° sign(s) |s|^p from the side normal: the diagonals (|s| = 1) stay diagonal, lines near
/// the middle of a side arrive almost normal (orthogonal to the Cartesian block beyond).
/// p = 1 would be (nearly) straight radial lines; larger p moves the non-orthogonality into
/// the corner cells.
constexpr double cornerBlendExponent = 3.0;

/// The cubic Hermite curve from a (tangent ta) to b (tangent tb), u ∈ [0, 1].
struct HermiteCurve {
    Point2 a, b, ta, tb; // tangents already scaled

    Point2 at(double u) const {
        const double u2 = u * u, u3 = u2 * u;
        return (2 * u3 - 3 * u2 + 1) * a + (u3 - 2 * u2 + u) * ta + (-2 * u3 + 3 * u2) * b + (u3 - u2) * tb;
    }
};

/// A curve as a fine polyline with its cumulative arc length, for placing nodes by arc length.
struct Polyline {
    std::vector<Point2> p;
    std::vector<double> s; // s[0] = 0

    void add(const Point2& q) {
        s.push_back(p.empty() ? 0.0 : s.back() + (q - p.back()).norm());
        p.push_back(q);
    }
    double length() const { return s.back(); }

    /// Points at the arc lengths `at` (increasing), interpolated linearly between samples.
    std::vector<Point2> pointsAt(const std::vector<double>& at) const {
        std::vector<Point2> out(at.size());
        std::size_t seg = 0;
        for (std::size_t j = 0; j < at.size(); ++j) {
            while (seg + 2 < s.size() && s[seg + 1] < at[j])
                ++seg;
            const double t = (at[j] - s[seg]) / (s[seg + 1] - s[seg]);
            out[j] = p[seg] + t * (p[seg + 1] - p[seg]);
        }
        return out;
    }
};

Point2 rotate(const Point2& v, double angle) {
    const double c = std::cos(angle), sn = std::sin(angle);
    return {c * v.x() - sn * v.y(), sn * v.x() + c * v.y()};
}

/// The side of the square (0..3) that wall node i is joined to (a corner node starts its side).
int sideOf(const WallDivision& wall, Label i) {
    int k = 0;
    while (!(i >= wall.corner[k] && i < wall.corner[k + 1]))
        ++k;
    return k;
}

/// How late the ring's layers turn from circles into the square.  Along line i, node j sits at
///     s_ij = s_ref,j + g(j/n) (s_own,ij − s_ref,j),   g(t) = 1 − (1 − t^m)²,
/// where s_own is the line's own graded distribution (first cell height to the square's cell
/// size over its length) and s_ref that of the shortest line (to the middle of a side).  Near
/// the wall g ≈ 0: every line has the same distribution, so the layers are circles orthogonal
/// to the radial lines; the diagonals' extra length is taken up in the outer layers only, where
/// g rises to 1 (and g'(1) = 0 keeps the end spacing).  On gridII, m = 8 leaves 272 faces above
/// 30° of non-orthogonality where every line's own distribution (g = 1) gives 1512, and checkMesh's
/// average drops from 9.8° to 5.9°, at the same size ratio of neighbouring cells (1.26 against 1.30).
constexpr double layerRoundnessExponent = 8.0;

/// The ring's lines run straight and radially over this fraction of the way from the wall to
/// the middle of a side (about the first ten cells): the cells in the boundary layer are then
/// exactly orthogonal (below 1° for gridII within ten first-cell heights of the wall).
constexpr double radialFraction = 0.1;

/// Points of the ring, row i (wall node i, counter-clockwise) by column j (0 = wall, nR = square):
/// P[i (nR + 1) + j].  Line i runs radially from the wall (radialFraction), then along a cubic
/// Hermite curve that arrives at its node on the square at the angle β from the side normal.
std::vector<Point2> ringPoints(const WallDivision& wall, const std::vector<Point2>& outer,
                               const std::vector<double>& sideCoord, const std::array<double, 4>& sideCell,
                               const Point2& centre, double radius, int nR, double firstCellHeight) {
    const Label nT = wall.size();
    constexpr int nSamples = 256; // per line, for its arc length
    struct RingLine {
        Polyline curve;
        double hEnd; // last spacing: the square's cell size, normal to the side
    };
    std::vector<RingLine> lines(nT);
    for (Label i = 0; i < nT; ++i) {
        const int k = sideOf(wall, i);
        const Point2 radial(std::cos(wall.phi[i]), std::sin(wall.phi[i]));
        const Point2 a = centre + radius * radial;
        const Point2 normal =
            rotate(Point2(1.0, 0.0), 0.5 * std::numbers::pi * k); // outward normal of side k
        const double sc = sideCoord[i];
        const double beta =
            0.25 * std::numbers::pi * (sc < 0 ? -1.0 : 1.0) * std::pow(std::abs(sc), cornerBlendExponent);
        // straight and radial through the inner part of the ring, then bending towards the square
        const double halfWidth = (outer[i] - centre).cwiseAbs().maxCoeff(); // the square's half-width
        const Point2 bend = a + radialFraction * (halfWidth - radius) * radial;
        const double chord = (outer[i] - bend).norm();
        const HermiteCurve outerPart{bend, outer[i], chord * radial, chord * rotate(normal, beta)};
        RingLine& line = lines[i];
        line.curve.add(a);
        line.curve.add(bend);
        for (int m = 1; m <= nSamples; ++m)
            line.curve.add(outerPart.at(static_cast<double>(m) / nSamples));
        // a corner node's last cell sits against both sides: their mean size
        const double cell = i == wall.corner[k] ? 0.5 * (sideCell[k] + sideCell[(k + 3) % 4]) : sideCell[k];
        line.hEnd = cell / std::cos(beta);
    }

    auto graded = [&](const RingLine& line) {
        const std::optional<std::vector<double>> along =
            twoSidedNodes(0.0, line.curve.length(), nR, firstCellHeight, line.hEnd);
        if (!along)
            throw InputError(fmt::format("cylinder channel mesh: cannot grade {} ring cells from "
                                         "resolution.firstCellHeight = {:g} to {:g} over {:g}; lower "
                                         "firstCellHeight or ringCells",
                                         nR, firstCellHeight, line.hEnd, line.curve.length()));
        return *along;
    };
    const auto shortest =
        std::min_element(lines.begin(), lines.end(), [](const RingLine& x, const RingLine& y) {
            return x.curve.length() < y.curve.length();
        });
    const std::vector<double> reference = graded(*shortest);
    // Too many ring cells for the growth from the first cell to the square's cells: the spacing
    // would dip below the first cell and bunch the layers near the wall.
    for (int j = 1; j < nR; ++j)
        if (reference[j + 1] - reference[j] < (1.0 - 1e-9) * firstCellHeight) {
            const double length = shortest->curve.length(), hEnd = shortest->hEnd;
            const double g = (length - firstCellHeight) / (length - hEnd); // geometric from h1 to hEnd
            throw InputError(fmt::format(
                "cylinder channel mesh: resolution.ringCells = {} is too many to grow from "
                "firstCellHeight = {:g} to the square's cells of {:g} over {:g}: the cells "
                "would shrink away from the wall; use at most about {:.0f}",
                nR, firstCellHeight, hEnd, length, 1.0 + std::log(hEnd / firstCellHeight) / std::log(g)));
        }

    std::vector<Point2> P(static_cast<std::size_t>(nT) * (nR + 1));
    for (Label i = 0; i < nT; ++i) {
        std::vector<double> along = graded(lines[i]);
        for (int j = 1; j < nR; ++j) {
            const double t = static_cast<double>(j) / nR;
            const double g = 1.0 - std::pow(1.0 - std::pow(t, layerRoundnessExponent), 2.0);
            along[j] = reference[j] + g * (along[j] - reference[j]);
        }
        for (int j = 1; j <= nR; ++j)
            if (!(along[j] > along[j - 1]))
                throw InputError(
                    fmt::format("cylinder channel mesh: the O-grid ring folds (line {}, layer {}): "
                                "lower resolution.ringCells or firstCellHeight, or widen boxHalfWidth",
                                i, j));
        const std::vector<Point2> pts = lines[i].curve.pointsAt(along);
        for (int j = 0; j <= nR; ++j)
            P[static_cast<std::size_t>(i) * (nR + 1) + j] = pts[j];
        P[static_cast<std::size_t>(i) * (nR + 1)] = lines[i].curve.p.front(); // exact ends
        P[static_cast<std::size_t>(i) * (nR + 1) + nR] = outer[i];
    }
    return P;
}

// ---------------------------------------------------------------------------------------------
// Assembly of the extruded mesh
// ---------------------------------------------------------------------------------------------

enum PatchId : Label {
    inletPatch = 0,
    outletPatch = 1,
    wallsPatch = 2,
    cylinderPatch = 3,
    firstJetPatch = 4
};

struct QuadMesh {
    NodeSet nodes;
    std::vector<std::array<Label, 4>> cells; // counter-clockwise
    // per node: for wall node i, the patch of the wall face from node i to node i + 1; else -1
    std::vector<Label> wallFacePatch;
};

} // namespace

// ---------------------------------------------------------------------------------------------
// Presets and validation
// ---------------------------------------------------------------------------------------------

std::vector<std::string> cylinderChannelPresetNames() {
    return {"coarse", "gridI", "gridII", "gridIII", "fine"};
}

CylinderChannelSettings cylinderChannelPreset(const std::string& name) {
    CylinderChannelSettings s; // gridII
    auto set = [&s](int around, int jet, int ring, double h1, int up, int down, int below, int above) {
        s.cellsAroundCylinder = around;
        s.cellsAcrossJet = jet;
        s.ringCells = ring;
        s.firstCellHeight = h1;
        s.cellsUpstream = up;
        s.cellsDownstream = down;
        s.cellsBelow = below;
        s.cellsAbove = above;
    };
    //      faces around, across a jet, ring cells, first cell [m], upstream, downstream, below, above
    if (name == "coarse")
        set(108, 3, 14, 1.0e-3, 8, 46, 9, 10);
    else if (name == "gridI")
        set(128, 4, 26, 6.0e-4, 11, 148, 13, 14);
    else if (name == "gridII")
        set(176, 4, 30, 5.0e-4, 12, 115, 15, 16);
    else if (name == "gridIII")
        set(216, 6, 44, 3.0e-4, 18, 256, 22, 24);
    else if (name == "fine") // gridII refined twice in each direction
        set(352, 8, 60, 2.5e-4, 24, 230, 30, 32);
    else
        throw InputError(fmt::format("unknown cylinder channel mesh preset '{}'; valid choices are: {}", name,
                                     fmt::join(cylinderChannelPresetNames(), ", ")));
    return s;
}

namespace {

bool isWord(const std::string& name) {
    const auto wordChar = [](char c) { return std::isalnum(static_cast<unsigned char>(c)) || c == '_'; };
    return !name.empty() && !std::isdigit(static_cast<unsigned char>(name[0])) &&
           std::all_of(name.begin(), name.end(), wordChar);
}

// Jet faces narrower than this are below the 1e-9° at which the wall division merges nodes.
constexpr double minJetFaceDegrees = 1e-6;

} // namespace

void validate(const CylinderChannelSettings& s) {
    auto fail = [](const std::string& what) { throw InputError("cylinder channel mesh: " + what); };
    auto positive = [&](const char* key, double v) {
        if (!(v > 0.0) || !std::isfinite(v))
            fail(fmt::format("{} = {:g} must be positive", key, v));
    };
    positive("geometry.length", s.length);
    positive("geometry.height", s.height);
    positive("geometry.diameter", s.diameter);
    positive("geometry.thickness", s.thickness);
    positive("resolution.boxHalfWidth", s.boxHalfWidth);
    positive("resolution.firstCellHeight", s.firstCellHeight);

    const double b = s.boxHalfWidth, r = s.radius(), xc = s.centre.x(), yc = s.centre.y();
    if (!(b > 1.1 * r))
        fail(fmt::format(
            "resolution.boxHalfWidth = {:g} must exceed the cylinder radius {:g} by 10% at least", b, r));
    if (!(xc - b > 0.0 && xc + b < s.length && yc - b > 0.0 && yc + b < s.height))
        fail(fmt::format(
            "the O-grid square [{:g}, {:g}] x [{:g}, {:g}] (centre ± resolution.boxHalfWidth) must lie "
            "inside the channel [0, {:g}] x [0, {:g}]",
            xc - b, xc + b, yc - b, yc + b, s.length, s.height));

    auto atLeast = [&](const char* key, int v, int min) {
        if (v < min)
            fail(fmt::format("{} = {} must be at least {}", key, v, min));
    };
    atLeast("resolution.cellsAroundCylinder", s.cellsAroundCylinder, 8);
    atLeast("resolution.cellsAcrossJet", s.cellsAcrossJet, 1);
    atLeast("resolution.ringCells", s.ringCells, 2);
    atLeast("resolution.cellsUpstream", s.cellsUpstream, 1);
    atLeast("resolution.cellsDownstream", s.cellsDownstream, 1);
    atLeast("resolution.cellsBelow", s.cellsBelow, 1);
    atLeast("resolution.cellsAbove", s.cellsAbove, 1);
    // Checked before any node is placed: a typo such as cellsDownstream: 2e9 would otherwise spend
    // minutes (and all the memory) before failing.
    const double around = s.cellsAroundCylinder;
    const double cells = around * s.ringCells + (s.cellsUpstream + s.cellsDownstream + around / 4.0) *
                                                    (s.cellsBelow + s.cellsAbove + around / 4.0);
    if (cells > maxCylinderChannelCells)
        fail(fmt::format("the resolution gives about {:.3g} cells, more than the {:g} allowed", cells,
                         double(maxCylinderChannelCells)));
    // The ring must hold the first cell and the square's cell size with room to grade between.
    const double squareCell = 2.0 * b / (0.25 * s.cellsAroundCylinder);
    if (!(s.firstCellHeight + squareCell < 0.9 * (b - r)))
        fail(fmt::format(
            "resolution.firstCellHeight = {:g} is too large for the ring between the cylinder and the "
            "square ({:g} wide, cells of about {:g} at the square)",
            s.firstCellHeight, b - r, squareCell));
    // ... and its cells must be larger than the first one on average, or they would shrink outwards.
    if (!(s.firstCellHeight < (b - r) / s.ringCells))
        fail(fmt::format(
            "resolution.ringCells = {} cells across the ring ({:g} wide at its narrowest) would be "
            "smaller than resolution.firstCellHeight = {:g} on average; use fewer ring cells, a lower "
            "first cell or a wider resolution.boxHalfWidth",
            s.ringCells, b - r, s.firstCellHeight));

    const std::vector<std::string> reserved{"inlet", "outlet", "walls", "cylinder", "frontAndBack"};
    for (std::size_t k = 0; k < s.jets.size(); ++k) {
        const JetArc& j = s.jets[k];
        const std::string key = fmt::format("jets[{}]", k);
        if (j.name.empty())
            fail(key + ": the jet needs a name (its patch name)");
        if (std::find(reserved.begin(), reserved.end(), j.name) != reserved.end())
            fail(fmt::format("{}: '{}' is already a patch name (reserved: {})", key, j.name,
                             fmt::join(reserved, ", ")));
        for (std::size_t m = 0; m < k; ++m)
            if (s.jets[m].name == j.name)
                fail(fmt::format("{}: the name '{}' is used by jets[{}] too", key, j.name, m));
        if (!isWord(j.name))
            fail(fmt::format(
                "{}: the name '{}' must be a word (letters, digits and _, not starting with a digit): "
                "it becomes a patch name in the mesh files",
                key, j.name));
        if (!(j.width > 0.0 && j.width < 180.0))
            fail(fmt::format("{} '{}': width = {:g}° must be in (0°, 180°)", key, j.name, j.width));
        if (!(j.width / s.cellsAcrossJet >= minJetFaceDegrees))
            fail(fmt::format("{} '{}': width = {:g}° over resolution.cellsAcrossJet = {} faces makes faces "
                             "narrower than {:g}°, which the wall division cannot resolve",
                             key, j.name, j.width, s.cellsAcrossJet, minJetFaceDegrees));
        if (!std::isfinite(j.theta))
            fail(fmt::format("{} '{}': theta must be a number", key, j.name));
        for (std::size_t m = 0; m < k; ++m) {
            const JetArc& o = s.jets[m];
            double d = std::abs(wrapDegrees(j.theta - o.theta));
            d = std::min(d, 360.0 - d);
            if (d < 0.5 * (j.width + o.width) - 1e-9)
                fail(fmt::format("{} '{}' (θ = {:g}° ± {:g}°) overlaps jets[{}] '{}' (θ = {:g}° ± {:g}°)",
                                 key, j.name, j.theta, 0.5 * j.width, m, o.name, o.theta, 0.5 * o.width));
        }
    }
}

// ---------------------------------------------------------------------------------------------
// The mesh
// ---------------------------------------------------------------------------------------------

PolyMesh buildCylinderChannelMesh(const CylinderChannelSettings& s) {
    validate(s);
    const double R = s.radius(), b = s.boxHalfWidth;
    const double xc = s.centre.x(), yc = s.centre.y();
    const double x0 = xc - b, x1 = xc + b, y0 = yc - b, y1 = yc + b;
    const Point2 c(xc, yc);

    // 1. The wall division and, from it, the nodes on the four sides of the square: a wall node
    //    at fraction t of its quadrant's angle goes to fraction t along its side, so a uniform
    //    wall division gives uniform sides.
    const WallDivision wall = divideWall(s);
    const Label nT = wall.size();
    // square corners, counter-clockwise from (x1, y0); side k runs from corner k to corner k+1
    const std::array<Point2, 4> corner{Point2(x1, y0), Point2(x1, y1), Point2(x0, y1), Point2(x0, y0)};
    std::vector<Point2> outer(nT);     // ring nodes on the square
    std::vector<double> sideCoord(nT); // s ∈ [−1, 1] along the side (corner nodes: −1)
    std::array<double, 4> sideCell{};  // mean cell size along each side
    for (int k = 0; k < 4; ++k) {
        const Label i0 = wall.corner[k], i1 = wall.corner[k + 1];
        const double phi0 = wall.phi[i0];
        const double phi1 = i1 < nT ? wall.phi[i1] : wall.phi[0] + 2.0 * std::numbers::pi;
        sideCell[k] = 2.0 * b / (i1 - i0);
        for (Label i = i0; i < i1; ++i) {
            const double t = (wall.phi[i] - phi0) / (phi1 - phi0);
            outer[i] = i == i0 ? corner[k] : Point2(corner[k] + t * (corner[(k + 1) % 4] - corner[k]));
            sideCoord[i] = 2.0 * t - 1.0;
        }
        // Sides parallel to an axis: keep their constant coordinate exact.
        for (Label i = i0; i < i1; ++i) {
            if (k == 0)
                outer[i].x() = x1;
            if (k == 1)
                outer[i].y() = y1;
            if (k == 2)
                outer[i].x() = x0;
            if (k == 3)
                outer[i].y() = y0;
        }
    }
    // The side coordinates as increasing arrays, shared with the Cartesian blocks.
    auto sideArray = [&](int k, bool alongX, bool reversed) {
        std::vector<double> v;
        for (Label i = wall.corner[k]; i <= wall.corner[k + 1]; ++i) {
            const Point2& p = i < nT ? outer[i] : outer[0];
            v.push_back(alongX ? p.x() : p.y());
        }
        if (reversed)
            std::reverse(v.begin(), v.end());
        return v;
    };
    const std::vector<double> yRight = sideArray(0, false, false);
    const std::vector<double> xTop = sideArray(1, true, true);
    const std::vector<double> yLeft = sideArray(2, false, true);
    const std::vector<double> xBottom = sideArray(3, true, false);

    // 2. The Cartesian node distributions away from the square, starting from the square's
    //    cell size so that sizes are continuous across its sides.
    const std::vector<double> xUp =
        geometricNodesToEnd(0.0, x0, s.cellsUpstream, sideCell[2], "resolution.cellsUpstream");
    const std::vector<double> xDown =
        geometricNodes(x1, s.length, s.cellsDownstream, sideCell[0], "resolution.cellsDownstream");
    const std::vector<double> yBelow =
        geometricNodesToEnd(0.0, y0, s.cellsBelow, sideCell[3], "resolution.cellsBelow");
    const std::vector<double> yAbove =
        geometricNodes(y1, s.height, s.cellsAbove, sideCell[1], "resolution.cellsAbove");

    QuadMesh q;
    auto block = [&](const std::vector<double>& xs, const std::vector<double>& ys) {
        const std::size_t nx = xs.size(), ny = ys.size();
        std::vector<Label> id(nx * ny);
        for (std::size_t j = 0; j < ny; ++j)
            for (std::size_t i = 0; i < nx; ++i)
                id[j * nx + i] = q.nodes.add(xs[i], ys[j]);
        for (std::size_t j = 0; j + 1 < ny; ++j)
            for (std::size_t i = 0; i + 1 < nx; ++i)
                q.cells.push_back(
                    {id[j * nx + i], id[j * nx + i + 1], id[(j + 1) * nx + i + 1], id[(j + 1) * nx + i]});
    };
    block(xUp, yBelow);
    block(xBottom, yBelow);
    block(xDown, yBelow);
    block(xUp, yLeft);
    block(xDown, yRight);
    block(xUp, yAbove);
    block(xTop, yAbove);
    block(xDown, yAbove);

    // 3. The O-grid ring (see ringPoints()), its nodes on the square shared with the blocks.
    const int nR = s.ringCells;
    const std::vector<Point2> ringPts =
        ringPoints(wall, outer, sideCoord, sideCell, c, R, nR, s.firstCellHeight);
    auto ringPt = [&](Label i, int j) -> const Point2& {
        return ringPts[static_cast<std::size_t>(i) * (nR + 1) + j];
    };
    std::vector<Label> ringId(ringPts.size());
    auto rid = [&](Label i, int j) -> Label& {
        return ringId[static_cast<std::size_t>(i % nT) * (nR + 1) + j];
    };
    for (Label i = 0; i < nT; ++i) {
        rid(i, 0) = q.nodes.addUnique(ringPt(i, 0).x(), ringPt(i, 0).y());
        for (int j = 1; j < nR; ++j)
            rid(i, j) = q.nodes.addUnique(ringPt(i, j).x(), ringPt(i, j).y());
        rid(i, nR) = q.nodes.existing(outer[i].x(), outer[i].y()); // exactly the blocks' coordinates
    }
    q.wallFacePatch.assign(q.nodes.coordinates().size(), -1);
    for (Label i = 0; i < nT; ++i)
        q.wallFacePatch[rid(i, 0)] =
            wall.facePatch[i] < 0 ? cylinderPatch : firstJetPatch + wall.facePatch[i];
    for (Label i = 0; i < nT; ++i)
        for (int j = 0; j < nR; ++j)
            q.cells.push_back({rid(i, j), rid(i, j + 1), rid(i + 1, j + 1), rid(i + 1, j)});

    // 4. Faces.  A cell's counter-clockwise edge p→q extruded to (p, q, q', p') has its area
    //    vector pointing out of that cell, so every face is taken from its owner's loop.
    const auto& xy = q.nodes.coordinates();
    const Label nNodes = static_cast<Label>(xy.size());
    const Label nCells = static_cast<Label>(q.cells.size());
    std::vector<Vector> points(2 * static_cast<std::size_t>(nNodes));
    for (Label n = 0; n < nNodes; ++n) {
        points[n] = Vector(xy[n][0], xy[n][1], 0.0);
        points[n + nNodes] = Vector(xy[n][0], xy[n][1], s.thickness);
    }

    // Match the cells' edges: an edge seen twice joins two cells, one seen once is boundary.
    struct HalfEdge {
        Label cell, from, to; // block-order cell, counter-clockwise around it
    };
    std::unordered_map<std::uint64_t, HalfEdge> open; // edges seen once so far
    open.reserve(2 * static_cast<std::size_t>(nCells));
    std::vector<std::vector<std::pair<Label, HalfEdge>>> adjacent(nCells); // (other cell, own edge)
    std::vector<Label> pairA, pairB;
    for (Label cl = 0; cl < nCells; ++cl) {
        const auto& v = q.cells[cl];
        for (int e = 0; e < 4; ++e) {
            const HalfEdge h{cl, v[e], v[(e + 1) % 4]};
            const std::uint64_t key = (static_cast<std::uint64_t>(std::min(h.from, h.to)) << 32) |
                                      static_cast<std::uint32_t>(std::max(h.from, h.to));
            const auto [it, inserted] = open.try_emplace(key, h);
            if (inserted)
                continue;
            const HalfEdge first = it->second;
            adjacent[first.cell].push_back({cl, first});
            adjacent[cl].push_back({first.cell, h});
            pairA.push_back(first.cell);
            pairB.push_back(cl);
            open.erase(it);
        }
    }

    // Cell numbers: reverse Cuthill–McKee of the cell graph (or the block order), decided
    // before the PolyMesh is built so that it is built once.  order[new] = block-order cell.
    const auto [order, newOf] = cellNumbering(nCells, pairA, pairB, s.renumber);

    // Boundary edges in block order, so that each patch runs along its boundary geometrically
    // (the cylinder counter-clockwise from the back-bottom diagonal, the inlet bottom to top).
    const Label nPatches = firstJetPatch + static_cast<Label>(s.jets.size()) + 1;
    const Label emptyPatch = nPatches - 1;
    std::vector<std::vector<HalfEdge>> boundary(emptyPatch);
    std::vector<HalfEdge> loose;
    loose.reserve(open.size());
    for (const auto& [key, h] : open)
        loose.push_back(h);
    std::sort(loose.begin(), loose.end(), [](const HalfEdge& u, const HalfEdge& w) {
        return u.cell != w.cell ? u.cell < w.cell : u.from < w.from;
    });
    for (const HalfEdge& h : loose) {
        const auto& p = xy[h.from];
        const auto& r = xy[h.to];
        Label patch = -1;
        if (p[0] == 0.0 && r[0] == 0.0)
            patch = inletPatch;
        else if (p[0] == s.length && r[0] == s.length)
            patch = outletPatch;
        else if ((p[1] == 0.0 && r[1] == 0.0) || (p[1] == s.height && r[1] == s.height))
            patch = wallsPatch;
        else if (q.wallFacePatch[h.from] >= 0 && q.wallFacePatch[h.to] >= 0)
            patch = q.wallFacePatch[h.to]; // ring cell i walks its wall face from node i + 1 to node i
        if (patch < 0)
            throw MeshError(
                fmt::format("cylinder channel mesh: edge ({:g}, {:g})-({:g}, {:g}) of cell {} is on no "
                            "boundary (unmatched block edge)",
                            p[0], p[1], r[0], r[1], h.cell));
        boundary[patch].push_back(h);
    }

    FaceList faces;
    std::vector<Label> owner, neighbour;
    const std::size_t nFaces = pairA.size() + loose.size() + 2 * static_cast<std::size_t>(nCells);
    faces.offsets.reserve(nFaces + 1);
    faces.vertices.reserve(4 * nFaces);
    owner.reserve(nFaces);
    neighbour.reserve(pairA.size());
    auto sideFace = [&](const HalfEdge& h) { faces.append({h.from, h.to, h.to + nNodes, h.from + nNodes}); };
    // internal faces upper-triangular: by owner (the lower new number), then by neighbour
    std::vector<std::pair<Label, HalfEdge>> up;
    for (Label c = 0; c < nCells; ++c) {
        up.clear();
        for (const auto& [other, h] : adjacent[order[c]])
            if (newOf[other] > c)
                up.push_back({newOf[other], h});
        std::sort(up.begin(), up.end(), [](const auto& u, const auto& w) { return u.first < w.first; });
        for (const auto& [other, h] : up) {
            sideFace(h);
            owner.push_back(c);
            neighbour.push_back(other);
        }
    }
    std::vector<Patch> patches;
    auto addPatch = [&](std::string name, std::string type, Label size) {
        const Label start = static_cast<Label>(owner.size()) - size;
        patches.push_back(Patch{std::move(name), std::move(type), start, size, {}});
    };
    const std::array<std::pair<const char*, const char*>, 4> fixedPatches{
        {{"inlet", "patch"}, {"outlet", "patch"}, {"walls", "wall"}, {"cylinder", "wall"}}};
    for (Label p = 0; p < emptyPatch; ++p) {
        for (const HalfEdge& h : boundary[p]) {
            sideFace(h);
            owner.push_back(newOf[h.cell]);
        }
        if (p < firstJetPatch)
            addPatch(fixedPatches[p].first, fixedPatches[p].second, static_cast<Label>(boundary[p].size()));
        else
            addPatch(s.jets[p - firstJetPatch].name, "patch", static_cast<Label>(boundary[p].size()));
    }
    // front and back, by cell: the back face (z = 0) walks the cell clockwise seen from +z, so
    // it points to −z; the front face (z = thickness) counter-clockwise, to +z
    for (Label c = 0; c < nCells; ++c) {
        const auto& v = q.cells[order[c]];
        faces.append({v[0], v[3], v[2], v[1]});
        owner.push_back(c);
    }
    for (Label c = 0; c < nCells; ++c) {
        const auto& v = q.cells[order[c]];
        faces.append({v[0] + nNodes, v[1] + nNodes, v[2] + nNodes, v[3] + nNodes});
        owner.push_back(c);
    }
    addPatch("frontAndBack", "empty", 2 * nCells);

    return PolyMesh(std::move(points), std::move(faces), std::move(owner), std::move(neighbour),
                    std::move(patches));
}

// ---------------------------------------------------------------------------------------------
// Dictionary
// ---------------------------------------------------------------------------------------------

CylinderChannelSettings readCylinderChannelSettings(const Dictionary& dict) {
    CylinderChannelSettings s =
        cylinderChannelPreset(dict.getChoiceOr("preset", "gridII", cylinderChannelPresetNames()));

    if (const std::optional<Dictionary> g = dict.optionalSubDict("geometry")) {
        const double big = 1e6;
        s.length = g->getInRangeOr("length", s.length, 1e-12, big);
        s.height = g->getInRangeOr("height", s.height, 1e-12, big);
        s.centre = g->getOr<Vector>("centre", s.centre);
        s.diameter = g->getInRangeOr("diameter", s.diameter, 1e-12, big);
        s.thickness = g->getInRangeOr("thickness", s.thickness, 1e-12, big);
    }
    if (const std::optional<Dictionary> r = dict.optionalSubDict("resolution")) {
        auto count = [&](const char* key, int& value, int min) {
            if (!r->has(key))
                return;
            const int v = r->get<int>(key);
            if (v < min)
                throw r->error(key, fmt::format("{} must be at least {}", v, min));
            value = v;
        };
        count("cellsAroundCylinder", s.cellsAroundCylinder, 8);
        count("cellsAcrossJet", s.cellsAcrossJet, 1);
        count("ringCells", s.ringCells, 2);
        count("cellsUpstream", s.cellsUpstream, 1);
        count("cellsDownstream", s.cellsDownstream, 1);
        count("cellsBelow", s.cellsBelow, 1);
        count("cellsAbove", s.cellsAbove, 1);
        s.firstCellHeight = r->getInRangeOr("firstCellHeight", s.firstCellHeight, 1e-12, 1e6);
        s.boxHalfWidth = r->getInRangeOr("boxHalfWidth", s.boxHalfWidth, 1e-12, 1e6);
    }
    if (dict.has("jets")) {
        s.jets.clear();
        for (const Dictionary& j : dict.dictList("jets")) {
            JetArc jet;
            jet.name = j.get<std::string>("name");
            jet.theta = j.getInRange("theta", -360.0, 360.0);
            jet.width = j.get<double>("width");
            if (!(jet.width > 0.0 && jet.width < 180.0))
                throw j.error("width",
                              fmt::format("the jet's opening angle {:g}° must be in (0°, 180°)", jet.width));
            s.jets.push_back(jet);
        }
    }
    s.renumber = dict.getOr<bool>("renumber", s.renumber);
    dict.checkAllRead();

    try {
        validate(s);
    } catch (const InputError& e) {
        // cross-checks (square inside the channel, overlapping jets, ...) involve several keys
        throw dict.error("", e.what());
    }
    return s;
}

} // namespace dfdrl
