#!/usr/bin/env bash
# install.consumer: the library as another CMake project uses it (share/docs/library.md).
#   1. cmake --install of this build into a temporary prefix, the layout checked;
#   2. libsph_core.a: no undefined symbol of VTK, gmsh, Boost, MPI or Zoltan, and none of the
#      library's own that it does not define (it needs no other sph:: target);
#   3. tests/consumer configured against the prefix (CMAKE_PREFIX_PATH), built and run: it
#      must find no VTK, Boost, gmsh or Zoltan and link none; then configured once more asking
#      for every component, whose targets must load.
# Usage: run.sh SOURCE_DIR BINARY_DIR CMAKE CXX_COMPILER [COMPILER_LAUNCHER]
set -euo pipefail
src=$1 bin=$2 cmake=$3 cxx=$4 launcher=${5:-}
me=install.consumer
work=$(mktemp -d "${TMPDIR:-/tmp}/sph-consumer.XXXXXX")
trap 'rm -rf "$work"' EXIT
fail() {
  echo "$me: FAIL: $*" >&2
  exit 1
}
export OMP_NUM_THREADS=1 # 200 particles: one thread is the fastest

prefix=$work/prefix
"$cmake" --install "$bin" --prefix "$prefix" >"$work/install.log" || fail "cmake --install: $(tail -5 "$work/install.log")"
package=$(dirname "$(find "$prefix" -name sphSoilWaterConfig.cmake)")
libdir=$(dirname "$(find "$prefix" -name libsph_core.a)")
for f in include/sph/core/ParticleSet.hpp include/sph/physics/WaterContinuityMomentum.hpp \
  include/sph/solver/Simulation.hpp include/sph/probes/Probe.hpp bin/sphSolve bin/sphGenerate; do
  [ -e "$prefix/$f" ] || fail "no $f in the installed tree"
done
for f in sphSoilWaterConfigVersion.cmake FindGmsh.cmake FindZoltan.cmake sphSoilWaterTargets_core.cmake; do
  [ -f "$package/$f" ] || fail "no $f beside sphSoilWaterConfig.cmake"
done
for l in core probes stability vtk cli generate parallel; do
  [ -f "$libdir/libsph_$l.a" ] || fail "no libsph_$l.a in $libdir"
done

core=$libdir/libsph_core.a
nm -C --undefined-only "$core" | sed -nE 's/^ *U //p' | sort -u >"$work/undefined"
nm -C --defined-only "$core" | sed -nE 's/^[0-9a-f]+ [A-Za-z] //p' | sort -u >"$work/defined"
if grep -E 'vtk|gmsh|boost|MPI_|Zoltan_' "$work/undefined" >"$work/foreign"; then
  fail "libsph_core.a needs VTK, gmsh, Boost, MPI or Zoltan: $(head -3 "$work/foreign")"
fi
comm -23 "$work/undefined" "$work/defined" | grep -E '(^| )sph::' >"$work/missing" &&
  fail "libsph_core.a needs symbols of other sph targets: $(head -3 "$work/missing")"

flags=(-DCMAKE_PREFIX_PATH="$prefix" -DCMAKE_BUILD_TYPE=Release -DCMAKE_CXX_COMPILER="$cxx")
[ -n "$launcher" ] && flags+=(-DCMAKE_CXX_COMPILER_LAUNCHER="$launcher")
"$cmake" -S "$src/tests/consumer" -B "$work/build" "${flags[@]}" >"$work/configure.log" 2>&1 ||
  fail "configuring tests/consumer: $(cat "$work/configure.log")"
grep -q "^sphSoilWater_DIR:PATH=$package\$" "$work/build/CMakeCache.txt" ||
  fail "find_package took another sphSoilWater: $(grep '^sphSoilWater_DIR' "$work/build/CMakeCache.txt")"
grep -E '^(VTK_DIR|Boost_DIR|GMSH_LIBRARY|ZOLTAN_LIBRARY)[:=]' "$work/build/CMakeCache.txt" &&
  fail "find_package(sphSoilWater) looked for VTK, Boost, gmsh or Zoltan without being asked"
"$cmake" --build "$work/build" -j2 >"$work/build.log" 2>&1 ||
  fail "building tests/consumer: $(tail -20 "$work/build.log")"
ldd "$work/build/fallingBlock" | grep -E 'vtk|gmsh|boost|libmpi|zoltan' &&
  fail "fallingBlock links VTK, gmsh, Boost, MPI or Zoltan"
"$work/build/fallingBlock" || fail "fallingBlock"

"$cmake" -S "$src/tests/consumer" -B "$work/all" "${flags[@]}" -DSPH_COMPONENTS="vtk;cli;generate;parallel" \
  >"$work/configure-all.log" 2>&1 ||
  fail "configuring tests/consumer with every component: $(tail -20 "$work/configure-all.log")"
echo "$me: ok"
