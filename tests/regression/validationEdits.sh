#!/bin/bash
# Every cylinder run of bin/validate (--standard, --studies, --full) takes its edits of the
# tutorial verticalCylinder3D (suite.sh, cylinderBasin.sh.inc): each edit applied in a copy must
# succeed, and the case it makes must set up (setupCase -dry-run at dx 0.1, whatever the run's
# dx: the edits are checked, not the resolution). A tutorial changed under the suite's edits
# fails here instead of in a run hours long.
. "$(dirname "$0")/common.sh.inc"
out="$SPH_WORK/validationEdits"
rm -rf "$out"
set +eu
root=$SPH_SOURCE_DIR PY=/usr/bin/python3
. "$SPH_SOURCE_DIR/tests/validation/suite.sh"
export SPH_VALIDATION_ONLY=verticalCylinder3D,verticalCylinder3D-half
for level in standard full; do  # full runs the studies too
  suiteEditsOnly=1 levelRuns $level > "$SPH_WORK/validationEdits.$level.log" 2>&1
done
[ "$suiteFailed" = 0 ] || fail "an edit failed: $(grep -h 'failed' "$SPH_WORK"/validationEdits.*.log)"
set -eu
n=0
for c in "$out"/*/*/case; do
  cd "$c"
  sed -i 's/^dx .*/dx 0.1;/' system/setupDict
  setupCase -dry-run > log.dry 2>&1 || fail "${c#$out/}: setupCase: $(tail -3 log.dry)"
  if [[ "$c" == *noCylinder* ]]; then
    ! grep -Eq "cylinder +structure" log.dry && ! grep -Eq "^    (cylinder|cylinderPressure|facePressure) " system/controlDict || fail "${c#$out/}: the cylinder or its loads are still there"
    grep -q "water *fluid" log.dry || fail "${c#$out/}: no water"
  else
    grep -q "cylinder *structure" log.dry || fail "${c#$out/}: no cylinder"
  fi
  n=$((n + 1))
done
[ $n -ge 25 ] || fail "only $n cylinder runs edited"
echo "validationEdits: $n cylinder runs' edits apply and set up: OK"
