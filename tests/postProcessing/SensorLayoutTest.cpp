// Sensor layouts (postProcessing/SensorLayout.hpp): positions of L_I, L_II^N and L_III^θ against
// the paper's and the peers' rules, exact readings for linear fields (surface sensors at any
// azimuth, across the jets and the 0°/360° wrap; field sensors; patch probes on 2D and 3D meshes),
// patch probes against L_III, sampling from several threads, every bad input named by file, line
// and key, and the `sensors` function object's output.
#include <gtest/gtest.h>

#include "../ErrorMessage.hpp"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <numbers>
#include <sstream>
#include <thread>

#include "FieldTestSupport.hpp"
#include "mesh/Azimuth.hpp"
#include "mesh/BoxMesh.hpp"
#include "postProcessing/SensorLayout.hpp"

using namespace dfdrl;
using dfdrl::test::coarseCylinderMesh;
using dfdrl::test::contains;
using dfdrl::test::errorOf;
using dfdrl::test::sampledField;
namespace fs = std::filesystem;

namespace {

const Vector centre{0.2, 0.2, 0.0};
const double R = 0.05;

double linearPressure(const Vector& x) {
    return 1.0 + 2.0 * x.x() - 3.0 * x.y();
}

VolField linearP(const PolyMesh& mesh) {
    return sampledField(mesh, "p", 1,
                        [](const Vector& x) { return Eigen::RowVectorXd::Constant(1, linearPressure(x)); });
}

Eigen::RowVectorXd linearVelocity(const Vector& x) {
    Eigen::RowVectorXd u(3);
    u << 0.5 - 1.5 * x.x() + 4.0 * x.y(), -0.2 + 3.0 * x.x() + 0.5 * x.y(), 0.0;
    return u;
}

VolField linearU(const PolyMesh& mesh) {
    return sampledField(mesh, "U", 3, linearVelocity);
}

SensorLayout layoutFromText(const std::string& text) {
    const Dictionary d = Dictionary::fromString(text, "sensorProperties");
    SensorLayout layout = SensorLayout::read(d);
    d.checkAllRead();
    return layout;
}

void expectSurfaceSensorAt(const Sensor& s, double theta) {
    EXPECT_EQ(s.kind, SensorKind::surface);
    EXPECT_EQ(s.quantity, SensorQuantity::p);
    EXPECT_NEAR(s.theta, theta, 1e-12);
    const double th = degreesToRadians(theta);
    EXPECT_NEAR(s.position.x(), centre.x() - R * std::cos(th), 1e-15) << s.name;
    EXPECT_NEAR(s.position.y(), centre.y() + R * std::sin(th), 1e-15) << s.name;
    EXPECT_EQ(s.position.z(), 0.0);
}

} // namespace

TEST(SensorLayout, SurfaceRingFollowsThePaperFormula) {
    for (int n : {4, 36}) {
        const SensorLayout layout = surfaceRingLayout(n);
        EXPECT_EQ(layout.name, "L_II");
        ASSERT_EQ(layout.sensors.size(), static_cast<std::size_t>(n));
        for (int i = 1; i <= n; ++i) {
            const Sensor& s = layout.sensors[i - 1];
            EXPECT_EQ(s.name, "surface" + std::to_string(i));
            expectSurfaceSensorAt(s, 360.0 * i / (n + 1));
        }
    }
    // L_II^4: 72°, 144°, 216°, 288°; the front point (180°, 0.15, 0.2) is never a sensor.
    const SensorLayout four = surfaceRingLayout(4);
    EXPECT_NEAR(four.sensors[0].position.x(), 0.2 - 0.05 * std::cos(degreesToRadians(72.0)), 1e-15);
    EXPECT_NEAR(four.sensors[1].theta, 144.0, 1e-12);
}

TEST(SensorLayout, SingleSurfaceSensorAtTheta) {
    for (double theta : {0.0, 15.0, 90.0, 150.0, 180.0, 270.0, 359.5}) {
        const SensorLayout layout = singleSurfaceLayout(theta);
        EXPECT_EQ(layout.name, "L_III");
        ASSERT_EQ(layout.sensors.size(), 1u);
        EXPECT_EQ(layout.sensors[0].name, "surface1");
        expectSurfaceSensorAt(layout.sensors[0], theta);
    }
    EXPECT_NEAR(singleSurfaceLayout(0.0).sensors[0].position.x(), 0.15, 1e-15);   // front
    EXPECT_NEAR(singleSurfaceLayout(90.0).sensors[0].position.y(), 0.25, 1e-15);  // top
    EXPECT_NEAR(singleSurfaceLayout(180.0).sensors[0].position.x(), 0.25, 1e-15); // rear
}

