# shellcheck shell=bash disable=SC2154  # pp: set by the sourcing script
# series PROBE FILE: a probe's series over every start-time folder of $pp (a resumed run writes
# postProcessing/<name>/<t0>, share/docs/sphProbe.md): the folders in time order, each one's
# rows up to the next one's start (a rerun from t0 replaces the samples from t0 on), the first
# folder's header. Sourced by hellerWave.sh and cases/hellerSlide3D/crossChannel.sh.
series() {
  local files=() starts=() t
  [ -d "$pp/$1" ] || return 0
  while read -r t; do
    [ -s "$pp/$1/$t/$2" ] && files+=("$pp/$1/$t/$2") && starts+=("$t")
  done < <(ls "$pp/$1" | sort -g)
  [ ${#files[@]} -gt 0 ] || return 0
  awk -v starts="${starts[*]}" 'BEGIN { n = split(starts, s, " ") }
    FNR == 1 { k++ }
    /^#/ { if (k == 1) print; next }
    NF > 1 && (k == n || $1 < s[k + 1]) { print }' "${files[@]}"
}
