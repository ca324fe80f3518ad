// gmshMesh: reads a 2D mesh made by gmsh (ASCII MSH 4.1 or 2.2) as system/gmshMeshDict says,
// extrudes it one cell thick in z and writes constant/polyMesh (OpenFOAM's format), like blockMesh:
// the new mesh is written beside the old one and swapped in whole.  (Not called gmshToFoam, which
// is OpenFOAM's own converter and may be on the same PATH.)
//
//   gmshMesh [-case DIR]
//
// Keys of the dictionary, the errors and an example: docs/gmsh.md.
#include "mesh/GmshMesh.hpp"
#include "core/Application.hpp"
#include "core/Log.hpp"
#include "core/Timer.hpp"
#include "io/CaseDirectory.hpp"
#include "io/Dictionary.hpp"
#include "mesh/MeshQuality.hpp"
#include "mesh/PolyMeshIO.hpp"

using namespace dfdrl;

int main(int argc, char** argv) {
    return runApplication(argc, argv, "gmshMesh", "Converts the 2D gmsh mesh named in system/gmshMeshDict.",
                          {}, [](const ApplicationArgs& args) {
                              const CaseDirectory cd(args.caseDir);
                              const Dictionary dict = Dictionary::readFile(cd.system("gmshMeshDict"));
                              const GmshMeshSettings settings = readGmshMeshSettings(dict, cd.root());
                              dict.checkAllRead();
                              const double t0 = wallTime();
                              const PolyMesh mesh = readGmshMesh(settings);
                              log::info("Read {} in {:.3f} s: {} cells", settings.file.string(),
                                        wallTime() - t0, mesh.nCells());
                              for (const Patch& p : mesh.patches())
                                  log::info("  patch {:<14} {:<13} {:>7} faces", p.name, p.type, p.size);
                              log::info("{}", formatMeshQuality(meshQuality(mesh)));
                              replacePolyMesh(mesh, cd.polyMesh());
                              log::info("Wrote {}", cd.polyMesh().string());
                              return 0;
                          });
}