TEST(SensorLayout, WakeProbesAreThe147DistinctPointsOfThePeerRule) {
    // The rule of docs (peers.md), in metres relative to the centre, all 151 entries.
    std::vector<Vector> rule;
    for (double r : {0.075, 0.1})
        for (int k = 0; k < 36; ++k)
            rule.emplace_back(r * std::cos(k * std::numbers::pi / 18.0),
                              r * std::sin(k * std::numbers::pi / 18.0), 0.0);
    for (double x : {-0.025, 0.0, 0.025, 0.05, 0.075, 0.1})
        for (double y : {-0.15, -0.1, 0.1, 0.15})
            rule.emplace_back(x, y, 0.0);
    for (double x : {0.075, 0.1})
        for (double y : {-0.05, 0.0, 0.05})
            rule.emplace_back(x, y, 0.0);
    for (int i = 0; i < 7; ++i)
        for (int j = 0; j < 7; ++j)
            rule.emplace_back(0.15 + 0.05 * i, -0.15 + 0.05 * j, 0.0);
    ASSERT_EQ(rule.size(), 151u);

    const SensorLayout layout = wakeProbeLayout(SensorQuantity::p);
    EXPECT_EQ(layout.name, "L_I");
    ASSERT_EQ(layout.sensors.size(), 147u);
    const auto nearest = [](const std::vector<Vector>& set, const Vector& x) {
        double d = 1e300;
        for (const Vector& q : set)
            d = std::min(d, (q - x).norm());
        return d;
    };
    std::vector<Vector> offsets;
    for (std::size_t i = 0; i < layout.sensors.size(); ++i) {
        const Sensor& s = layout.sensors[i];
        EXPECT_EQ(s.name, "probe" + std::to_string(i));
        EXPECT_EQ(s.kind, SensorKind::field);
        EXPECT_EQ(s.quantity, SensorQuantity::p);
        EXPECT_TRUE(std::isnan(s.theta));
        const Vector o = s.position - centre;
        EXPECT_LT(nearest(rule, o), 1e-12) << s.name << " is not in the rule";
        EXPECT_GT(nearest(offsets, o), 1e-6) << s.name << " repeats a probe";
        offsets.push_back(o);
    }
    for (const Vector& q : rule)
        EXPECT_LT(nearest(offsets, q), 1e-12) << "rule point (" << q.transpose() << ") missing";
    // The documented order: the inner ring first, from +x counter-clockwise; the wake grid last.
    EXPECT_NEAR(layout.sensors[0].position.x(), 0.275, 1e-15);
    EXPECT_NEAR(layout.sensors[9].position.y(), 0.275, 1e-15);
    EXPECT_NEAR((layout.sensors[36].position - centre).norm(), 0.1, 1e-15);
    EXPECT_NEAR(layout.sensors[146].position.x(), 0.65, 1e-15);
    EXPECT_NEAR(layout.sensors[146].position.y(), 0.35, 1e-15);
}

TEST(SensorLayout, CentreAndDiameterPlaceAndScaleTheLayouts) {
    const SensorLayout wake = layoutFromText("layout: L_I\ncentre: [1, 2]\ndiameter: 1\nquantity: U\n");
    ASSERT_EQ(wake.sensors.size(), 147u);
    EXPECT_EQ(wake.sensors[0].quantity, SensorQuantity::U);
    EXPECT_NEAR(wake.sensors[0].position.x(), 1.75, 1e-15);
    EXPECT_NEAR(wake.sensors[146].position.x(), 5.5, 1e-15);
    EXPECT_NEAR(wake.sensors[146].position.y(), 3.5, 1e-15);

    const SensorLayout ring = layoutFromText("layout: L_II\nN: 2\ncentre: [1, 2, 0.5]\ndiameter: 2\n");
    EXPECT_NEAR(ring.sensors[0].position.x(), 1.0 - std::cos(degreesToRadians(120.0)), 1e-15);
    EXPECT_NEAR(ring.sensors[0].position.y(), 2.0 + std::sin(degreesToRadians(120.0)), 1e-15);
    EXPECT_EQ(ring.sensors[0].position.z(), 0.5);
}

TEST(SensorLayout, ReadsTheDocumentedExamples) {
    // The examples of SensorLayout.hpp and docs/case-format.md.
    const SensorLayout ring = layoutFromText(
        "layout: L_II\nN: 8\ncentre: [0.2, 0.2, 0]\ndiameter: 0.1\nwallPatches: [cylinder, jet1, jet2]\n");
    EXPECT_EQ(ring.name, "L_II");
    EXPECT_EQ(ring.sensors.size(), 8u);
    EXPECT_EQ(ring.cylinder.wallPatches, (std::vector<std::string>{"cylinder", "jet1", "jet2"}));
    EXPECT_EQ(ring.wallPatchesSource.line, 5);
    EXPECT_EQ(ring.positionsSource.line, 3);

    const SensorLayout single = layoutFromText("layout: L_III\ntheta: 150\n");
    ASSERT_EQ(single.sensors.size(), 1u);
    EXPECT_EQ(single.sensors[0].theta, 150.0);

    const SensorLayout wake = layoutFromText("layout: L_I\nquantity: U\n");
    EXPECT_EQ(wake.sensors.size(), 147u);
    EXPECT_EQ(wake.sensors[5].quantity, SensorQuantity::U);

    const SensorLayout points = layoutFromText("layout: points\npoints: [[0.3, 0.2, 0], [0.4, 0.2, 0]]\n");
    EXPECT_EQ(points.name, "points");
    ASSERT_EQ(points.sensors.size(), 2u);
    EXPECT_EQ(points.sensors[1].name, "point1");
    EXPECT_EQ(points.sensors[1].position, Vector(0.4, 0.2, 0.0));
    EXPECT_EQ(points.sensors[1].quantity, SensorQuantity::p);
    EXPECT_EQ(points.positionsSource.key, "points");
}

