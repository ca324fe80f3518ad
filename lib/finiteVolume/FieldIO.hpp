#pragma once
// Reading and writing cell fields in OpenFOAM's format (0/U, 0/p and every written time):
//     dimensions [0 1 -1 0 0 0 0];  internalField uniform (0 0 0);  boundaryField { patch { type ...; } }
// A patch of the mesh without an entry, an entry for a patch the mesh lacks, an unknown `type`
// or an unread key are InputErrors naming file:line:key, and so are a header whose `class` is not
// the field's (volScalarField, volVectorField) or whose `object` is not its name, and dimensions
// other than the field's.  A patch of a constraint type (`empty`, `symmetry`, `symmetryPlane`)
// takes a condition of that type, and only such a patch does.
#include <filesystem>

#include "fields/VolField.hpp"

namespace dfdrl {

/// Velocity [m/s] and kinematic pressure p/ρ [m²/s²].
inline const foam::Dimensions velocityDimensions{0, 1, -1, 0, 0, 0, 0};
inline const foam::Dimensions kinematicPressureDimensions{0, 2, -2, 0, 0, 0, 0};

/// Reads `file` into the field `name` of nComponents (1 or 3) and `dimensions`, with its boundary
/// conditions.
VolField readVolField(const std::filesystem::path& file, const std::string& name, const PolyMesh& mesh,
                      int nComponents, const foam::Dimensions& dimensions);

/// Writes the field; `location` is the time folder's name (the header's location).
void writeVolField(const VolField& field, const std::filesystem::path& file, const std::string& location);

/// Writes cell values of a field without conditions (e.g. vorticity, old-time data or a mean) with
/// calculated patches so that post-processors read it.  The patches hold `boundaryValues` (rows as
/// VolField::boundary()) when given, else their cells' values.
void writeCellField(const PolyMesh& mesh, const std::string& name, const Eigen::MatrixXd& values,
                    const foam::Dimensions& dimensions, const std::filesystem::path& file,
                    const std::string& location, const Eigen::MatrixXd* boundaryValues = nullptr);
/// Reads what writeCellField wrote (internalField only), checking the header and dimensions as readVolField.
Eigen::MatrixXd readCellField(const std::filesystem::path& file, const std::string& name,
                              const PolyMesh& mesh, int nComponents, const foam::Dimensions& dimensions);
/// The same with the patches' values (rows as VolField::boundary(); those of empty patches 0).
struct CellAndBoundaryValues {
    Eigen::MatrixXd cells, boundary;
};
CellAndBoundaryValues readCellFieldWithBoundary(const std::filesystem::path& file, const std::string& name,
                                                const PolyMesh& mesh, int nComponents,
                                                const foam::Dimensions& dimensions);

} // namespace dfdrl

namespace dfdrl {
/// Face fluxes φ as OpenFOAM's surfaceScalarField `phi` (internal faces, then per patch); `object`
/// names another one (phi_0, the old time's).
void writeFaceFlux(const PolyMesh& mesh, const Eigen::VectorXd& phi, const std::filesystem::path& file,
                   const std::string& location, const std::string& object = "phi");
Eigen::VectorXd readFaceFlux(const PolyMesh& mesh, const std::filesystem::path& file);
} // namespace dfdrl
