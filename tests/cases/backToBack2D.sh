#!/usr/bin/env bash
# cases/backToBack2D (the reference paper's Test 1a) through the real chain, coarse (dp = 0.5 m,
# the paper's other spacing: 20 x 16 particles a phase, 4 s, about 7 s on one core):
# sphGenerate, sphSolve with its in-run probes, sphToVTK. The paper gives figures, not
# numbers: the run must stay stable to the end, the interface sharp (at most 3 % of either
# phase inside the other at every sample; measured 1.9 % and 1.6 %), the water must reach
# the far wall (its front 19.8 m from the face at t = 4 s) and the soil block collapse (its
# front 19.3 m; both at least 15 m); a run resumed from its write at t = 2 s must end bitwise
# where the straight run did, with both integrators.
# Usage: backToBack2D.sh SOURCE_DIR BINARY_DIR
me=backToBack2D
. "$1/tests/tools/validationCase.sh"
sed -i 's/^dp .*/dp        0.5;/' "$c/system/generateDict"
sed -i 's/^writeInterval .*/writeInterval 2;/' "$c/system/controlDict"
run_chain 4
check_blocks_meet 0.03 15
# Resumed from its write at t = 2 s, the coupled run ends where the straight one did, to the
# bit (the water's pressure at the soil particles is integrator state), with both integrators.
for integrator in symplectic leapfrog; do
  straight=$c/4/particles
  if [ "$integrator" = leapfrog ]; then
    clean_case
    sed -i 's/^integrator .*/integrator    leapfrog;/' "$c/system/controlDict"
    run_chain 4
  fi
  cp "$straight" "$c/straight.particles"
  rm -rf "$c/4"
  run_tool sphSolve
  "$2/tests/checkParticles" -compare "$c/straight.particles" "$c/4/particles" -tol 0 > "$c/resume.log" ||
    fail "$integrator: resumed from t = 2 s, not the straight run's state: $(tail -3 "$c/resume.log")"
done
echo "backToBack2D: ok ($mix; resumed runs bitwise equal with both integrators)"