TEST(SensorArray, SurfacePressureIsExactForALinearField) {
    const PolyMesh& mesh = coarseCylinderMesh();
    const VolField p = linearP(mesh);
    const VolField U = linearU(mesh);
    // On the plain wall, on the jet arcs (85°–95°, 265°–275°) and their ends, and across 0°/360°.
    const std::vector<double> thetas{0.0,   0.01,  1.3,   7.0,   45.0,  85.0,  87.2,  90.0,  95.0,
                                     150.0, 180.0, 265.0, 271.3, 275.5, 330.0, 359.5, 359.99};
    for (double theta : thetas) {
        const SensorArray sensors(mesh, singleSurfaceLayout(theta));
        const Eigen::VectorXd s = sensors.sample(p, U);
        ASSERT_EQ(s.size(), 1);
        const double exact = linearPressure(pointAtPaperAzimuth(centre, R, theta));
        EXPECT_NEAR(s[0], exact, 1e-12 * std::abs(exact)) << "theta " << theta;
        const std::vector<Label>& cells = sensors.cellsOf(0);
        ASSERT_EQ(cells.size(), 2u);
        EXPECT_NE(cells[0], cells[1]) << "theta " << theta;
        // the two wall cells lie on either side of the sensor (a face centre may be at it)
        const auto signedDegrees = [](double d) {
            d = wrapDegrees(d);
            return d > 180.0 ? d - 360.0 : d;
        };
        const double before = signedDegrees(theta - paperAzimuthOf(mesh.cellCentres()[cells[0]], centre));
        const double after = signedDegrees(paperAzimuthOf(mesh.cellCentres()[cells[1]], centre) - theta);
        EXPECT_GT(before, -1e-9) << "theta " << theta;
        EXPECT_GT(after, -1e-9) << "theta " << theta;
        EXPECT_LT(before + after, 5.0) << "theta " << theta; // neighbouring faces (3.3° apart)
    }
    // The whole ring at once: one reading per sensor, in order.
    const SensorArray ring(mesh, surfaceRingLayout(36));
    const Eigen::VectorXd s = ring.sample(p, U);
    ASSERT_EQ(s.size(), 36);
    ASSERT_EQ(ring.columnNames().size(), 36u);
    EXPECT_EQ(ring.columnNames()[0], "p_surface1");
    for (int i = 0; i < 36; ++i)
        EXPECT_NEAR(s[i], linearPressure(ring.sensors()[i].position), 1e-12) << i;
}

TEST(SensorArray, SurfacePressureHasNoJumpsBetweenFaces) {
    // p = cos φ (φ the math angle about the centre) is not linear.  Snapping to a cell would
    // jump by ≈ 0.03 where the nearest face changes (every 3.3° on this mesh); the readings
    // follow the field instead, in steps of ≤ 0.1° · sin φ · π/180 < 1e-3.
    const PolyMesh& mesh = coarseCylinderMesh();
    const VolField p = sampledField(mesh, "p", 1, [](const Vector& x) {
        return Eigen::RowVectorXd::Constant(1, std::cos(std::atan2(x.y() - 0.2, x.x() - 0.2)));
    });
    const VolField U = linearU(mesh);
    double previous = SensorArray(mesh, singleSurfaceLayout(20.0)).sample(p, U)[0];
    for (int k = 1; k <= 100; ++k) {
        const double theta = 20.0 + 0.1 * k;
        const double now = SensorArray(mesh, singleSurfaceLayout(theta)).sample(p, U)[0];
        EXPECT_LT(std::abs(now - previous), 1.2e-3) << "theta " << theta;
        EXPECT_NEAR(now, std::cos(degreesToRadians(180.0 - theta)), 2e-3) << "theta " << theta;
        previous = now;
    }
}

TEST(SensorArray, FieldSensorsAreExactForLinearFields) {
    const PolyMesh& mesh = coarseCylinderMesh();
    const VolField p = linearP(mesh);
    const VolField U = linearU(mesh);

    const SensorArray velocity(mesh, wakeProbeLayout(SensorQuantity::U));
    const Eigen::VectorXd u = velocity.sample(p, U);
    ASSERT_EQ(u.size(), 2 * 147);
    EXPECT_EQ(velocity.columnNames()[0], "Ux_probe0");
    EXPECT_EQ(velocity.columnNames()[1], "Uy_probe0");
    EXPECT_EQ(velocity.columnNames()[293], "Uy_probe146");
    for (int i = 0; i < 147; ++i) {
        const Eigen::RowVectorXd exact = linearVelocity(velocity.sensors()[i].position);
        EXPECT_NEAR(u[2 * i], exact[0], 1e-12) << i;
        EXPECT_NEAR(u[2 * i + 1], exact[1], 1e-12) << i;
        ASSERT_EQ(velocity.cellsOf(i).size(), 1u);
        EXPECT_TRUE(mesh.pointInCell(velocity.sensors()[i].position, velocity.cellsOf(i)[0]));
    }

    const SensorArray pressure(mesh, pointLayout({{0.3, 0.2, 0.005}, {1.0, 0.1, 0.0}}, SensorQuantity::p));
    const Eigen::VectorXd s = pressure.sample(p, U);
    ASSERT_EQ(s.size(), 2);
    EXPECT_NEAR(s[0], linearPressure({0.3, 0.2, 0.0}), 1e-12);
    EXPECT_NEAR(s[1], linearPressure({1.0, 0.1, 0.0}), 1e-12);
    EXPECT_EQ(pressure.columnNames()[1], "p_point1");
}

