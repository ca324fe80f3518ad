// sensorLayout: locates the sensors of constant/sensorProperties in the mesh and shows where they
// are — a table, postProcessing/sensorLayout/sensors.dat and a picture
// postProcessing/sensorLayout/sensors.svg of the sensors over the mesh near them (its back
// plane, z min: a 3D mesh shows its boundary there).  Patch probes are listed where they read,
// on their faces, with their patch.
//
//   sensorLayout [-case DIR]
//
// Layouts and their keys: lib/postProcessing/SensorLayout.hpp and docs/case-format.md.  A sensor
// outside the mesh, a missing wall patch, a patch probe off its patches or a bad key stops it
// with file:line:key.
#include <algorithm>
#include <cmath>
#include <set>

#include "core/Application.hpp"
#include "core/Log.hpp"
#include "io/CaseDirectory.hpp"
#include "mesh/Azimuth.hpp"
#include "mesh/PolyMeshIO.hpp"
#include "postProcessing/SensorLayout.hpp"

using namespace dfdrl;

namespace {

std::string thetaText(const Sensor& s) {
    return std::isfinite(s.theta) ? fmt::format("{:.6g}", s.theta) : "-";
}

std::string patchText(const Sensor& s) {
    return s.patch.empty() ? "-" : s.patch;
}

std::string cellsText(const std::vector<Label>& cells) {
    return fmt::format("{}", fmt::join(cells, "/"));
}

/// Whether the layout is placed about the cylinder (`points` and `patchProbes` are free).
bool aboutCylinder(const SensorLayout& layout) {
    return layout.name == "L_I" || layout.name == "L_II" || layout.name == "L_III";
}

/// The picture's window: every sensor and the cylinder they are placed about, with a margin,
/// mapped to pixels.
struct Window {
    double x0, y0, x1, y1, scale;

    Window(const SensorLayout& layout, const PolyMesh& mesh) {
        const Vector& c = layout.cylinder.centre;
        const double R = aboutCylinder(layout) ? layout.cylinder.radius() : 0.0;
        const Vector& first = aboutCylinder(layout) ? c : layout.sensors.front().position;
        x0 = first.x() - R, x1 = first.x() + R, y0 = first.y() - R, y1 = first.y() + R;
        for (const Sensor& s : layout.sensors) {
            x0 = std::min(x0, s.position.x()), x1 = std::max(x1, s.position.x());
            y0 = std::min(y0, s.position.y()), y1 = std::max(y1, s.position.y());
        }
        // a lone point still gets a window: a fiftieth of the mesh's size about it
        const double margin =
            std::max(0.25 * std::max(x1 - x0, y1 - y0), 0.02 * (mesh.boundsMax() - mesh.boundsMin()).norm());
        const Vector lo = mesh.boundsMin(), hi = mesh.boundsMax();
        x0 = std::max(x0 - margin, lo.x()), x1 = std::min(x1 + margin, hi.x());
        y0 = std::max(y0 - margin, lo.y()), y1 = std::min(y1 + margin, hi.y());
        scale = 900.0 / (x1 - x0);
    }
    bool contains(const Vector& p) const { return p.x() >= x0 && p.x() <= x1 && p.y() >= y0 && p.y() <= y1; }
    double px(double x) const { return (x - x0) * scale; }
    double py(double y) const { return (y1 - y) * scale; } // SVG's y points down
    double width() const { return (x1 - x0) * scale; }
    double height() const { return (y1 - y0) * scale; }
};

/// Edges of the mesh's back plane (its lowest z) inside the window, as one SVG path for the
/// internal edges and one per boundary patch.
std::string meshEdgesSvg(const PolyMesh& mesh, const Window& w) {
    const double zBack = mesh.boundsMin().z();
    const double tol = 1e-9 * (mesh.boundsMax() - mesh.boundsMin()).norm();
    const auto& X = mesh.points();
    const auto onBack = [&](Label v) { return std::abs(X[v].z() - zBack) <= tol; };
    const auto segment = [&](Label a, Label b) {
        return fmt::format("M{:.1f} {:.1f}L{:.1f} {:.1f}", w.px(X[a].x()), w.py(X[a].y()), w.px(X[b].x()),
                           w.py(X[b].y()));
    };

    std::string svg;
    // back faces of the empty patches: the cells' outlines in 2D
    std::set<std::pair<Label, Label>> edges;
    for (const Patch& patch : mesh.patches()) {
        if (patch.type != "empty")
            continue;
        for (Label f = patch.start; f < patch.end(); ++f) {
            const auto face = mesh.faces()[f];
            if (!onBack(face[0]))
                continue;
            for (std::size_t k = 0; k < face.size(); ++k) {
                const Label a = face[k], b = face[(k + 1) % face.size()];
                if (w.contains(X[a]) || w.contains(X[b]))
                    edges.insert({std::min(a, b), std::max(a, b)});
            }
        }
    }
    std::string path;
    for (const auto& [a, b] : edges)
        path += segment(a, b);
    svg += fmt::format("<path d=\"{}\" stroke=\"#c8c8c8\" stroke-width=\"0.5\" fill=\"none\"/>\n", path);

    // the other boundary patches: their faces' back edges, a colour each, listed top left
    const std::vector<std::string> colours{"#000000", "#1f77b4", "#2ca02c", "#9467bd", "#17becf", "#e377c2"};
    std::size_t shown = 0;
    for (std::size_t k = 0; k < mesh.patches().size(); ++k) {
        const Patch& patch = mesh.patches()[k];
        if (patch.type == "empty")
            continue;
        std::string d;
        for (Label f = patch.start; f < patch.end(); ++f) {
            std::vector<Label> back;
            for (Label v : mesh.faces()[f])
                if (onBack(v))
                    back.push_back(v);
            if (back.size() == 2 && (w.contains(X[back[0]]) || w.contains(X[back[1]])))
                d += segment(back[0], back[1]);
        }
        if (d.empty())
            continue;
        const std::string& colour = colours[k % colours.size()];
        svg += fmt::format(
            "<path d=\"{}\" stroke=\"{}\" stroke-width=\"2\" fill=\"none\"><title>{}</title></path>\n", d,
            colour, patch.name);
        svg += fmt::format("<text x=\"8\" y=\"{}\" fill=\"{}\">{}</text>\n", 18 + 16 * shown, colour,
                           patch.name);
        ++shown;
    }
    return svg;
}

std::string sensorsSvg(const SensorLayout& layout, const PolyMesh& mesh) {
    const Window w(layout, mesh);
    std::string svg =
        fmt::format("<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"{:.0f}\" height=\"{:.0f}\" "
                    "font-family=\"sans-serif\" font-size=\"12\">\n",
                    w.width(), w.height());
    svg += fmt::format("<title>Sensor layout {} ({} sensors)</title>\n", layout.name, layout.sensors.size());
    svg += "<rect width=\"100%\" height=\"100%\" fill=\"white\"/>\n";
    svg += meshEdgesSvg(mesh, w);

    // where the paper's azimuth starts and turns: θ = 0° at the front, 90° at the top
    const Vector& c = layout.cylinder.centre;
    const double R = layout.cylinder.radius();
    if (aboutCylinder(layout))
        for (double theta : {0.0, 90.0}) {
            const Vector at = pointAtPaperAzimuth(c, 1.25 * R, theta);
            svg += fmt::format(
                "<text x=\"{:.1f}\" y=\"{:.1f}\" text-anchor=\"middle\" fill=\"#555\">θ={:g}°</text>\n",
                w.px(at.x()), w.py(at.y()) + 4, theta);
        }

    const bool labelled = layout.sensors.size() <= 24;
    for (const Sensor& s : layout.sensors) {
        const bool surface = s.kind == SensorKind::surface;
        svg += fmt::format(
            "<circle cx=\"{:.1f}\" cy=\"{:.1f}\" r=\"4\" fill=\"{}\"><title>{}</title></circle>\n",
            w.px(s.position.x()), w.py(s.position.y()), surface ? "#d62728" : "#ff7f0e", describe(s));
        if (!labelled)
            continue;
        // sensors on the circle labelled outside the wall, the others to their right
        const bool onCircle = std::isfinite(s.theta);
        const Vector at = onCircle ? pointAtPaperAzimuth(c, R + 14.0 / w.scale, s.theta)
                                   : Vector(s.position + Vector(8.0 / w.scale, 0.0, 0.0));
        svg += fmt::format("<text x=\"{:.1f}\" y=\"{:.1f}\" text-anchor=\"{}\">{}</text>\n", w.px(at.x()),
                           w.py(at.y()) + 4, onCircle ? "middle" : "start", s.name);
    }
    svg += "</svg>\n";
    return svg;
}

} // namespace

