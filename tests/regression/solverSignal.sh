#!/bin/bash
# SIGTERM (and SIGINT) make the solver write the current time and exit 0; the run then
# continues from that folder. The process is named wcsphSolver (pkill wcsphSolver finds it).
. "$(dirname "$0")/common.sh.inc"
freshCase solverSignal damBreak2D
setKey system/setupDict dx 0.02
setKey system/controlDict endTime 100
setKey system/controlDict writeInterval 50
setupCase > log.setupCase
for sig in TERM INT; do
  wcsphSolver > log.$sig 2>&1 &
  pid=$!
  sleep 3
  # the process keeps its name after its one re-exec (ThreadPolicy.cpp), so pkill and top find it
  [ "$(cat /proc/$pid/comm 2>/dev/null)" = wcsphSolver ] || fail "process name '$(cat /proc/$pid/comm)', not wcsphSolver"
  kill -$sig $pid
  rc=0; wait $pid || rc=$?
  [ $rc -eq 0 ] || fail "SIG$sig: exit status $rc; $(tail -3 log.$sig)"
  grep -q "SIG$sig received" log.$sig || fail "SIG$sig: not reported in the log"
  t=$(sed -n 's/^Writing time = //p' log.$sig | tail -1)
  [ -n "$t" ] && [ -f "$t/particles.h5" ] && [ -f "$t/uniform/time" ] || fail "SIG$sig: no time folder written"
  echo "SIG$sig: wrote time $t"
done
grep -q "Restarting from time" log.INT || fail "the second run did not restart from the first one's folder"
echo "solverSignal: OK"
