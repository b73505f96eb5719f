#!/bin/bash
# The cylinderDamBreak3D tutorial (an STL structure) through setupCase and a short solver run,
# and setupCase's errors for bad surfaces: open, empty, missing, unknown format (issue 4).
. "$SPH_SOURCE_DIR/tests/regression/common.sh.inc"
freshCase setupCaseGeometry cylinderDamBreak3D
sed -i 's/^endTime .*/endTime         0.02;/; s/^writeInterval .*/writeInterval   0.01;/' system/controlDict
./Allrun
grep -Eq "cylinder +structure +[1-9][0-9]* particles" log.setupCase || fail "no cylinder particles: $(cat log.setupCase)"
grep -Eq "column +fluid +3000 particles" log.setupCase || fail "column should have 3000 particles: $(grep column log.setupCase)"
[ -f postProcessing/cylinderForce/0/force.dat ] || fail "no force on the cylinder"
grep -q "Warning" log.setupCase && fail "setupCase warned: $(grep Warning log.setupCase)"

# -dry-run: counts per group, memory, domain, c0 and deltaT, and nothing written.
rm -rf 0
setupCase -dry-run > dry.log
for w in "cylinder" "MiB" "domain" "c0 = " "deltaT" "nothing written"; do
  grep -q -- "$w" dry.log || fail "dry run does not report '$w': $(cat dry.log)"
done
[ -d 0 ] && fail "dry run wrote 0/"

# Bad surfaces: each its own message naming the file, at the setupDict line of the key.
geo=constant/geometry
sed '3,9d' $geo/cylinder.stl > $geo/open.stl       # the first facet removed: 3 open edges
: > $geo/empty.stl
cp $geo/cylinder.stl $geo/cylinder.step
check() {  # file, expected message
  sed -i "s|^\( *file *\).*;|\1\"$1\";|" system/setupDict
  if out=$(setupCase -dry-run 2>&1); then fail "setupCase accepted $1"; fi
  grep -q -- "$2" <<< "$out" || fail "expected '$2' for $1 in: $out"
  grep -q "setupDict:[0-9]*: key 'file'" <<< "$out" || fail "no file:line: key in: $out"
  echo "ok $1: $(grep -m1 -- "$2" <<< "$out")"
}
check open.stl "open.stl' is not closed (not watertight): 3 open (boundary) edges"
check empty.stl "empty.stl' is empty (0 bytes)"
check missing.stl "missing.stl' does not exist"
check cylinder.step "unknown surface format '.step'"
echo "setupCaseGeometry: OK"