TEST(SensorArray, SeveralThreadsSampleSideBySide) {
    const PolyMesh& mesh = coarseCylinderMesh();
    const VolField p = linearP(mesh);
    const VolField U = linearU(mesh);
    const SensorArray sensors(mesh, surfaceRingLayout(24));
    const Eigen::VectorXd serial = sensors.sample(p, U);
    std::vector<Eigen::VectorXd> results(4);
    std::vector<std::thread> threads;
    for (auto& r : results)
        threads.emplace_back([&sensors, &p, &U, &r] {
            for (int k = 0; k < 200; ++k)
                r = sensors.sample(p, U);
        });
    for (auto& t : threads)
        t.join();
    for (const auto& r : results)
        EXPECT_EQ(r, serial);
}

TEST(SensorLayoutInputErrors, UnknownLayoutSuggestsTheClosest) {
    const std::string e = errorOf([] { layoutFromText("layout: L_2\nN: 4\n"); });
    EXPECT_NE(e.find("sensorProperties:1:layout: unknown value 'L_2' (did you mean 'L_I"), std::string::npos)
        << e;
    EXPECT_NE(e.find("L_I, L_II, L_III, points"), std::string::npos) << e;
}

TEST(SensorLayoutInputErrors, ThetaOutsideZeroTo360) {
    for (const char* theta : {"360", "-0.5", "400"}) {
        const std::string e =
            errorOf([theta] { layoutFromText(std::string("layout: L_III\ntheta: ") + theta + "\n"); });
        EXPECT_NE(e.find("sensorProperties:2:theta: θ = "), std::string::npos) << e;
        EXPECT_NE(e.find("° is outside [0°, 360°)"), std::string::npos) << e;
    }
    const std::string missing = errorOf([] { layoutFromText("layout: L_III\n"); });
    EXPECT_NE(missing.find("sensorProperties:1:theta: required key 'theta' is missing"), std::string::npos)
        << missing;
}

TEST(SensorLayoutInputErrors, NBelowOne) {
    const std::string e = errorOf([] { layoutFromText("layout: L_II\nN: 0\n"); });
    EXPECT_NE(e.find("sensorProperties:2:N: N = 0: the layout needs at least one sensor"), std::string::npos)
        << e;
}

TEST(SensorLayoutInputErrors, KeyTheLayoutDoesNotUse) {
    const std::string e = errorOf([] { layoutFromText("layout: L_III\ntheta: 90\nN: 4\n"); });
    EXPECT_NE(e.find("sensorProperties:3:N: unknown key 'N'"), std::string::npos) << e;
    const std::string q = errorOf([] { layoutFromText("layout: L_II\nN: 4\nquantity: U\n"); });
    EXPECT_NE(q.find("sensorProperties:3:quantity: unknown key 'quantity'"), std::string::npos) << q;
    const std::string w = errorOf([] { layoutFromText("layout: L_I\nwallPatches: [cylinder]\n"); });
    EXPECT_NE(w.find("sensorProperties:2:wallPatches: unknown key 'wallPatches'"), std::string::npos) << w;
}

TEST(SensorLayoutInputErrors, PointOutsideTheMeshNamesItsIndex) {
    const SensorLayout layout =
        layoutFromText("layout: points\npoints:\n  - [0.3, 0.2, 0]\n  - [0.2, 0.21, 0]\n");
    const std::string e = errorOf([&layout] { SensorArray(coarseCylinderMesh(), layout); });
    EXPECT_EQ(e, "sensorProperties:2:points: point 1 (0.2 0.21 0) is outside the mesh");
    // L_I about a centre that puts probes beyond the channel's end
    const SensorLayout wake = layoutFromText("layout: L_I\ncentre: [2.0, 0.2, 0]\n");
    const std::string w = errorOf([&wake] { SensorArray(coarseCylinderMesh(), wake); });
    EXPECT_NE(w.find("sensorProperties:2:centre: point "), std::string::npos) << w;
    EXPECT_NE(w.find("is outside the mesh"), std::string::npos) << w;
}

TEST(SensorLayoutInputErrors, WallPatchTheMeshLacks) {
    const SensorLayout layout = layoutFromText("layout: L_II\nN: 4\nwallPatches: [cylinder, jet1, jet3]\n");
    const std::string e = errorOf([&layout] { SensorArray(coarseCylinderMesh(), layout); });
    EXPECT_NE(
        e.find("sensorProperties:3:wallPatches: the mesh has no patch 'jet3' (did you mean 'jet1'?); its "
               "patches are: inlet, outlet, walls, cylinder, jet1, jet2, frontAndBack"),
        std::string::npos)
        << e;
}

TEST(SensorLayoutInputErrors, CentreOrDiameterThatDoNotFitTheWall) {
    const SensorLayout layout = layoutFromText("layout: L_III\ntheta: 90\ndiameter: 0.12\n");
    const std::string e = errorOf([&layout] { SensorArray(coarseCylinderMesh(), layout); });
    EXPECT_NE(e.find("sensorProperties:1:centre: face "), std::string::npos) << e;
    EXPECT_NE(e.find("not D/2 = 0.06: centre or diameter do not fit the mesh"), std::string::npos) << e;
}

TEST(SensorLayoutInputErrors, EmptyLists) {
    const std::string p = errorOf([] { layoutFromText("layout: points\npoints: []\n"); });
    EXPECT_NE(p.find("sensorProperties:2:points: the list of sensor points is empty"), std::string::npos)
        << p;
    const std::string w = errorOf([] { layoutFromText("layout: L_III\ntheta: 9\nwallPatches: []\n"); });
    EXPECT_NE(w.find("sensorProperties:3:wallPatches: the list of wall patches is empty"), std::string::npos)
        << w;
}

