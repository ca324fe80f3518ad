// sensorLayout on a coarse copy of the Re100 tutorial: the table, sensors.dat and sensors.svg,
// the errors for bad sensorProperties (exit status and file:line:key), and the `sensors`
// function object in a cylinderFoamDRL run.
#include <gtest/gtest.h>

#include "AppTestSupport.hpp"

#include <algorithm>
#include <filesystem>
#include <fstream>

namespace fs = std::filesystem;
using namespace dfdrl::test;

namespace {

fs::path caseWithSensors(const std::string& name, const std::string& sensorProperties) {
    RunResult mesher;
    const fs::path dir = coarseTutorialCopy(name, mesher);
    EXPECT_EQ(mesher.status, 0) << mesher.output;
    std::ofstream(dir / "constant/sensorProperties") << sensorProperties;
    return dir;
}

RunResult sensorLayout(const fs::path& dir) {
    return run((binDir / "sensorLayout").string() + " -case " + dir.string());
}

std::size_t count(const std::string& text, const std::string& part) {
    std::size_t n = 0;
    for (std::size_t at = text.find(part); at != std::string::npos; at = text.find(part, at + 1))
        ++n;
    return n;
}

} // namespace

TEST(SensorLayoutApp, WritesTheTableAndThePicture) {
    const fs::path dir = caseWithSensors("sensorLayoutRing", "layout: L_II\nN: 4\n");
    const RunResult r = sensorLayout(dir);
    ASSERT_EQ(r.status, 0) << r.output;
    EXPECT_NE(r.output.find("Layout L_II from"), std::string::npos) << r.output;
    // θ_1 = 72°: x = 0.2 − 0.05 cos 72°, y = 0.2 + 0.05 sin 72°
    EXPECT_NE(r.output.find("surface1       0.184549   0.247553          0        72  surface  p"),
              std::string::npos)
        << r.output;

    const std::string dat = readFile(dir / "postProcessing/sensorLayout/sensors.dat");
    EXPECT_NE(dat.find("# name\tx\ty\tz\ttheta\tkind\tquantity\tcell\tpatch\n"), std::string::npos) << dat;
    EXPECT_NE(dat.find("\nsurface4\t0.1845491503\t0.1524471742\t0\t288\tsurface\tp\t"), std::string::npos)
        << dat;
    EXPECT_NE(dat.find("\t-\n"), std::string::npos) << dat; // no patch: between two faces
    EXPECT_EQ(std::count(dat.begin(), dat.end(), '\n'), 2 + 4);

    const std::string svg = readFile(dir / "postProcessing/sensorLayout/sensors.svg");
    EXPECT_EQ(svg.rfind("<svg xmlns=\"http://www.w3.org/2000/svg\"", 0), 0u);
    EXPECT_EQ(count(svg, "<circle"), 4u);
    EXPECT_NE(svg.find("<title>surface3 (0.240451 0.170611 0) surface p theta 216</title>"),
              std::string::npos);
    EXPECT_NE(svg.find("<title>jet1</title>"), std::string::npos);
    EXPECT_NE(svg.find("</svg>\n"), std::string::npos);
}

TEST(SensorLayoutApp, WakeProbesOfLayoutOne) {
    const fs::path dir = caseWithSensors("sensorLayoutWake", "layout: L_I\nquantity: U\n");
    const RunResult r = sensorLayout(dir);
    ASSERT_EQ(r.status, 0) << r.output;
    EXPECT_NE(r.output.find("147 sensors, 294 readings"), std::string::npos) << r.output;
    EXPECT_EQ(count(readFile(dir / "postProcessing/sensorLayout/sensors.svg"), "<circle"), 147u);
}

