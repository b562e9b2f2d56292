# shellcheck shell=bash disable=SC2154  # me: set by the sourcing script
# Shared steps of the coarse validation-case tests (tests/cases/<case>.sh). Sourced after
# `me=<case name>` with the test's arguments SOURCE_DIR BINARY_DIR:
#
#   c                  cases/$me copied into a temporary folder (removed on exit), without
#                      generated outputs (time directories, postProcessing, VTK, logs)
#   fail MSG           prints "<me>: FAIL: MSG" and exits 1
#   run_tool TOOL ...  runs TOOL (under apps/) on $c with the arguments, log in $c/log.TOOL;
#                      fails with the log's tail when the tool fails
#   run_chain T        sphGenerate, sphSolve (which must end at t = T s), sphToVTK
#   give_walls_friction DEG   cleans $c and gives its free-slip wall regions friction DEG
#   check_blocks_meet MIX FRONT   the paper's Test 1 cases (backToBack2D, faceToFace2D): at most
#                      MIX (a fraction) of either phase inside the other at every sample of
#                      the `mixing` probe, and both `waterFront` and `soilFront` at least
#                      FRONT m from their faces at the end; sets $mix to the shares found
set -euo pipefail
src=$1
bin=$2/apps
export OMP_NUM_THREADS=1
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
fail() { echo "$me: FAIL: $*" >&2; exit 1; }

cp -r "$src/cases/$me" "$work/case"
c=$work/case
clean_case() { rm -rf "$c"/[0-9]* "$c/postProcessing" "$c/VTK" "$c"/log.* "$c/constant/wallPatches"; }
clean_case

# give_walls_friction DEG: a clean case whose free-slip wall regions (generateDict lines
# ending `slip freeSlip; }`) get a Coulomb bed friction angle of DEG degrees.
give_walls_friction() {
  clean_case
  sed -i "s/slip freeSlip; }/slip freeSlip; frictionAngle $1; }/" "$c/system/generateDict"
  grep -q "frictionAngle $1;" "$c/system/generateDict" || fail "no free-slip wall region to give friction"
}

run_tool() {
  local tool=$1
  shift
  "$bin/$tool" -case "$c" "$@" > "$c/log.$tool" 2>&1 || fail "$tool: $(tail -3 "$c/log.$tool")"
}

run_chain() {
  run_tool sphGenerate
  run_tool sphSolve
  grep -q "^End: t = $1 s" "$c/log.sphSolve" || fail "the run did not reach endTime $1 s"
  run_tool sphToVTK
  [ -s "$c/VTK/case.pvd" ] || fail "no VTK/case.pvd"
}

check_blocks_meet() {
  local pp=$c/postProcessing front
  mix=$(awk -v bound="$1" '!/^#/ && NF > 1 { if ($2 > a) a = $2; if ($3 > b) b = $3 }
           END { printf "%.2f %% of the water in the soil, %.2f %% of the soil in the water", 100 * a, 100 * b
                 exit (a > bound || b > bound) }' "$pp/mixing/0/fraction.dat") ||
    fail "interpenetration above $1 of a phase: $mix"
  for front in waterFront soilFront; do
    awk -v min="$2" '!/^#/ && NF > 1 { last = $2 } END { exit !(last >= min) }' "$pp/$front/0/front.dat" ||
      fail "$front short of $2 m from its face: $(tail -1 "$pp/$front/0/front.dat")"
  done
}