int main(int argc, char** argv) {
    return runApplication(
        argc, argv, "sensorLayout",
        "Locates the sensors of constant/sensorProperties in the mesh: table, sensors.dat, sensors.svg.", {},
        [](const ApplicationArgs& args) {
            const CaseDirectory cd(args.caseDir);
            const std::filesystem::path properties = cd.constant("sensorProperties");
            const PolyMesh mesh = readPolyMesh(cd.polyMesh());
            const SensorArray sensors(mesh, SensorLayout::readFile(properties));
            const SensorLayout& layout = sensors.layout(); // as located: patch probes on their faces

            log::info("Layout {} from {}: {} sensors, {} readings", layout.name, properties.string(),
                      layout.sensors.size(), sensors.nReadings());
            const std::string columns = "name\tx\ty\tz\ttheta\tkind\tquantity\tcell\tpatch";
            std::string table =
                fmt::format("# Sensor layout {} from {}\n# {}\n", layout.name, properties.string(), columns);
            log::info("  {:<12} {:>10} {:>10} {:>10} {:>9}  {:<8} {:<8} {:<10} {}", "name", "x", "y", "z",
                      "theta", "kind", "quantity", "cell", "patch");
            for (std::size_t i = 0; i < layout.sensors.size(); ++i) {
                const Sensor& s = layout.sensors[i];
                const std::string cells = cellsText(sensors.cellsOf(i));
                log::info("  {:<12} {:>10.6g} {:>10.6g} {:>10.6g} {:>9}  {:<8} {:<8} {:<10} {}", s.name,
                          s.position.x(), s.position.y(), s.position.z(), thetaText(s), toString(s.kind),
                          toString(s.quantity), cells, patchText(s));
                table += fmt::format("{}\t{:.10g}\t{:.10g}\t{:.10g}\t{}\t{}\t{}\t{}\t{}\n", s.name,
                                     s.position.x(), s.position.y(), s.position.z(), thetaText(s),
                                     toString(s.kind), toString(s.quantity), cells, patchText(s));
            }

            const std::filesystem::path out = cd.root() / "postProcessing" / "sensorLayout";
            writeFileAtomically(out / "sensors.dat", table);
            writeFileAtomically(out / "sensors.svg", sensorsSvg(layout, mesh));
            log::info("Wrote {} and {}", (out / "sensors.dat").string(), (out / "sensors.svg").string());
            return 0;
        });
}
