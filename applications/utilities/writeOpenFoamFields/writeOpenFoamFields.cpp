// Writes a dfdrl case's initial fields (0/U, 0/p) into an OpenFOAM case with only OpenFOAM's
// standard boundary-condition types, so that pimpleFoam runs on exactly the same problem:
// conditions OpenFOAM lacks (parabolicInlet) become fixedValue with their face values.
//
//   writeOpenFoamFields -case DFDRL_CASE -to OPENFOAM_CASE
#include "core/Application.hpp"
#include "core/Error.hpp"
#include "finiteVolume/FieldIO.hpp"
#include "io/FoamWriter.hpp"
#include "mesh/PolyMeshIO.hpp"

using namespace dfdrl;

namespace {

void writeStandard(const VolField& field, const std::filesystem::path& file) {
    const PolyMesh& mesh = field.mesh();
    foam::Writer w;
    w.header({.className = field.nComponents() == 1 ? "volScalarField" : "volVectorField",
              .location = "0",
              .object = field.name()});
    w.dimensions("dimensions", field.dimensions());
    auto values = [&](const std::string& key, const Eigen::MatrixXd& m) {
        if (m.cols() == 1) {
            w.field(key, std::vector<Scalar>(m.data(), m.data() + m.rows()));
        } else {
            std::vector<Vector> v(m.rows());
            for (Eigen::Index i = 0; i < m.rows(); ++i)
                v[i] = m.row(i).transpose();
            w.field(key, v);
        }
    };
    values("internalField", field.cells());
    w.beginDict("boundaryField");
    for (Label i = 0; i < static_cast<Label>(mesh.patches().size()); ++i) {
        const Patch& p = mesh.patches()[i];
        w.beginDict(p.name);
        const BoundaryCondition* bc = field.condition(i);
        if (!bc)
            w.word("type", "empty");
        else if (bc->isZeroGradient())
            w.word("type", "zeroGradient");
        else {
            w.word("type", "fixedValue");
            values("value", field.boundary().middleRows(p.start - mesh.nInternalFaces(), p.size));
        }
        w.endDict();
    }
    w.endDict();
    w.footer();
    w.writeFile(file);
}

} // namespace

int main(int argc, char** argv) {
    return runApplication(
        argc, argv, "writeOpenFoamFields",
        "Writes the case's 0/U and 0/p with OpenFOAM's standard conditions into another case.",
        {{"to", true, "the OpenFOAM case folder to write 0/U and 0/p into (required)"}},
        [](const ApplicationArgs& args) {
            if (!args.has("to"))
                throw InputError("option -to OPENFOAM_CASE is required (see -help)");
            const std::filesystem::path out = args.get("to");
            const PolyMesh mesh = readPolyMesh(args.caseDir / "constant/polyMesh");
            writeStandard(readVolField(args.caseDir / "0/U", "U", mesh, 3, velocityDimensions), out / "0/U");
            writeStandard(readVolField(args.caseDir / "0/p", "p", mesh, 1, kinematicPressureDimensions),
                          out / "0/p");
            return 0;
        });
}
