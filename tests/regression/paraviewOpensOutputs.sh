#!/bin/bash
# Issue 5: the outputs open in real ParaView (Debian's paraview 5.11, pvbatch under Xvfb). A coarse
# damBreak2D (dx = 0.05, 3 saved times) goes through setupCase, wcsphSolver and particlesToVTK;
# pvbatch then opens VTK/<case>.pvd (PVDReader), the last time folder's particles.xmf (XDMFReader,
# Xdmf3ReaderS) and the temporal particles.xmf (XDMFReader, Xdmf3ReaderT), and checks time
# values, point counts, point-array names, value ranges and bounds against the HDF5 files (read
# with h5py), and renders the last time coloured by pressure into a PNG that must not be blank.
# bin/setupParaView (run by bin/Alltest, and here: quick once done) provides pvbatch; if it
# cannot, this test fails.
. "$(dirname "$0")/common.sh.inc"
export SPH_PARAVIEW_DIR="${SPH_PARAVIEW_DIR:-$(cd "$SPH_BIN/.." && pwd)/paraview}"
pvbatch="$("$SPH_SOURCE_DIR/bin/setupParaView")" || fail "ParaView is not usable here (bin/setupParaView failed)"
freshCase paraviewOpensOutputs damBreak2D
setKey system/setupDict dx 0.05
setKey system/controlDict endTime 0.02
setKey system/controlDict writeInterval 0.01
setupCase > log.setupCase 2>&1 || fail "setupCase: $(tail -5 log.setupCase)"
wcsphSolver > log.wcsphSolver 2>&1 || fail "wcsphSolver: $(tail -5 log.wcsphSolver)"
particlesToVTK > log.particlesToVTK 2>&1 || fail "particlesToVTK: $(tail -5 log.particlesToVTK)"
[ "$(ls -d 0 0.01 0.02 2> /dev/null | wc -l)" -eq 3 ] || fail "expected time folders 0 0.01 0.02: $(ls)"
$PY "$checks/paraviewCheck.py" expect . > expected.json || fail "reading the HDF5 files: $(cat expected.json)"
png="$SPH_WORK/paraviewOpensOutputs/pressure.png"
runCheck() { timeout 300 "$pvbatch" "$checks/paraviewCheck.py" check . expected.json "$png" > log.pvbatch 2>&1; }
# xvfb-run -a can lose a race for a display number with another xvfb-run: then once more.
runCheck || { grep -q "Xvfb failed to start" log.pvbatch && runCheck; } \
  || fail "pvbatch: $(grep -v '^ *[0-9]* *0x' log.pvbatch | tail -20)"
cat log.pvbatch
grep -q "^paraviewCheck: OK" log.pvbatch || fail "pvbatch did not finish its checks"
! grep -E "ERR\||HDF5-DIAG|Traceback" log.pvbatch || fail "ParaView reported errors (log.pvbatch above)"
echo "paraviewOpensOutputs: OK (image: $png)"
