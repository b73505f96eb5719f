#!/bin/bash
# bin/validate --only: an unknown case, or a CASE/LABEL that the level does not have, stops
# before any run with a non-zero exit and names what is valid (the labels of that case).
. "$(dirname "$0")/common.sh.inc"
out="$SPH_WORK/validateOnly"
rm -rf "$out"
set +e
msg=$("$SPH_SOURCE_DIR/bin/validate" --quick --output "$out" --only damBreak2D/dx0.4 2>&1)
rc=$?
set -e
[ $rc -ne 0 ] || fail "a label the level lacks exited 0: $msg"
[[ "$msg" == *"no run 'damBreak2D/dx0.4'; labels of damBreak2D: dx0.04 dx0.02"* ]] ||
  fail "the labels were not listed: $msg"
[ -z "$(ls -A "$out" 2>/dev/null)" ] || fail "something ran: $(ls "$out")"
set +e
msg=$("$SPH_SOURCE_DIR/bin/validate" --quick --output "$out" --only damBreak9D 2>&1)
rc=$?
set -e
[ $rc -ne 0 ] && [[ "$msg" == *"unknown case 'damBreak9D'; valid: "*damBreak2D* ]] || fail "an unknown case: rc $rc, $msg"
echo "validateOnly: OK"
