#!/usr/bin/env bash
# A geometry from someone else runs nothing: sphGenerate refuses every gmsh command that runs
# a program, writes a file or reads one outside the case, in the geometry and in the files it
# includes, before gmsh sees any of them (share/docs/sphGenerate.md, "Geometry from someone
# else"); allowSystemCalls yes; (or SPH_ALLOW_SYSTEM_CALLS=1) runs them, listing each.
# Usage: strangerGeometry.sh SOURCE_DIR BINARY_DIR
set -euo pipefail
src=$1
bin=$2
me=strangerGeometry
source "$src/tests/tools/caseLib.sh"

base=$work/base
make_generate_case "$base"
geo=geometry/tank2D.geo
gd=system/generateDict
lines=$(wc -l <"$base/$geo")
tool=(sphGenerate)

# The tool runs in an empty folder: a command that ran would leave PWNED there or in the case.
mkdir -p "$work/cwd"
cd "$work/cwd"
no_pwned() { # NAME
  [ -z "$(find "$work" -name 'PWNED*' -print -quit)" ] || fail "$1: a command of the geometry ran"
}

bad systemCall "echo 'SystemCall \"touch PWNED\";' >> $geo" \
  "$geo:$((lines + 1)): SystemCall runs a program" "touch PWNED" "allowSystemCalls"
no_pwned systemCall
bad nonBlocking "sed -i '1i NonBlockingSystemCall \"touch PWNED\";' $geo" "$geo:1: NonBlockingSystemCall"
bad printfToFile "echo 'Printf(\"x\") > \"PWNED\";' >> $geo" "$geo:$((lines + 1)): Printf writes a file"
bad includeSystemCall "printf 'lc = 1;\n\nSystemCall \"touch PWNED\";\n' > geometry/common.geo &&
  sed -i '1i Include \"common.geo\";' $geo" "geometry/common.geo:3: SystemCall"
bad includeOutside "echo 'lc = 1;' > ../outside.geo && sed -i '1i Include \"../../outside.geo\";' $geo" \
  "$geo:1: Include reads a file outside the case"
bad mergeAbsolute "sed -i '1i Merge \"/etc/hostname\";' $geo" "$geo:1: Merge" "/etc/hostname"
bad fakeMesh "printf 'SystemCall \"touch PWNED\";\n' > geometry/x.msh && sed -i '1i Merge \"x.msh\";' $geo" \
  "geometry/x.msh:1: SystemCall"
no_pwned "the refused cases"

# Allowed: gmsh runs the command, and the tool said so first.
c=$(fresh allowed "$base")
echo "SystemCall \"touch $c/PWNED_allowed\";" >>"$c/$geo"
set_key "$c/$gd" allowSystemCalls yes
"$apps/sphGenerate" -case "$c" >"$work/allowed.out" 2>&1 || fail "allowed: $(cat "$work/allowed.out")"
[ -f "$c/PWNED_allowed" ] || fail "allowed: the command did not run"
grep -q "$geo:$((lines + 1)): SystemCall \"touch $c/PWNED_allowed\" (runs a program)" "$work/allowed.out" ||
  fail "allowed: the command was not listed: $(cat "$work/allowed.out")"
echo "  ok allowed"

c=$(fresh environment "$base")
echo "SystemCall \"touch $c/PWNED_environment\";" >>"$c/$geo"
SPH_ALLOW_SYSTEM_CALLS=1 "$apps/sphGenerate" -case "$c" >"$work/environment.out" 2>&1 ||
  fail "environment: $(cat "$work/environment.out")"
[ -f "$c/PWNED_environment" ] || fail "environment: the command did not run"
echo "  ok environment"

echo "$me: ok"