TEST(SensorsFunctionObject, WritesOneRowPerExecuteWithTheLayoutInTheHeader) {
    const PolyMesh& mesh = coarseCylinderMesh();
    const fs::path caseDir = fs::temp_directory_path() / "dfdrl_sensorsFunctionObject";
    fs::remove_all(caseDir);
    fs::create_directories(caseDir / "constant");
    std::ofstream(caseDir / "constant/sensorProperties") << "layout: L_II\nN: 4\n";

    const VolField p = linearP(mesh);
    const VolField U = linearU(mesh);
    const Dictionary fromFile = Dictionary::fromString("type: sensors\n", "controlDict");
    const Dictionary inlineLayout =
        Dictionary::fromString("type: sensors\nlayout: L_III\ntheta: 90\n", "controlDict");
    for (const Dictionary* d : {&fromFile, &inlineLayout}) {
        const fs::path out = caseDir / "postProcessing/sensors/0";
        const FunctionObjectContext ctx{out, mesh, caseDir};
        d->get<std::string>("type");
        {
            const std::unique_ptr<FunctionObject> f =
                functionObjects().create("sensors", d->location("type"), "sensors", *d, ctx);
            d->checkAllRead();
            f->execute(FlowView{mesh, U, p, 0.0, 1e-3});
            f->execute(FlowView{mesh, U, p, 0.5, 1e-3});
        }
        std::ifstream in(out / "sensors.dat");
        std::vector<std::string> header;
        std::vector<std::vector<double>> rows;
        for (std::string line; std::getline(in, line);) {
            if (line.rfind("# ", 0) == 0) {
                header.push_back(line.substr(2));
                continue;
            }
            std::istringstream row(line);
            rows.emplace_back();
            for (double v; row >> v;)
                rows.back().push_back(v);
        }
        const std::size_t n = d == &fromFile ? 4 : 1;
        ASSERT_EQ(header.size(), n + 2);
        EXPECT_EQ(header[0], d == &fromFile ? "Sensors: layout L_II" : "Sensors: layout L_III");
        EXPECT_EQ(header[1].rfind("Sensor 0 surface1 (", 0), 0u) << header[1];
        EXPECT_NE(header[1].find(") surface p theta "), std::string::npos) << header[1];
        EXPECT_EQ(header.back(), d == &fromFile ? "Time\tp_surface1\tp_surface2\tp_surface3\tp_surface4"
                                                : "Time\tp_surface1");
        ASSERT_EQ(rows.size(), 2u);
        EXPECT_EQ(rows[1][0], 0.5);
        ASSERT_EQ(rows[1].size(), n + 1);
        const double theta = d == &fromFile ? 72.0 : 90.0;
        EXPECT_NEAR(rows[1][1], linearPressure(pointAtPaperAzimuth(centre, R, theta)), 1e-9);
    }
    fs::remove_all(caseDir);
}

TEST(SensorsFunctionObject, MissingSensorPropertiesIsAnError) {
    const fs::path caseDir = fs::temp_directory_path() / "dfdrl_sensorsNoProperties";
    fs::remove_all(caseDir);
    fs::create_directories(caseDir / "constant");
    const Dictionary d = Dictionary::fromString("type: sensors\n", "controlDict");
    const FunctionObjectContext ctx{caseDir / "postProcessing/sensors/0", coarseCylinderMesh(), caseDir};
    try {
        functionObjects().create("sensors", d.location("type"), "sensors", d, ctx);
        FAIL() << "no error";
    } catch (const Error& e) {
        EXPECT_NE(std::string(e.what()).find("constant/sensorProperties"), std::string::npos) << e.what();
    }
    fs::remove_all(caseDir);
}

// ---- patchProbes: surface sensors on any wall patch ----

namespace {

double linearPressure3(const Vector& x) {
    return 1.0 + 2.0 * x.x() - 3.0 * x.y() + 4.0 * x.z();
}

VolField linearP3(const PolyMesh& mesh) {
    return sampledField(mesh, "p", 1,
                        [](const Vector& x) { return Eigen::RowVectorXd::Constant(1, linearPressure3(x)); });
}

/// A box of 5 × 4 × 3 hexahedra with skewed interior points, sheared by x' = x + 0.3 y + 0.2 z so
/// that its walls left (x = 0 before) and right are planes tilted to every axis.
const PolyMesh& shearedBox() {
    static const PolyMesh mesh = [] {
        BoxMeshSettings s;
        s.max = Vector(1.0, 0.8, 0.6);
        s.nx = 5, s.ny = 4, s.nz = 3;
        s.twoD = false;
        s.distortion = 0.05;
        s.xPatchType = "wall";
        const PolyMesh box = buildBoxMesh(s);
        std::vector<Vector> points = box.points();
        for (Vector& x : points)
            x.x() += 0.3 * x.y() + 0.2 * x.z();
        return PolyMesh(points, box.faces(), box.owner(), box.neighbour(), box.patches());
    }();
    return mesh;
}

Vector sheared(const Vector& x) {
    return {x.x() + 0.3 * x.y() + 0.2 * x.z(), x.y(), x.z()};
}

} // namespace

