#include "run/PlantRecord.hpp"

#include <algorithm>
#include <cmath>
#include <fstream>
#include <string>
#include <vector>

#include "core/Error.hpp"
#include "core/Log.hpp"
#include "fields/ControlledCondition.hpp"
#include "io/Dictionary.hpp"
#include "io/FoamFile.hpp"

namespace dfdrl {

namespace fs = std::filesystem;

namespace {

std::string joined(const std::vector<foam::Token>& tokens) {
    std::string s;
    for (const foam::Token& t : tokens)
        s += (s.empty() ? "" : " ") + t.text;
    return s;
}

// Numbers by value (the state is written by the program: 1 and 1.0, 0 and -0 are alike), the rest as text.
bool sameValue(const std::vector<foam::Token>& a, const std::vector<foam::Token>& b) {
    if (a.size() != b.size())
        return false;
    for (std::size_t i = 0; i < a.size(); ++i) {
        if (a[i].isNumber() && b[i].isNumber()) {
            const double x = std::stod(a[i].text), y = std::stod(b[i].text);
            if (std::abs(x - y) > 1e-12 * std::max(std::abs(x), std::abs(y)))
                return false;
        } else if (a[i].text != b[i].text) {
            return false;
        }
    }
    return true;
}

// The first entry of `initial` (a patch's condition in 0/U) that `state` does not have alike, `value` aside.
void compareCondition(const foam::Dict& initial, const foam::Dict& state, const fs::path& stateFile) {
    for (const std::string& key : initial.keys()) {
        if (key == "value")
            continue;
        const std::string where = initial.path() + "." + key;
        const int line = initial.tokens(key).empty() ? 0 : initial.tokens(key).front().line;
        if (!state.has(key))
            throw InputError(
                {initial.file(), line, where},
                fmt::format("the state this run starts from has no such entry ({})", stateFile.string()));
        if (initial.isDict(key)) {
            compareCondition(initial.subDict(key), state.subDict(key), stateFile);
            continue;
        }
        if (!sameValue(initial.tokens(key), state.tokens(key)))
            throw InputError(
                {initial.file(), line, where},
                fmt::format("'{}', but the state this run starts from was computed with '{}' ({}): "
                            "run cylinderFoamDRL again to make the uncontrolled state of this plant",
                            joined(initial.tokens(key)), joined(state.tokens(key)), stateFile.string()));
    }
}

} // namespace

void writePlantRecord(const fs::path& timeDir, const IncompressibleFlow& flow) {
    fs::create_directories(timeDir / "uniform");
    std::ofstream out(timeDir / "uniform" / "flowProperties");
    out << "# The plant this state was computed for (dfdrl): dfTrain and dfEval start only from a state of\n"
           "# their own plant (docs/case-format.md).\n";
    out << fmt::format("nu: {:.17g}\n", flow.settings().nu);
    if (!out)
        throw IOError(fmt::format("cannot write {}", (timeDir / "uniform" / "flowProperties").string()));
}

void checkStateBelongsToPlant(const fs::path& caseDir, const fs::path& initialDir, const fs::path& stateDir,
                              const IncompressibleFlow& flow) {
    if (fs::equivalent(initialDir, stateDir))
        return; // the initial condition is the plant's own
    const fs::path record = stateDir / "uniform" / "flowProperties";
    if (!fs::exists(record)) {
        log::warning(
            "{} has no uniform/flowProperties (written before 2026-12-24): whether it was computed with "
            "this case's nu is not checked",
            stateDir.string());
    } else {
        const Dictionary recorded = Dictionary::readFile(record);
        const double nuState = recorded.get<double>("nu");
        const double nu = flow.settings().nu;
        if (std::abs(nuState - nu) > 1e-12 * std::abs(nu)) {
            const Dictionary transport = Dictionary::readFile(caseDir / "constant" / "transportProperties");
            throw InputError(
                transport.location("nu"),
                fmt::format("{:g}, but the state this run starts from, {}, was computed with nu {:g} "
                            "({}): run cylinderFoamDRL again to make the uncontrolled state of this plant",
                            nu, stateDir.string(), nuState, record.string()));
        }
    }
    const foam::Dict initialU = foam::Dict::readFile(initialDir / "U");
    const foam::Dict stateU = foam::Dict::readFile(stateDir / "U");
    const foam::Dict initialField = initialU.subDict("boundaryField");
    const foam::Dict stateField = stateU.subDict("boundaryField");
    const PolyMesh& mesh = flow.mesh();
    for (Label p = 0; p < static_cast<Label>(mesh.patches().size()); ++p) {
        const std::string& name = mesh.patches()[p].name;
        const BoundaryCondition* bc = flow.U().condition(p);
        if (!bc || dynamic_cast<const ControlledCondition*>(bc) || !initialField.has(name) ||
            !stateField.has(name))
            continue; // empty patches; actuators (their state is theirs); patterns matched otherwise
        compareCondition(initialField.subDict(name), stateField.subDict(name), stateDir / "U");
    }
}

} // namespace dfdrl
