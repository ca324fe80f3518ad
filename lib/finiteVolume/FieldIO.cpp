#include "finiteVolume/FieldIO.hpp"

#include "finiteVolume/BoundaryConditions.hpp"
#include "io/FoamWriter.hpp"

#include <fmt/ranges.h>

namespace dfdrl {

namespace {

std::string fieldClass(int nComponents) {
    return nComponents == 1 ? "volScalarField" : "volVectorField";
}

/// The header says what the file holds: a file of another field (a p copied over U) is an error here,
/// not a wrong result later.
void checkHeader(const foam::Dict& d, const std::string& name, int nComponents) {
    if (!d.header())
        return;
    const foam::Header& h = *d.header();
    if (h.className != fieldClass(nComponents))
        throw InputError(
            SourceLocation{d.file(), h.line, "FoamFile.class"},
            fmt::format("class '{}': the field {} is a {}", h.className, name, fieldClass(nComponents)));
    if (h.object != name)
        throw InputError(SourceLocation{d.file(), h.line, "FoamFile.object"},
                         fmt::format("object '{}': this file must hold the field {}", h.object, name));
}

void checkDimensions(const foam::Dict& d, const std::string& name, const foam::Dimensions& expected) {
    const foam::Dimensions given = d.dimensions("dimensions");
    if (given != expected)
        throw d.error("dimensions", fmt::format("[{}] are not the dimensions of {}: [{}]",
                                                fmt::join(given, " "), name, fmt::join(expected, " ")));
}

/// Constraint types: the condition and the mesh's patch type must agree (OpenFOAM's rule).
bool isConstraintType(const std::string& type) {
    return type == "empty" || type == "symmetry" || type == "symmetryPlane";
}

/// Calls f(patch, its dictionary) for every patch of d's boundaryField that carries values (not empty),
/// for files written with calculated patches (a `type` and a `value`).
template <class F> void forEachPatchValue(const foam::Dict& d, const PolyMesh& mesh, F&& f) {
    const foam::Dict bf = d.subDict("boundaryField");
    for (const Patch& patch : mesh.patches()) {
        const foam::Dict pd = bf.subDict(patch.name);
        pd.ignore("type");
        if (patch.type != "empty")
            f(patch, pd);
    }
}

Eigen::MatrixXd readInternal(const foam::Dict& d, const PolyMesh& mesh, int nComponents) {
    const Label n = mesh.nCells();
    Eigen::MatrixXd m(n, nComponents);
    if (nComponents == 1) {
        const std::vector<Scalar> v = d.scalarField("internalField", n);
        m.col(0) = Eigen::Map<const Eigen::VectorXd>(v.data(), n);
    } else {
        const std::vector<Vector> v = d.vectorField("internalField", n);
        for (Label i = 0; i < n; ++i)
            m.row(i) = v[i].transpose();
    }
    return m;
}

void writeValues(foam::Writer& w, const std::string& key, const Eigen::MatrixXd& m) {
    if (m.cols() == 1) {
        const std::vector<Scalar> v(m.data(), m.data() + m.rows());
        w.field(key, v);
    } else {
        std::vector<Vector> v(m.rows());
        for (Eigen::Index i = 0; i < m.rows(); ++i)
            v[i] = m.row(i).transpose();
        w.field(key, v);
    }
}

} // namespace

VolField readVolField(const std::filesystem::path& file, const std::string& name, const PolyMesh& mesh,
                      int nComponents, const foam::Dimensions& dimensions) {
    const foam::Dict d = foam::Dict::readFile(file);
    checkHeader(d, name, nComponents);
    checkDimensions(d, name, dimensions);
    VolField field(name, mesh, nComponents, dimensions);
    field.cells() = readInternal(d, mesh, nComponents);

    const foam::Dict bf = d.subDict("boundaryField");
    for (const std::string& key : bf.keys())
        if (!bf.isPattern(key) && mesh.findPatch(key) < 0) {
            std::vector<std::string> names;
            for (const Patch& p : mesh.patches())
                names.push_back(p.name);
            throw bf.error(key, fmt::format("the mesh has no patch '{}'; its patches are: {}", key,
                                            fmt::join(names, ", ")));
        }
    for (Label i = 0; i < static_cast<Label>(mesh.patches().size()); ++i) {
        const Patch& patch = mesh.patches()[i];
        if (!bf.has(patch.name))
            throw bf.error(patch.name, fmt::format("no entry for the mesh's patch '{}'", patch.name));
        const foam::Dict pd = bf.subDict(patch.name);
        const std::string type = pd.word("type");
        if ((isConstraintType(type) || isConstraintType(patch.type)) && type != patch.type)
            throw pd.error("type", fmt::format("patch '{}' is of mesh type '{}': its condition must {}",
                                               patch.name, patch.type,
                                               isConstraintType(patch.type) ? "be '" + patch.type + "'"
                                                                            : "not be '" + type + "'"));
        if (type != "empty")
            field.setCondition(
                i, boundaryConditions().create(type, pd.location("type"), mesh, i, nComponents, pd));
    }
    d.checkAllRead();
    field.updateBoundary(0.0);
    return field;
}

void writeVolField(const VolField& field, const std::filesystem::path& file, const std::string& location) {
    const PolyMesh& mesh = field.mesh();
    foam::Writer w;
    w.header({.className = fieldClass(field.nComponents()), .location = location, .object = field.name()});
    w.dimensions("dimensions", field.dimensions());
    w.blankLine();
    writeValues(w, "internalField", field.cells());
    w.blankLine();
    w.beginDict("boundaryField");
    const Label nI = mesh.nInternalFaces();
    for (Label i = 0; i < static_cast<Label>(mesh.patches().size()); ++i) {
        const Patch& patch = mesh.patches()[i];
        w.beginDict(patch.name);
        const BoundaryCondition* bc = field.condition(i);
        if (!bc) {
            w.word("type", "empty");
        } else {
            w.word("type", bc->type());
            for (const auto& [k, v] : bc->entries())
                if (!v.empty() && v.front() == '{') // a coefficients' dictionary, e.g. UmCoeffs
                    w.rawDict(k, v);
                else
                    w.entry(k, v);
            writeValues(w, "value", field.boundary().middleRows(patch.start - nI, patch.size));
        }
        w.endDict();
    }
    w.endDict();
    w.footer();
    w.writeFile(file);
}

void writeCellField(const PolyMesh& mesh, const std::string& name, const Eigen::MatrixXd& values,
                    const foam::Dimensions& dimensions, const std::filesystem::path& file,
                    const std::string& location, const Eigen::MatrixXd* boundaryValues) {
    foam::Writer w;
    w.header(
        {.className = fieldClass(static_cast<int>(values.cols())), .location = location, .object = name});
    w.dimensions("dimensions", dimensions);
    writeValues(w, "internalField", values);
    w.beginDict("boundaryField");
    for (const Patch& patch : mesh.patches()) {
        w.beginDict(patch.name);
        w.word("type", patch.type == "empty" ? "empty" : "calculated");
        if (patch.type != "empty") {
            Eigen::MatrixXd b(patch.size, values.cols());
            for (Label i = 0; i < patch.size; ++i)
                b.row(i) = boundaryValues ? boundaryValues->row(patch.start + i - mesh.nInternalFaces())
                                          : values.row(mesh.owner()[patch.start + i]);
            writeValues(w, "value", b);
        }
        w.endDict();
    }
    w.endDict();
    w.footer();
    w.writeFile(file);
}

Eigen::MatrixXd readCellField(const std::filesystem::path& file, const std::string& name,
                              const PolyMesh& mesh, int nComponents, const foam::Dimensions& dimensions) {
    const foam::Dict d = foam::Dict::readFile(file);
    checkHeader(d, name, nComponents);
    checkDimensions(d, name, dimensions);
    d.ignore("boundaryField");
    Eigen::MatrixXd m = readInternal(d, mesh, nComponents);
    d.checkAllRead();
    return m;
}

CellAndBoundaryValues readCellFieldWithBoundary(const std::filesystem::path& file, const std::string& name,
                                                const PolyMesh& mesh, int nComponents,
                                                const foam::Dimensions& dimensions) {
    const foam::Dict d = foam::Dict::readFile(file);
    checkHeader(d, name, nComponents);
    checkDimensions(d, name, dimensions);
    CellAndBoundaryValues out{readInternal(d, mesh, nComponents),
                              Eigen::MatrixXd::Zero(mesh.nFaces() - mesh.nInternalFaces(), nComponents)};
    forEachPatchValue(d, mesh, [&](const Patch& patch, const foam::Dict& pd) {
        const Label row = patch.start - mesh.nInternalFaces();
        if (nComponents == 1) {
            const std::vector<Scalar> v = pd.scalarField("value", patch.size);
            out.boundary.col(0).segment(row, patch.size) =
                Eigen::Map<const Eigen::VectorXd>(v.data(), patch.size);
        } else {
            const std::vector<Vector> v = pd.vectorField("value", patch.size);
            for (Label i = 0; i < patch.size; ++i)
                out.boundary.row(row + i) = v[i].transpose();
        }
    });
    d.checkAllRead();
    return out;
}

} // namespace dfdrl