TEST(SensorLayout, ReadsPatchProbes) {
    const SensorLayout named = layoutFromText("layout: patchProbes\npatches: [cylinderTop, cylinderBottom]\n"
                                              "points: [[0.5, 0.75, 0.5], [0.5, -0.75, 0.5]]\n"
                                              "names: [topRear, bottomRear]\n");
    EXPECT_EQ(named.name, "patchProbes");
    EXPECT_EQ(named.patches, (std::vector<std::string>{"cylinderTop", "cylinderBottom"}));
    EXPECT_EQ(named.patchesSource.line, 2);
    EXPECT_EQ(named.positionsSource.line, 3);
    ASSERT_EQ(named.sensors.size(), 2u);
    EXPECT_EQ(named.sensors[1].name, "bottomRear");
    EXPECT_EQ(named.sensors[1].position, Vector(0.5, -0.75, 0.5));
    EXPECT_EQ(named.sensors[1].kind, SensorKind::surface);
    EXPECT_EQ(named.sensors[1].quantity, SensorQuantity::p);
    EXPECT_TRUE(std::isnan(named.sensors[1].theta));
    EXPECT_EQ(named.sensors[1].patch, ""); // found in the mesh

    const SensorLayout unnamed = layoutFromText(
        "layout: patchProbes\npatches: [cylinder]\npoints: [[0.15, 0.2, 0], [0.25, 0.2, 0]]\n");
    ASSERT_EQ(unnamed.sensors.size(), 2u);
    EXPECT_EQ(unnamed.sensors[0].name, "patch0");
    EXPECT_EQ(unnamed.sensors[1].name, "patch1");
}

TEST(SensorArray, PatchProbesAreExactForALinearFieldIn2D) {
    const PolyMesh& mesh = coarseCylinderMesh();
    const VolField p = linearP(mesh);
    const VolField U = linearU(mesh);
    // On the circle (faces lie just inside it), off it by a tenth of a face either way, at any z (the
    // mesh is 2D), and on the channel's top and bottom walls.
    std::vector<Vector> points;
    for (double theta : {0.0, 30.0, 84.0, 150.0, 180.0, 240.0, 300.0, 359.0})
        points.push_back(pointAtPaperAzimuth(centre, R, theta));
    points.push_back(pointAtPaperAzimuth(centre, R + 3e-4, 45.0));
    points.push_back(pointAtPaperAzimuth(centre, R - 3e-4, 200.0));
    points.push_back(Vector(0.21, 0.25, 0.7));
    points.push_back(Vector(1.0, 0.41, 0.0));
    points.push_back(Vector(0.6, -0.001, 0.005));
    const SensorArray sensors(mesh, patchProbeLayout(points, {"cylinder", "walls"}));
    const Eigen::VectorXd s = sensors.sample(p, U);
    ASSERT_EQ(s.size(), static_cast<Eigen::Index>(points.size()));
    for (std::size_t i = 0; i < points.size(); ++i) {
        const Sensor& located = sensors.sensors()[i];
        EXPECT_NEAR(s[i], linearPressure(located.position), 1e-12) << i;
        EXPECT_EQ(located.position.z(), points[i].z()) << i; // the direction a 2D mesh does not resolve
        ASSERT_EQ(sensors.cellsOf(i).size(), 1u);
        const Label cell = sensors.cellsOf(i)[0];
        const bool onChannelWall = i + 2 >= points.size();
        EXPECT_EQ(located.patch, onChannelWall ? "walls" : "cylinder") << i;
        if (onChannelWall) {
            EXPECT_NEAR(located.position.y(), points[i].y() > 0.2 ? 0.41 : 0.0, 1e-15) << i;
            EXPECT_NEAR(located.position.x(), points[i].x(), 1e-12) << i;
        } else {
            // on a chord of the circle: at most the sagitta of a 3.3° face inside it, at the given azimuth
            const double r = (located.position - centre).head<2>().norm();
            EXPECT_LE(r, R * (1.0 + 1e-12)) << i;
            EXPECT_GE(r, R * std::cos(degreesToRadians(3.3))) << i;
            EXPECT_NEAR(paperAzimuthOf(located.position, centre), paperAzimuthOf(points[i], centre), 0.1)
                << i;
        }
        // a cell of the patch
        const Patch& patch = mesh.patches()[mesh.findPatch(located.patch)];
        const std::vector<Label>& faces = mesh.cellFaces()[cell];
        EXPECT_TRUE(std::any_of(faces.begin(), faces.end(), [&patch](Label f) {
            return f >= patch.start && f < patch.end();
        })) << i;
    }
    EXPECT_EQ(sensors.columnNames()[12], "p_patch12");
    EXPECT_EQ(describe(sensors.sensors()[12]).rfind("patch12 (0.6 0 0.005) surface p patch walls", 0), 0u)
        << describe(sensors.sensors()[12]);
}

