// cylinderMesh: builds the Schäfer–Turek channel with the cylinder and its jet arcs from
// system/cylinderMeshDict and writes constant/polyMesh (OpenFOAM's format), like blockMesh: the
// new mesh is written beside the old one and swapped in whole.
//
//   cylinderMesh [-case DIR]
//
// Keys of the dictionary: docs/mesh-generator.md.
#include "core/Application.hpp"
#include "core/Log.hpp"
#include "core/Timer.hpp"
#include "io/CaseDirectory.hpp"
#include "io/Dictionary.hpp"
#include "mesh/CylinderChannelMesh.hpp"
#include "mesh/MeshQuality.hpp"
#include "mesh/PolyMeshIO.hpp"

using namespace dfdrl;

int main(int argc, char** argv) {
    return runApplication(argc, argv, "cylinderMesh",
                          "Builds the cylinder-in-channel mesh from system/cylinderMeshDict.", {},
                          [](const ApplicationArgs& args) {
                              const CaseDirectory cd(args.caseDir);
                              const Dictionary dict = Dictionary::readFile(cd.system("cylinderMeshDict"));
                              const CylinderChannelSettings settings = readCylinderChannelSettings(dict);
                              dict.checkAllRead();
                              const double t0 = wallTime();
                              const PolyMesh mesh = buildCylinderChannelMesh(settings);
                              log::info("Built {} cells in {:.3f} s", mesh.nCells(), wallTime() - t0);
                              for (const Patch& p : mesh.patches())
                                  log::info("  patch {:<14} {:<6} {:>7} faces", p.name, p.type, p.size);
                              log::info("{}", formatMeshQuality(meshQuality(mesh)));
                              replacePolyMesh(mesh, cd.polyMesh());
                              log::info("Wrote {}", cd.polyMesh().string());
                              return 0;
                          });
}
