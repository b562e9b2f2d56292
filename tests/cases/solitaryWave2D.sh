#!/usr/bin/env bash
# cases/solitaryWave2D through the real chain, coarse (dp = 0.03 m: 10 particles over the
# depth h = 0.3 m, 1830 water and 729 wall particles): a solitary wave of a/h 0.3 and one of
# a/h 0.6 made by the piston wavemaker (Goring 1978; the case's pistonMotion.sh writes the
# velocity table), sphGenerate, sphSolve with its in-run wave gauges (x = 1 to 4 m),
# sphToVTK; then cases/solitaryWave2D/solitaryWave.sh. What it must show at this dp, for
# both waves:
#   - the crest runs at the first-order solitary wave's sqrt(g (h + a)), a the mean crest
#     height over the gauges, within 7 % (measured +2.1 % for a/h 0.3, +4.7 % for 0.6, whose
#     crest the coarse gauge reads low: against the piston's nominal a, +0.7 and +1.1 %);
#   - the crest loses at most 20 % of its height from x = 1 to 4 m (measured 13.9 and 11.5 %:
#     the artificial viscosity, alpha c0 h, dissipates it).
# The issue's bounds (2 % and 5 % over 3 m) are the case's; README.md says which dp meets
# which. These are regression bounds for the coarse chain.
# Usage: solitaryWave2D.sh SOURCE_DIR BINARY_DIR
me=solitaryWave2D
. "$1/tests/tools/validationCase.sh"
sed -i 's/^dp .*/dp        0.03;/' "$c/system/generateDict"
sed -i 's/^writeInterval .*/writeInterval 1.8;/' "$c/system/controlDict"
for r in 0.3 0.6; do
  clean_case
  bash "$c/pistonMotion.sh" "$r" > "$c/constant/pistonMotion.dat" 2> /dev/null
  end=3.8 # the case's
  [ "$r" = 0.6 ] && end=3.2 # the faster, shorter wave has passed x = 4 m by 3.0 s
  sed -i "s/^endTime .*/endTime       $end;/" "$c/system/controlDict"
  run_chain $end
  bash "$c/solitaryWave.sh" "$c" "$r" 7 20 > "$c/wave$r.log" 2>&1 ||
    fail "a/h $r outside the bounds: $(cat "$c/wave$r.log")"
  grep summary "$c/wave$r.log"
  tail -n 1 "$c/log.sphSolve"
done
echo "solitaryWave2D: ok"
