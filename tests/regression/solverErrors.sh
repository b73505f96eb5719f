#!/bin/bash
# Bad input to wcsphSolver: a clear message naming the file, line, key and the valid choices,
# and a non-zero exit.
. "$(dirname "$0")/common.sh.inc"
freshCase solverErrors damBreak2D
setKey system/setupDict dx 0.1
setupCase > log.setupCase
cp constant/sphProperties sphProperties.good
expectError() {  # expectError DESCRIPTION PATTERN...
  local what=$1; shift
  local rc=0; wcsphSolver > log.err 2>&1 || rc=$?
  [ $rc -ne 0 ] || fail "$what: exit status 0"
  for pat in "$@"; do grep -q -- "$pat" log.err || fail "$what: message lacks '$pat': $(cat log.err | tail -3)"; done
  echo "ok: $what -> $(grep -A1 'FATAL ERROR' log.err | tail -1 | head -c 200)"
  cp sphProperties.good constant/sphProperties
}
sed -i 's/^kernel .*/kernel          wendland;/' constant/sphProperties
expectError "unknown kernel" "sphProperties" "kernel" "wendland" "WendlandC2 cubicSpline"
sed -i 's/type        artificial;/type        inviscid;/' constant/sphProperties
expectError "unknown viscosity" "sphProperties" "type" "laminar artificial"
sed -i 's/beta        0.7;/beta        1.7;/' constant/sphProperties
expectError "beta out of range" "sphProperties:" "beta" "[0, 1]"
sed -i 's/cflNumber   0.2;/cflNumber   abc;/' constant/sphProperties
expectError "not a number" "sphProperties:" "cflNumber"
echo "turbulence { type kEpsilon; }" >> constant/sphProperties
expectError "unknown turbulence model" "turbulence" "kEpsilon" "none SPS"
sed -i 's/^kernel .*/kernel          cubicSpline;/' constant/sphProperties
echo "kernelCorrection CSPM;" >> constant/sphProperties
expectError "combination not built" "not built" "2D WendlandC2 artificial none single CSPM"
sed -i 's/^endTime .*/endTime -1/' system/controlDict
expectError "missing semicolon in controlDict" "controlDict" ";"
sed -i 's/^endTime .*/endTime 1;/' system/controlDict
cp system/controlDict controlDict.good
sed -i 's/^functions/functions\n{\n    wall { type forces; patches (tnak); }\n}\nunusedFunctions/' system/controlDict
expectError "unknown forces patch" "controlDict:" "patches" "tnak" "valid: tank column"
cp controlDict.good system/controlDict
printf 'FoamFile { version 2.0; format ascii; class dictionary; object waveProperties; }\nwaveMakers\n{\n    paddle\n    {\n        type piston;\n        patch flap;\n        height 0.1; period 1.2; depth 0.5;\n    }\n}\n' > constant/waveProperties
expectError "unknown wave-maker patch" "waveProperties:" "patch" "flap" "valid: tank column"
echo 'absorbingZones { end { type damper; x0 3; length 1; } }' > constant/waveProperties
expectError "unknown absorbing zone" "waveProperties:" "type" "damper" "sponge"
echo 'absorbingZones { end { type sponge; x0 3; length 1; } }' > constant/waveProperties
sed -i 's/type        symplectic;/type        verlet;/' constant/sphProperties
expectError "verlet with a sponge" "sphProperties:" "type" "verlet" "sponge" "symplectic"
rm constant/waveProperties
rm -rf 0
expectError "no start time folder" "setupCase"
echo "solverErrors: OK"
