#!/usr/bin/env bash
# Fuzzes the dictionary parser, the particle-file reader and the gmsh geometry scanner (what
# a .geo may run) with libFuzzer, under AddressSanitizer and UndefinedBehaviorSanitizer
# (share/docs/reliability.md). Not in CI.
#
#   share/scripts/fuzz.sh [SECONDS]     each target runs SECONDS (default 60)
#
# Configures build-fuzz with clang++ and -DSPH_FUZZ=ON (once), builds tests/fuzz/fuzz*.cpp,
# runs each on its seed corpus tests/fuzz/corpus/<target>/ (read only) plus the growing
# corpus build-fuzz/corpus/<target>/, and prints executions, coverage and speed. A crash,
# leak, sanitizer report, timeout (> 5 s) or out-of-memory (> 2 GiB) fails the script and
# leaves the input as build-fuzz/artifacts/<target>/crash-* (replay: the target with the file).
# Environment: SPH_FUZZ_BUILD_DIR (default build-fuzz), SPH_JOBS (build jobs, default 2).
set -euo pipefail
top=$(cd "$(dirname "${BASH_SOURCE[0]}")/../.." && pwd)
seconds=${1:-60}
[[ "$seconds" =~ ^[0-9]+$ ]] && [ "$seconds" -gt 0 ] || {
  echo "usage: fuzz.sh [SECONDS]" >&2
  exit 2
}
build=${SPH_FUZZ_BUILD_DIR:-$top/build-fuzz}
command -v clang++ >/dev/null || {
  echo "fuzz: clang++ is needed (apt-get install clang libclang-rt-14-dev)" >&2
  exit 1
}

if [ ! -f "$build/CMakeCache.txt" ]; then
  cmake -S "$top" -B "$build" -DCMAKE_CXX_COMPILER=clang++ -DCMAKE_BUILD_TYPE=RelWithDebInfo \
    -DSPH_FUZZ=ON -DSPH_BUILD_TESTS=OFF -DSPH_SANITIZE=OFF >/dev/null
fi
cmake --build "$build" -j"${SPH_JOBS:-2}" --target fuzzDictionary fuzzParticleFile fuzzGeoScan

declare -A maxLen=([fuzzDictionary]=8192 [fuzzParticleFile]=16384 [fuzzGeoScan]=8192)
status=0
summary=()
for target in fuzzDictionary fuzzParticleFile fuzzGeoScan; do
  corpus=$build/corpus/$target
  artifacts=$build/artifacts/$target
  mkdir -p "$corpus" "$artifacts" "$build/run"
  log=$build/$target.log
  echo "fuzz: $target for $seconds s (log $log)"
  rc=0
  # In an empty folder with no stdin: an #include of a relative name finds nothing there.
  (cd "$build/run" && "$build/tests/fuzz/$target" -max_total_time="$seconds" \
    -max_len="${maxLen[$target]}" -timeout=5 -rss_limit_mb=2048 -print_final_stats=1 \
    -artifact_prefix="$artifacts/" "$corpus" "$top/tests/fuzz/corpus/$target" \
    </dev/null >"$log" 2>&1) || rc=$?
  # The last status line: "#123456 DONE cov: 812 ft: 2403 corp: 310/41Kb ... exec/s: 2057 ..."
  last=$(grep -E '^#[0-9]+' "$log" | tail -1 || true)
  execs=$(grep -oE 'stat::number_of_executed_units: +[0-9]+' "$log" | grep -oE '[0-9]+$' || echo "?")
  cov=$(echo "$last" | grep -oE 'cov: [0-9]+' | grep -oE '[0-9]+' || echo "?")
  ft=$(echo "$last" | grep -oE 'ft: [0-9]+' | grep -oE '[0-9]+' || echo "?")
  corp=$(echo "$last" | grep -oE 'corp: [0-9]+/[0-9]+[a-zA-Z]*' | sed 's/corp: //' || echo "?")
  speed=$(grep -oE 'stat::average_exec_per_sec: +[0-9]+' "$log" | grep -oE '[0-9]+$' || echo "?")
  line="$target: $execs executions in $seconds s ($speed exec/s), cov $cov edges, ft $ft features, corpus $corp"
  if [ "$rc" -ne 0 ]; then
    status=1
    line="$line -- FAILED (exit $rc): $(ls "$artifacts" | head -3 | tr '\n' ' ')"
    grep -E 'ERROR|SUMMARY|runtime error' "$log" | head -5 >&2 || true
  fi
  summary+=("$line")
done
printf 'fuzz: %s\n' "${summary[@]}"
exit $status