TEST(SensorLayoutApp, PatchProbesWhereTheyRead) {
    const fs::path dir =
        caseWithSensors("sensorLayoutPatchProbes", "layout: patchProbes\npatches: [cylinder, walls]\n"
                                                   "points: [[0.25, 0.2, 0], [1.0, 0.412, 0]]\n"
                                                   "names: [rear, top]\n");
    const RunResult r = sensorLayout(dir);
    ASSERT_EQ(r.status, 0) << r.output;
    EXPECT_NE(r.output.find("Layout patchProbes from"), std::string::npos) << r.output;
    EXPECT_NE(r.output.find("2 sensors, 2 readings"), std::string::npos) << r.output;

    const std::string dat = readFile(dir / "postProcessing/sensorLayout/sensors.dat");
    // the top one given 2 mm above the wall, listed on it
    EXPECT_NE(dat.find("\ntop\t1\t0.41\t0\t-\tsurface\tp\t"), std::string::npos) << dat;
    EXPECT_NE(dat.find("\twalls\n"), std::string::npos) << dat;
    EXPECT_NE(dat.find("\nrear\t0.2"), std::string::npos) << dat;
    EXPECT_NE(dat.find("\tcylinder\n"), std::string::npos) << dat;

    const std::string svg = readFile(dir / "postProcessing/sensorLayout/sensors.svg");
    EXPECT_EQ(count(svg, "<circle"), 2u);
    EXPECT_NE(svg.find("<title>top (1 0.41 0) surface p patch walls</title>"), std::string::npos) << svg;
    EXPECT_EQ(svg.find("θ="), std::string::npos); // no azimuth marks: not about the cylinder
}

TEST(SensorLayoutAppInputErrors, ExitNonZeroNamingFileLineAndKey) {
    const std::vector<std::pair<std::string, std::string>> cases{
        {"layout: L_3\ntheta: 30\n", "constant/sensorProperties:1:layout: unknown value 'L_3' (did you mean"},
        {"layout: L_III\ntheta: 360\n", "constant/sensorProperties:2:theta: θ = 360° is outside [0°, 360°)"},
        {"layout: L_II\nN: 0\n",
         "constant/sensorProperties:2:N: N = 0: the layout needs at least one sensor"},
        {"layout: points\npoints: [[0.3, 0.2, 0], [3, 0.2, 0]]\n",
         "constant/sensorProperties:2:points: point 1 (3 0.2 0) is outside the mesh"},
        {"layout: L_II\nN: 4\nwallPatches: [cylinder, jet1, jet3]\n",
         "constant/sensorProperties:3:wallPatches: the mesh has no patch 'jet3' (did you mean 'jet1'?)"},
        {"layout: L_III\ntheta: 30\nN: 2\n", "constant/sensorProperties:3:N: unknown key 'N'"},
        {"layout: patchProbes\npatches: [cylinder, frontAndBack]\npoints: [[0.25, 0.2, 0]]\n",
         "constant/sensorProperties:2:patches: the patch 'frontAndBack' is of type empty"},
        {"layout: patchProbes\npatches: [cylinder]\npoints: [[0.25, 0.2, 0], [0.3, 0.2, 0]]\n",
         "constant/sensorProperties:3:points: point 1 (0.3 0.2 0) is 0.05 from the patches [cylinder]"},
    };
    const fs::path dir = caseWithSensors("sensorLayoutErrors", "");
    for (const auto& [properties, message] : cases) {
        std::ofstream(dir / "constant/sensorProperties") << properties;
        const RunResult r = sensorLayout(dir);
        EXPECT_NE(r.status, 0) << properties;
        EXPECT_NE(r.output.find(message), std::string::npos) << r.output;
    }
}

TEST(SensorLayoutApp, SensorsFunctionObjectInARun) {
    const fs::path dir = caseWithSensors("sensorsRun", "layout: L_II\nN: 8\n");
    substituteInFile(dir / "system/controlDict", "endTime: 8", "endTime: 0.005");
    substituteInFile(dir / "system/controlDict", "functions:\n",
                     "functions:\n  sensors:\n    type: sensors\n  wallTap:\n    type: sensors\n"
                     "    layout: L_III\n    theta: 150\n");
    const RunResult r = run((binDir / "cylinderFoamDRL").string() + " -case " + dir.string());
    ASSERT_EQ(r.status, 0) << r.output;
    const std::string ring = readFile(dir / "postProcessing/sensors/0/sensors.dat");
    EXPECT_NE(ring.find("# Time\tp_surface1\tp_surface2"), std::string::npos) << ring;
    EXPECT_NE(ring.find("p_surface8\n"), std::string::npos) << ring;
    EXPECT_EQ(std::count(ring.begin(), ring.end(), '\n'), 10 + 11); // header, then 10 steps and the start
    const std::string tap = readFile(dir / "postProcessing/wallTap/0/sensors.dat");
    EXPECT_NE(tap.find("# Sensor 0 surface1 (0.243301 0.225 0) surface p theta 150\n"), std::string::npos)
        << tap;
}
