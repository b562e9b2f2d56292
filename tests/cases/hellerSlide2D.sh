#!/usr/bin/env bash
# cases/hellerSlide2D (the reference paper's Test 2 after Heller 2007) through the real chain,
# coarse (dp = 0.02 m: 172 slide and 3270 water particles, 2.6 s at the case's CFL 0.2 with the
# slide sub-cycled, 22,482 steps, about 90 s on one core), with the case's porous slide (the water enters the granulate's pores):
# sphGenerate (a slide at rest in Heller's slide box, the box and its flap prescribed-motion
# walls), sphSolve with its in-run wave gauges, slide profile and interpenetration probes,
# sphToVTK; then cases/hellerSlide2D/hellerWave.sh. What it must show at this dp:
#   - the slide's centroid crosses the shoreline (impact.dat) at a speed V_s along the ramp
#     between the box's 3.25 m/s and 5.33 m/s, what a frictionless block gains over the
#     1.285 m from the box to the shoreline, sqrt(3.25^2 + 2 g sin(45) 1.285) (measured
#     3.96 m/s);
#   - the slide body stops short of the last gauges: there is a propagation zone (measured:
#     the body front's run-out x = 1.58 m, the zone from x = 1.75 m);
#   - the leading wave runs down the channel at the celerity of a solitary wave of its
#     amplitude, sqrt(g (h + a)), within 10 % (measured -1.3 %, from x_M to 1 m beyond, by
#     the times its front lifts each gauge to half its largest elevation).
# The amplitude against Heller & Hager (2010) is printed, not bounded (measured +18 %; the
# case's README has the finer runs).
# Usage: hellerSlide2D.sh SOURCE_DIR BINARY_DIR
me=hellerSlide2D
. "$1/tests/tools/validationCase.sh"
sed -i 's/^dp .*/dp            0.02;/; s/^latticeOrigin .*/latticeOrigin (0.01 0);/' "$c/system/generateDict"
sed -i 's/^writeInterval .*/writeInterval 1.0;/' "$c/system/controlDict"
run_chain 2.6
bash "$c/hellerWave.sh" "$c" > "$c/wave.log" 2>&1 || true # the amplitude is reported, not bounded
grep -q "^impact:" "$c/wave.log" || fail "no impact: $(cat "$c/wave.log")"
awk '/^impact:/ { for (i = 1; i <= NF; i++) if ($i == "V_s") v = $(i + 2) }
     END { exit !(v >= 3.25 && v <= 5.33) }' "$c/wave.log" ||
  fail "the centroid's impact speed outside 3.25-5.33 m/s: $(head -1 "$c/wave.log")"
grep -q "^propagation zone:" "$c/wave.log" || fail "no propagation zone: $(cat "$c/wave.log")"
awk '/^crest celerity/ { e = $(NF - 1); sub(/%/, "", e); ok = (e >= -10 && e <= 10) }
     END { exit !ok }' "$c/wave.log" ||
  fail "the crest's celerity is off sqrt(g (h + a)) by more than 10 %: $(grep celerity "$c/wave.log")"
echo "hellerSlide2D: ok"
cat "$c/wave.log"
