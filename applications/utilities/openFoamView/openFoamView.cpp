// openFoamView: lets OpenFOAM's own tools (checkMesh, postProcess, foamToVTK, ...) open a dfdrl case.
//
//   openFoamView [-case DIR]
//   checkMesh   -case DIR/openfoam
//   postProcess -case DIR/openfoam -func vorticity -latestTime   # writes DIR/<time>/vorticity
//
// OpenFOAM's tools read system/controlDict (and fvMesh's fvSchemes and fvSolution) before anything
// else, ours are YAML, and OpenFOAM has no option to read them under another name; so this writes
// DIR/openfoam/, a case OpenFOAM reads: system/ translated into OpenFOAM's format, and constant/polyMesh
// and every time folder as links to DIR's, so that a tool reads DIR's mesh and fields and writes
// into DIR's time folders. Run it again after new time folders (it also drops links to removed ones);
// `rm -r DIR/openfoam` undoes it. It also writes the empty DIR/case.foam that ParaView opens.
// docs/file-formats.md "OpenFOAM's tools on a case".
#include <fstream>
#include <utility>
#include <vector>

#include "core/Application.hpp"
#include "core/Log.hpp"
#include "finiteVolume/ConvectionScheme.hpp"
#include "io/CaseDirectory.hpp"
#include "io/Dictionary.hpp"
#include "io/FoamWriter.hpp"

using namespace dfdrl;
namespace fs = std::filesystem;

namespace {

void writeDictionary(const fs::path& file, foam::Writer& w) {
    w.footer();
    w.writeFile(file);
}

foam::Writer dictionaryWriter(const std::string& object) {
    foam::Header h;
    h.className = "dictionary";
    h.location = "system";
    h.object = object;
    foam::Writer w;
    w.header(h);
    return w;
}

/// Our run control in OpenFOAM's words. Only what OpenFOAM's tools use: the function objects and
/// the report interval are the solver's.
void writeControlDict(const CaseDirectory& cd, const fs::path& file) {
    const Dictionary ours = Dictionary::readFile(cd.system("controlDict"));
    foam::Writer w = dictionaryWriter("controlDict");
    w.word("application", ours.getOr<std::string>("application", "cylinderFoamDRL"));
    w.word("startFrom", ours.getOr<std::string>("startFrom", "latestTime"));
    w.scalar("startTime", ours.getOr<double>("startTime", 0.0));
    w.word("stopAt", "endTime");
    w.scalar("endTime", ours.get<double>("endTime"));
    w.scalar("deltaT", ours.get<double>("deltaT"));
    w.word("writeControl", "adjustableRunTime");
    w.scalar("writeInterval", ours.get<double>("writeInterval"));
    w.word("writeFormat", "ascii"); // what our reader reads back
    w.word("timeFormat", "general");
    w.label("timePrecision", ours.getOr<int>("timePrecision", 8));
    // Our boundary conditions (parabolicInlet, syntheticJet) are unknown to OpenFOAM: its generic
    // patch fields read them with the `value` every written time has.
    w.entry("libs", "(\"libgenericPatchFields.so\")");
    writeDictionary(file, w);
}

/// Our schemes in OpenFOAM's names, with OpenFOAM's usual choices for the terms we do not select
/// (our Laplacians are always Gauss linear corrected).
void writeFvSchemes(const CaseDirectory& cd, const fs::path& file) {
    const Dictionary ours = Dictionary::readFile(cd.system("fvSchemes"));
    const ConvectionScheme convection =
        ConvectionScheme::parse(ours.subDict("divSchemes").get<std::string>("div(phi,U)"));
    const bool withGradient =
        convection.kind == ConvectionKind::linearUpwind || convection.kind == ConvectionKind::LUST;
    const std::vector<std::pair<std::string, std::vector<std::pair<std::string, std::string>>>> schemes{
        {"ddtSchemes", {{"default", "Euler"}}},
        {"gradSchemes", {{"default", ours.subDict("gradSchemes").get<std::string>("default")}}},
        {"divSchemes",
         {{"default", "none"},
          {"div(phi,U)", "Gauss " + convection.name() + (withGradient ? " grad(U)" : "")}}},
        {"laplacianSchemes", {{"default", "Gauss linear corrected"}}},
        {"interpolationSchemes", {{"default", "linear"}}},
        {"snGradSchemes", {{"default", "corrected"}}},
    };
    foam::Writer w = dictionaryWriter("fvSchemes");
    for (const auto& [name, entries] : schemes) {
        w.beginDict(name);
        for (const auto& [key, value] : entries)
            w.entry(key, value);
        w.endDict();
    }
    writeDictionary(file, w);
}

/// A relative link `link` -> `target` (replacing an older one), so that the case can be moved.
void linkTo(const fs::path& target, const fs::path& link) {
    fs::remove(link);
    fs::create_directory_symlink(target, link);
}

/// Links to every time folder of the case, and none to a time folder the case no longer has.
int linkTimes(const CaseDirectory& cd, const fs::path& view) {
    for (const auto& entry : fs::directory_iterator(view))
        if (entry.is_symlink() && !fs::exists(entry.path()))
            fs::remove(entry.path());
    int n = 0;
    for (const auto& entry : fs::directory_iterator(cd.root())) {
        const std::string name = entry.path().filename().string();
        if (entry.is_directory() && parseNumber(name)) {
            linkTo(fs::path("..") / name, view / name);
            ++n;
        }
    }
    return n;
}

} // namespace

int main(int argc, char** argv) {
    return runApplication(
        argc, argv, "openFoamView",
        "Writes DIR/openfoam, the case as OpenFOAM's tools read it, and DIR/case.foam for ParaView.", {},
        [](const ApplicationArgs& args) {
            const CaseDirectory cd(args.caseDir);
            const fs::path view = cd.root() / "openfoam";
            fs::create_directories(view / "system");
            fs::create_directories(view / "constant");
            writeControlDict(cd, view / "system/controlDict");
            writeFvSchemes(cd, view / "system/fvSchemes");
            // fvMesh reads fvSolution, but no OpenFOAM solver runs on the view: an empty dictionary
            foam::Writer solution = dictionaryWriter("fvSolution");
            writeDictionary(view / "system/fvSolution", solution);
            linkTo("../../constant/polyMesh", view / "constant/polyMesh");
            const int nTimes = linkTimes(cd, view);

            const fs::path paraView = cd.root() / "case.foam";
            if (!fs::exists(paraView))
                std::ofstream{paraView};
            log::info("Wrote {} (system/, constant/polyMesh and {} time folders linked) and {}",
                      view.string(), nTimes, paraView.string());
            log::info(
                "OpenFOAM's tools: checkMesh -case {}; postProcess -case {} -func vorticity -latestTime",
                view.string(), view.string());
            return 0;
        });
}
