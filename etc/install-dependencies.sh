#!/usr/bin/env bash
# Installs what dfdrl needs on a fresh Debian (bookworm) machine, as root or with sudo.
#   etc/install-dependencies.sh            build + test dependencies
#   etc/install-dependencies.sh --openfoam also OpenFOAM 1912 (benchmark peer) and VTK's Python
#                                          bindings (ParaView's OpenFOAM reader): the interoperability
#                                          tests (checkMesh, foamDictionary, the reader) skip without them
#   etc/install-dependencies.sh --torch    also PyTorch (the SAC benchmark's peer, and the Python
#                                          module's example tutorials/python: its test skips without)
set -euo pipefail

# python3-matplotlib (with python3-numpy) is for dfPlot, the figures; it runs with /usr/bin/python3.
# pybind11-dev, python3-dev and python3-numpy build the Python module (docs/python.md).
# gmsh meshes the tutorials' geometries for gmshMesh (docs/gmsh.md); the tests use .msh files made once.
# clang-format checks the sources' formatting (a test, tests/checkFormat.sh).
packages=(build-essential cmake pkg-config libeigen3-dev libsuitesparse-dev libopenblas-dev
          libyaml-cpp-dev libfmt-dev libgtest-dev googletest python3-matplotlib
          pybind11-dev python3-dev python3-numpy gmsh clang-format)
for arg in "$@"; do
  case "$arg" in
    --openfoam) packages+=(openfoam python3-vtk9) ;;
    --torch) packages+=(python3-torch) ;;
    *) echo "install-dependencies: unknown option '$arg' (valid: --openfoam, --torch)" >&2; exit 2 ;;
  esac
done

missing=()
for p in "${packages[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
if ((${#missing[@]} == 0)); then
  echo "install-dependencies: everything is installed"
  exit 0
fi

sudo=""
[[ $(id -u) -ne 0 ]] && sudo="sudo"
echo "install-dependencies: installing ${missing[*]}"
$sudo apt-get update -qq
DEBIAN_FRONTEND=noninteractive $sudo apt-get install -y -qq --no-install-recommends "${missing[@]}"
