#!/bin/bash
# Bad input to setupCase gives a clear error (file, line, key) and a non-zero exit.
set -uo pipefail
: "${SPH_BIN:?}" "${SPH_SOURCE_DIR:?}" "${SPH_WORK:?}"
work="$SPH_WORK/setupCaseErrors"
rm -rf "$work"; mkdir -p "$work"
status=0
check() {  # name, sed expression on setupDict, expected text in the error
  local name="$1" expr="$2" expect="$3"
  rm -rf "$work/$name"; cp -r "$SPH_SOURCE_DIR/tutorials/damBreak2D" "$work/$name"
  sed -i "$expr" "$work/$name/system/setupDict"
  if out=$("$SPH_BIN/setupCase" -case "$work/$name" -dry-run 2>&1); then
    echo "FAIL $name: setupCase exited 0"; status=1; return
  fi
  if ! grep -q -- "$expect" <<< "$out"; then
    echo "FAIL $name: expected '$expect' in:"; echo "$out"; status=1; return
  fi
  echo "ok $name: $(grep -m1 -- "$expect" <<< "$out")"
}
check unknownType 's/type    box;/type    boks;/' "valid: box"
check unknownRole 's/role    fluid;/role    water;/' "valid: fluid wall structure cut"
check badDx 's/^dx .*/dx          -1;/' "setupDict:"
check missingSemicolon 's/^dimension   2;/dimension   2/' "setupDict:"
check badFace 's/open    (zMax);/open    (top);/' "valid: xMin xMax yMin yMax zMin zMax"
check unknownMacro 's/\$depth/$height/' "height"
if "$SPH_BIN/setupCase" -case "$work/doesNotExist" > /dev/null 2>&1; then echo "FAIL: missing case accepted"; status=1; fi
if "$SPH_BIN/setupCase" -bogus > /dev/null 2>&1; then echo "FAIL: unknown option accepted"; status=1; fi
exit $status
