#pragma once
// The sensor layouts of the paper (§3.3, Fig. 6) and the sampler that reads them from the flow
// (the controller's observation), plus the `sensors` function object that records them.
//
//   L_I      147 probes around the cylinder and in its near wake (Rabault et al. 2019;
//            DRLinFluids), sampling p or U.  Relative to the cylinder centre, in units of D (the
//            peers' metres for D = 0.1), in this order:
//              1. ring r = 0.75 D at φ = 0°, 10°, …, 350° from +x (counter-clockwise)      36
//              2. ring r = D at the same angles                                             36
//              3. x ∈ {−0.25, 0, 0.25, 0.5, 0.75, 1} × y ∈ {−1.5, −1, 1, 1.5}              22
//              4. x ∈ {0.75, 1} × y ∈ {−0.5, 0, 0.5}                                         4
//              5. x ∈ {1.5, 2, …, 4.5} × y ∈ {−1.5, −1, …, 1.5}                             49
//            x outer and y inner in 3–5; a point already listed is left out: (0, ±1) in 3 and
//            (0.75, 0), (1, 0) in 4 are on the rings, so the 151 entries give 147 probes.
//   L_II^N   N surface sensors, θ_i = 360° i/(N + 1), i = 1..N: evenly spaced with the front
//            point θ = 0 left out.  Named surface1 … surfaceN after i.
//   L_III^θ  one surface sensor at θ, named surface1.
//   points   field sensors at given points (absolute coordinates), sampling p or U.
//   patchProbes  surface sensors on any wall patches (a pinball's cylinders, a square, an airfoil,
//            a 3D body), each at the point of those patches nearest to a given point; named
//            patch0 … unless `names` are given.
// θ is the paper's azimuth (0° at the front stagnation point, clockwise, 90° at the top;
// mesh/Azimuth.hpp).  Surface sensors read p.  Field sensors are named probe0 … (L_I) or
// point0 … (points).
//
// A surface sensor of L_II or L_III sits on the circle r = D/2 and reads the wall pressure there,
// without snapping to a cell: the wall faces of `wallPatches`, ordered by the azimuth θ_f of
// their centres (wrapping at 0°/360°), give the two faces A, B with θ_A ≤ θ < θ_B; the cell of each
// extrapolates its pressure to the sensor point x_s with its least-squares gradient, and the
// two values are blended linearly in θ:
//     p_s = (1 − t) (p_A + ∇p_A·(x_s − x_A)) + t (p_B + ∇p_B·(x_s − x_B)),
//     t = (θ − θ_A) / (θ_B − θ_A),
// which is exact for a linear pressure field.  Field sensors interpolate inside their cell
// (PointInterpolator).  Both are stencils fixed at construction (postProcessing/Probes.hpp):
// a sample costs O(sensors) and is const, so environments in different threads may sample
// side by side.  The circle's sensors need a 2D (one cell thick) mesh.
//
// A patch probe has no circle: of the faces of `patches`, the one with the point nearest to the
// given point x_g (on the face's triangles about its centre; in 2D, in the mesh's plane) holds
// the sensor at that nearest point x_s, and its owner cell P extrapolates,
//     p_s = p_P + ∇p_P·(x_s − x_P),
// exact for a linear pressure field in 2D and 3D alike.  x_g farther from the patches than the
// size of that face is an error, so a mistyped coordinate does not snap to a far wall.
//
// constant/sensorProperties (every key: docs/case-format.md; a key the layout does not use is
// an error):
//   layout: L_II                          # L_I | L_II | L_III | points | patchProbes
//   N: 8                                  # L_II: number of sensors
//   centre: [0.2, 0.2, 0]                 # L_I, L_II, L_III: cylinder centre [m]
//   diameter: 0.1                         # L_I, L_II, L_III: cylinder diameter D [m]
//   wallPatches: [cylinder, jet1, jet2]   # L_II, L_III: the patches forming the cylinder wall
// and for the others
//   layout: L_III
//   theta: 150                            # paper azimuth [deg] in [0, 360)
//
//   layout: L_I
//   quantity: U                           # L_I, points: p (default) or U
//
//   layout: points
//   points: [[0.3, 0.2, 0], [0.4, 0.2, 0]]
//
//   layout: patchProbes
//   patches: [cylinderTop, cylinderBottom]   # the pinball's rear cylinders (tutorials/pinball)
//   points: [[0.5, 0.75, 0.5], [0.5, -0.75, 0.5]]
//   names: [topRear, bottomRear]             # optional
//
//   const SensorArray sensors(mesh, SensorLayout::readFile(cd.constant("sensorProperties")));
//   const Eigen::VectorXd s = sensors.sample(p, U); // names: sensors.columnNames()
#include <filesystem>
#include <limits>
#include <string>
#include <vector>

#include "postProcessing/FunctionObject.hpp"
#include "postProcessing/Probes.hpp"