namespace dfdrl {

void writeFaceFlux(const PolyMesh& mesh, const Eigen::VectorXd& phi, const std::filesystem::path& file,
                   const std::string& location, const std::string& object) {
    foam::Writer w;
    w.header({.className = "surfaceScalarField", .location = location, .object = object});
    w.dimensions("dimensions", {0, 3, -1, 0, 0, 0, 0});
    const Label nI = mesh.nInternalFaces();
    w.nonuniformField("internalField", std::span<const Scalar>(phi.data(), nI));
    w.beginDict("boundaryField");
    for (const Patch& patch : mesh.patches()) {
        w.beginDict(patch.name);
        w.word("type", patch.type == "empty" ? "empty" : "calculated");
        if (patch.type != "empty")
            w.nonuniformField("value", std::span<const Scalar>(phi.data() + patch.start, patch.size));
        w.endDict();
    }
    w.endDict();
    w.footer();
    w.writeFile(file);
}

Eigen::VectorXd readFaceFlux(const PolyMesh& mesh, const std::filesystem::path& file) {
    const foam::Dict d = foam::Dict::readFile(file);
    d.ignore("dimensions");
    Eigen::VectorXd phi = Eigen::VectorXd::Zero(mesh.nFaces());
    const std::vector<Scalar> internal = d.scalarField("internalField", mesh.nInternalFaces());
    std::copy(internal.begin(), internal.end(), phi.data());
    forEachPatchValue(d, mesh, [&](const Patch& patch, const foam::Dict& pd) {
        const std::vector<Scalar> v = pd.scalarField("value", patch.size);
        std::copy(v.begin(), v.end(), phi.data() + patch.start);
    });
    d.checkAllRead();
    return phi;
}

} // namespace dfdrl