TEST(SensorArray, PatchProbesAreExactForALinearFieldIn3D) {
    const PolyMesh& mesh = shearedBox();
    ASSERT_EQ(mesh.nSolutionDimensions(), 3);
    const VolField p = linearP3(mesh);
    const VolField U = sampledField(mesh, "U", 3, [](const Vector&) { return Eigen::RowVectorXd::Zero(3); });
    // the normal of the sheared left and right walls, x − 0.3 y − 0.2 z = const
    const Vector n = Vector(1.0, -0.3, -0.2).normalized();
    const std::vector<Vector> onWall{sheared({0.0, 0.33, 0.21}), sheared({1.0, 0.61, 0.47}),
                                     sheared({0.0, 0.4, 0.4}), sheared({1.0, 0.05, 0.55})};
    // given on the wall, a little inside the box, a little outside it, and beyond the left wall's
    // corner (which is then the nearest point)
    const std::vector<Vector> given{onWall[0], onWall[1] - 0.03 * n, onWall[2] - 0.05 * n,
                                    onWall[3] + 0.02 * n, sheared({-0.01, 0.85, 0.65})};
    const std::vector<Vector> expected{onWall[0], onWall[1], onWall[2], onWall[3], sheared({0.0, 0.8, 0.6})};
    const SensorArray sensors(mesh,
                              patchProbeLayout(given, {"left", "right"}, {"a", "b", "c", "d", "corner"}));
    const Eigen::VectorXd s = sensors.sample(p, U);
    ASSERT_EQ(s.size(), 5);
    for (std::size_t i = 0; i < given.size(); ++i) {
        const Sensor& located = sensors.sensors()[i];
        EXPECT_LT((located.position - expected[i]).norm(), 1e-12)
            << i << ": " << located.position.transpose();
        EXPECT_NEAR(s[i], linearPressure3(expected[i]), 1e-12) << i;
        EXPECT_EQ(located.patch, i == 1 || i == 3 ? "right" : "left") << i;
    }
    EXPECT_EQ(sensors.columnNames(), (std::vector<std::string>{"p_a", "p_b", "p_c", "p_d", "p_corner"}));
}

TEST(SensorArray, PatchProbeAgreesWithTheCircleSensor) {
    // At a point of the cylinder wall, L_III blends the extrapolations of the two wall cells around
    // θ; the patch probe extrapolates from the one cell of the nearest face, to the foot of the point
    // on that face (up to 2e-5 m inside the circle: the sagitta of a 3.3° face).  Both are exact for
    // linear fields.  For p = 1 + 2x − 3y + 50 ((x − 0.2)² − (y − 0.2)²) + 40 (x − 0.2)(y − 0.2)
    // (|H| ≈ 108 m⁻²) each misses the field at its own point by O(|H| h²), h ≈ 2.9 mm the wall face:
    // ≤ 1.1e-4 here, 2e-4 allowed.  The two points differ in p by up to |∂p/∂r| · 2e-5 ≈ 1.8e-4, so
    // the readings may differ by ≈ 4e-4 (1.9e-4 at most here).
    const PolyMesh& mesh = coarseCylinderMesh();
    const auto exact = [](const Vector& x) {
        const double dx = x.x() - 0.2, dy = x.y() - 0.2;
        return linearPressure(x) + 50.0 * (dx * dx - dy * dy) + 40.0 * dx * dy;
    };
    const VolField p = sampledField(
        mesh, "p", 1, [&exact](const Vector& x) { return Eigen::RowVectorXd::Constant(1, exact(x)); });
    const VolField U = linearU(mesh);
    for (double theta = 0.0; theta < 360.0; theta += 7.5) {
        const Vector x = pointAtPaperAzimuth(centre, R, theta);
        const double circle = SensorArray(mesh, singleSurfaceLayout(theta)).sample(p, U)[0];
        const SensorArray probe(mesh, patchProbeLayout({x}, {"cylinder", "jet1", "jet2"}));
        const double onPatch = probe.sample(p, U)[0];
        EXPECT_NEAR(onPatch, circle, 4e-4) << "theta " << theta;
        EXPECT_NEAR(onPatch, exact(probe.sensors()[0].position), 2e-4) << "theta " << theta;
        EXPECT_NEAR(circle, exact(x), 2e-4) << "theta " << theta;
    }
}

TEST(SensorLayoutInputErrors, PatchProbeInputs) {
    const std::string head = "layout: patchProbes\npatches: [cylinder]\n";
    EXPECT_TRUE(
        contains(errorOf([] { layoutFromText("layout: patchProbes\npatches: []\npoints: [[0, 0]]\n"); }),
                 "sensorProperties:2:patches: the list of wall patches is empty"));
    EXPECT_TRUE(contains(errorOf([&] { layoutFromText(head + "points: []\n"); }),
                         "sensorProperties:3:points: the list of sensor points is empty"));
    EXPECT_TRUE(contains(errorOf([] { layoutFromText("layout: patchProbes\npoints: [[0, 0]]\n"); }),
                         "required key 'patches' is missing"));
    EXPECT_TRUE(contains(errorOf([&] { layoutFromText(head + "points: [[0, 0], [1, 0]]\nnames: [a]\n"); }),
                         "sensorProperties:4:names: 1 names for 2 points: give one per point, or none for "
                         "patch0, patch1, …"));
    EXPECT_TRUE(contains(
        errorOf([&] { layoutFromText(head + "points: [[0, 0], [1, 0], [2, 0]]\nnames: [a, b, a]\n"); }),
        "sensorProperties:4:names: the name 'a' is given twice (points 0 and 2)"));
    EXPECT_TRUE(contains(errorOf([&] { layoutFromText(head + "points: [[0, 0]]\nnames: ['front tap']\n"); }),
                         "sensorProperties:4:names: name 0 ('front tap') is empty or holds a space"));
    // the keys of the other layouts are not patchProbes'
    EXPECT_TRUE(contains(errorOf([&] { layoutFromText(head + "points: [[0, 0]]\nquantity: U\n"); }),
                         "sensorProperties:4:quantity: unknown key 'quantity'"));
    EXPECT_TRUE(contains(errorOf([] {
                             layoutFromText(
                                 "layout: patchProbes\nwallPatches: [cylinder]\npatches: [cylinder]\n"
                                 "points: [[0, 0]]\n");
                         }),
                         "sensorProperties:2:wallPatches: unknown key 'wallPatches'"));
}