namespace dfdrl {

enum class SensorKind { surface, field };
enum class SensorQuantity { p, U };
std::string toString(SensorKind kind);
std::string toString(SensorQuantity quantity);

struct Sensor {
    std::string name;
    Vector position;
    SensorKind kind = SensorKind::field;
    SensorQuantity quantity = SensorQuantity::p; // surface sensors read p
    // Paper azimuth [deg] of a sensor on the circle (L_II, L_III); a surface sensor without one
    // is a patch probe.
    double theta = std::numeric_limits<double>::quiet_NaN();
    std::string patch{}; // the wall patch of a patch probe, once located (SensorArray)
};

/// The cylinder the layouts are placed about (defaults: the paper's case, §3.2).
struct CylinderGeometry {
    Vector centre{0.2, 0.2, 0.0};
    double diameter = 0.1;
    std::vector<std::string> wallPatches{"cylinder", "jet1", "jet2"}; // where surface sensors lie

    double radius() const { return 0.5 * diameter; }
};

struct SensorLayout {
    std::string name; // L_I, L_II, L_III, points or patchProbes
    std::vector<Sensor> sensors;
    CylinderGeometry cylinder;
    std::vector<std::string> patches; // patchProbes: the wall patches its sensors lie on
    // Where the inputs stood, for the errors found against the mesh (empty when built in code).
    SourceLocation positionsSource; // `points`, or `centre` for the layouts placed about it
    SourceLocation wallPatchesSource;
    SourceLocation patchesSource;

    /// The keys above (the caller checks for unread keys).  InputError for an unknown layout,
    /// θ outside [0, 360), N < 1, an empty point or patch list, names not one per point or
    /// repeated.
    static SensorLayout read(const Dictionary& d);
    /// Reads `file` (e.g. constant/sensorProperties) and rejects keys the layout does not use.
    static SensorLayout readFile(const std::filesystem::path& file);
};

/// L_I (147 probes) sampling `quantity`.
SensorLayout wakeProbeLayout(SensorQuantity quantity, const CylinderGeometry& cylinder = {});
/// L_II^N; n ≥ 1.
SensorLayout surfaceRingLayout(int n, const CylinderGeometry& cylinder = {});
/// L_III^θ; θ in [0, 360).
SensorLayout singleSurfaceLayout(double theta, const CylinderGeometry& cylinder = {});
/// Field sensors at `points`.
SensorLayout pointLayout(std::vector<Vector> points, SensorQuantity quantity);
/// Patch probes near `points` on `patches`, named `names` (one per point) or patch0 … when empty.
SensorLayout patchProbeLayout(const std::vector<Vector>& points, std::vector<std::string> patches,
                              const std::vector<std::string>& names = {});

/// "surface1 (0.19 0.25 0) surface p theta 72", or "topRear (0.5 0.75 0.5) surface p patch
/// cylinderTop" for a located patch probe: a sensor in one line, for headers and tables.
std::string describe(const Sensor& sensor);

/// A layout located in a mesh: every sensor as a fixed stencil of cell and boundary values.
class SensorArray {
public:
    /// InputError (at the layout's file:line:key) for a field sensor outside the mesh (naming its
    /// index), a wall patch the mesh lacks, wall faces off the circle r = D/2, a 3D mesh with
    /// sensors on the circle; for patch probes, a patch the mesh lacks, one that is not a wall or
    /// has no faces, a point farther from the patches than the nearest face's size.
    SensorArray(const PolyMesh& mesh, SensorLayout layout);

    /// The layout as located: patch probes at the points they read, with their patch.
    const SensorLayout& layout() const { return layout_; }
    const std::vector<Sensor>& sensors() const { return layout_.sensors; }
    /// The readings: one per p sensor, two (Ux then Uy, the in-plane components) per U sensor,
    /// in sensor order.  Reads cell and boundary values as they are (call after the boundary
    /// update).  Thread-safe.
    Eigen::VectorXd sample(const VolField& p, const VolField& U) const;
    Eigen::Index nReadings() const { return static_cast<Eigen::Index>(columns_.size()); }
    /// Names of the readings: p_<sensor>, or Ux_<sensor> and Uy_<sensor>.
    const std::vector<std::string>& columnNames() const { return columns_; }
    /// The cells a sensor reads: its own (field sensor), the two wall cells (sensor on the circle)
    /// or the wall cell (patch probe).
    const std::vector<Label>& cellsOf(std::size_t sensor) const { return cells_[sensor]; }

private:
    const PolyMesh& mesh_;
    SensorLayout layout_;
    std::vector<PointStencil> stencils_; // one per sensor
    std::vector<std::vector<Label>> cells_;
    std::vector<std::string> columns_;
};

/// The `sensors` function object: the readings of a layout every time step, in
/// postProcessing/<name>/<startTime>/sensors.dat (Time, then columnNames()).  The layout is read
/// from the function's own entry when it has a `layout` key, else from constant/sensorProperties.
///
///   sensors:
///     type: sensors          # layout from constant/sensorProperties
///   wallTap:
///     type: sensors
///     layout: L_III          # the keys of constant/sensorProperties, inline
///     theta: 90
class Sensors : public FunctionObject {
public:
    Sensors(const std::string& name, const Dictionary& d, const FunctionObjectContext& ctx);
    void execute(const FlowView& flow) override;
    const SensorArray& array() const { return array_; }

private:
    SensorArray array_;
    DatFile file_;
};

} // namespace dfdrl
