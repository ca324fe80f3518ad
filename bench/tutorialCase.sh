# Sourced by the benchmarks: tutorialCase DIR PRESET END_TIME WRITE_INTERVAL [TUTORIAL] makes DIR a clean
# copy of tutorials/cylinder2D/TUTORIAL (default Re100) on mesh PRESET that runs to END_TIME, writes every
# WRITE_INTERVAL and reports rarely, and meshes it (log in DIR/log.mesh).  Needs $here (the checkout) and $bin.
tutorialCase() {
  local dir=$1 preset=$2 endTime=$3 writeInterval=$4 tutorial=${5:-Re100}
  cp -r "$here/tutorials/cylinder2D/$tutorial" "$dir"
  "$dir/Allclean" > /dev/null
  sed -i "s/^preset: .*/preset: $preset/" "$dir/system/cylinderMeshDict"
  sed -i "s/^endTime: .*/endTime: $endTime/; s/^writeInterval: .*/writeInterval: $writeInterval/; s/^reportInterval: .*/reportInterval: 1000000/" \
    "$dir/system/controlDict"
  "$bin/cylinderMesh" -case "$dir" > "$dir/log.mesh"
}

# convectionVariant DIR explicit|semiImplicit DELTA_T: sets how DIR's convection is integrated, the velocity
# solver that goes with it (explicit: cholmod, factorised once; semiImplicit: biCGStab) and the time step.
convectionVariant() {
  local dir=$1 convection=$2 deltaT=$3
  sed -i "s/^deltaT: .*/deltaT: $deltaT/" "$dir/system/controlDict"
  python3 - "$dir/system/fvSolution" "$convection" <<'PY'
import re, sys
path, convection = sys.argv[1], sys.argv[2]
solver = "    solver: biCGStab\n    tolerance: 1e-8\n" if convection == "semiImplicit" else "    solver: cholmod\n    ordering: amd\n"
text = open(path).read()
text = re.sub(r"(  U:\n)(    [^\n]*\n)+", lambda m: m.group(1) + solver, text, count=1)
text = re.sub(r"\n  convection: [^\n]*", "", text)
text = text.replace("\n  maxCourant:", "\n  convection: " + convection + "\n  maxCourant:", 1)
open(path, "w").write(text)
PY
}
