# Sourced by the benchmarks: tutorialCase DIR PRESET END_TIME WRITE_INTERVAL makes DIR a clean copy
# of tutorials/cylinder2D/Re100 on mesh PRESET that runs to END_TIME, writes every WRITE_INTERVAL
# and reports rarely, and meshes it (log in DIR/log.mesh).  Needs $here (the checkout) and $bin.
tutorialCase() {
  local dir=$1 preset=$2 endTime=$3 writeInterval=$4
  cp -r "$here/tutorials/cylinder2D/Re100" "$dir"
  "$dir/Allclean" > /dev/null
  sed -i "s/^preset: .*/preset: $preset/" "$dir/system/cylinderMeshDict"
  sed -i "s/^endTime: .*/endTime: $endTime/; s/^writeInterval: .*/writeInterval: $writeInterval/; s/^reportInterval: .*/reportInterval: 1000000/" \
    "$dir/system/controlDict"
  "$bin/cylinderMesh" -case "$dir" > "$dir/log.mesh"
}
