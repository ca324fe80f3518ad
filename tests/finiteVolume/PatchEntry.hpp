#pragma once
// Boundary conditions built from a patch entry written in a test, as a field file holds it and the
// registry builds it (file:line:key in its errors name the test's "0/U").
#include <memory>
#include <string>

#include "finiteVolume/BoundaryConditions.hpp"
#include "io/FoamFile.hpp"

namespace dfdrl::test {

/// A 0/U-style file with one patch entry; returns boundaryField.<patch>.
inline foam::Dict patchEntry(const std::string& patch, const std::string& body) {
    const std::string text = "boundaryField\n{\n    " + patch + "\n    {\n" + body + "    }\n}\n";
    return foam::Dict::parse(text, "0/U").subDict("boundaryField").subDict(patch);
}

/// The condition of entry `d` (by its `type`) on the mesh's patch `patch`.
inline std::unique_ptr<BoundaryCondition> createCondition(const PolyMesh& mesh, const std::string& patch,
                                                          const foam::Dict& d, int nComponents = 3) {
    return boundaryConditions().create(d.word("type"), d.location("type"), mesh, mesh.findPatch(patch),
                                       nComponents, d);
}

} // namespace dfdrl::test