TEST(SensorLayoutInputErrors, PatchProbesAgainstTheMesh) {
    const PolyMesh& mesh = coarseCylinderMesh();
    const auto locate = [](const PolyMesh& m, const std::string& text) {
        return errorOf([&] { SensorArray(m, layoutFromText(text)); });
    };
    EXPECT_EQ(locate(mesh, "layout: patchProbes\npatches: [cylinder, cilinder2]\npoints: [[0.15, 0.2, 0]]\n"),
              "sensorProperties:2:patches: the mesh has no patch 'cilinder2' (did you mean 'cylinder'?); its "
              "patches are: inlet, outlet, walls, cylinder, jet1, jet2, frontAndBack");
    EXPECT_EQ(
        locate(mesh, "layout: patchProbes\npatches: [cylinder, frontAndBack]\npoints: [[0.15, 0.2, 0]]\n"),
        "sensorProperties:2:patches: the patch 'frontAndBack' is of type empty: patch probes lie on wall "
        "or patch patches; the mesh's are: inlet, outlet, walls, cylinder, jet1, jet2");
    // a mistyped coordinate, 0.0 for 0.15, is 0.15 m off the wall: not snapped to it
    const std::string far = locate(mesh, "layout: patchProbes\npatches: [cylinder]\n"
                                         "points: [[0.25, 0.2, 0], [0.0, 0.2, 0]]\n");
    EXPECT_TRUE(contains(far, "sensorProperties:3:points: point 1 (0 0.2 0) is 0.15 from the patches "
                              "[cylinder] (nearest: (0.15 0.2 0) on face "));
    EXPECT_TRUE(contains(far, " of 'cylinder'), more than that face's size 0.00291: a sensor must lie on the "
                              "patches"));
    // farther than the face's size (2.9 mm) by a little: still refused
    const std::string near =
        locate(mesh, "layout: patchProbes\npatches: [cylinder]\npoints: [[0.2535, 0.2, 0]]\n");
    EXPECT_TRUE(contains(near, "point 0 (0.2535 0.2 0) is 0.0035")) << near;

    // a wall patch without faces
    const PolyMesh& box = shearedBox();
    std::vector<Patch> patches = box.patches();
    patches.push_back({"sting", "wall", box.nFaces(), 0, {}});
    const PolyMesh withEmptyWall(box.points(), box.faces(), box.owner(), box.neighbour(), patches);
    EXPECT_EQ(locate(withEmptyWall, "layout: patchProbes\npatches: [left, sting]\npoints: [[0, 0.4, 0.3]]\n"),
              "sensorProperties:2:patches: the patch 'sting' has no faces");
}

TEST(SensorsFunctionObject, WritesPatchProbes) {
    const PolyMesh& mesh = coarseCylinderMesh();
    const fs::path caseDir = fs::temp_directory_path() / "dfdrl_sensorsPatchProbes";
    fs::remove_all(caseDir);
    fs::create_directories(caseDir);
    const Dictionary d = Dictionary::fromString(
        "type: sensors\nlayout: patchProbes\npatches: [cylinder]\npoints: [[0.15, 0.2, 0], [0.25, 0.2, 0]]\n"
        "names: [front, rear]\n",
        "controlDict");
    const fs::path out = caseDir / "postProcessing/wallTaps/0";
    const FunctionObjectContext ctx{out, mesh, caseDir};
    const VolField p = linearP(mesh);
    const VolField U = linearU(mesh);
    d.get<std::string>("type");
    {
        const std::unique_ptr<FunctionObject> f =
            functionObjects().create("sensors", d.location("type"), "wallTaps", d, ctx);
        d.checkAllRead();
        f->execute(FlowView{mesh, U, p, 0.25, 1e-3});
    }
    std::ifstream in(out / "sensors.dat");
    std::vector<std::string> lines;
    for (std::string line; std::getline(in, line);)
        lines.push_back(line);
    ASSERT_EQ(lines.size(), 5u);
    EXPECT_EQ(lines[0], "# Sensors: layout patchProbes");
    // located: on the faces at the front and rear points (face centres there, on the circle's chord)
    EXPECT_EQ(lines[1].rfind("# Sensor 0 front (0.15", 0), 0u) << lines[1];
    EXPECT_TRUE(contains(lines[1], " 0.2 0) surface p patch cylinder"));
    EXPECT_TRUE(contains(lines[2], " 0.2 0) surface p patch cylinder"));
    EXPECT_EQ(lines[3], "# Time\tp_front\tp_rear");
    std::istringstream row(lines[4]);
    double t, front, rear;
    row >> t >> front >> rear;
    EXPECT_EQ(t, 0.25);
    EXPECT_NEAR(front, linearPressure({0.15, 0.2, 0.0}), 1e-4); // the face is within 1e-5 of the point
    EXPECT_NEAR(rear, linearPressure({0.25, 0.2, 0.0}), 1e-4);
    fs::remove_all(caseDir);
}
