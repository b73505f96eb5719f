#!/bin/bash
# The §6 cylinder in a short, narrow channel: a sandbox for case A's force at about a quarter of
# the full basin's particles (docs/validation.md, session 18). The tutorial verticalCylinder3D
# with the basin 8 m x 1.5 m instead of 12 m x 5 m: the cylinder (a = 0.23 m) at x = 3.6 m on the
# centre line y = 0.75 m, the sponge over 5-8 m, case A's wave (H 6 cm, T 1.2 s, d 0.5 m), 9.6 s.
# The walls 0.52 m from the cylinder's sides change its force from MacCamy & Fuchs's; the
# reference is the linear theory of this channel (linearBasin.py with its geometry), over the
# window 6-9.6 s: after the ramped train has reached the cylinder and before its reflection can
# come back from the paddle. With the cylinder centred, the side walls are the symmetry planes of
# a row of cylinders 1.5 m apart, so no transverse mode is excited below 2 pi / 1.5 m^-1 > k.
#   [delta=D] [hCoef=C] [layers=N] [models='E; ...'] [height=H] [relax=lattice] [maxDt=S]
#   [minWall=M] [cfl=C]
#     tests/validation/cylinderChannel.sh DIR DX [paper|dfp|ghost]
# Prints linearBasin.py's tables: the force per period and over the window, the gauges, probes;
# then the force of the pressure over the face (cylinderPressure). delta=D: the delta-SPH
# coefficient instead of the tutorial's 0.02; hCoef=C: h = C dx instead of the tutorial's 2.5 dx;
# layers=N: N boundary layers on the walls and the cylinder (wallLayout) instead of the tutorial's
# 5, the paddle max(N, 3) dx thick behind its face at x = 0.2 m, the back wall and the domain box
# moved with them (setCylinderLayers, cylinderBasin.sh.inc): walls as thick as the kernel's
# support 2h need N >= 2 hCoef. models: entries appended to
# constant/sphProperties, e.g. models='kernelCorrection CSPM; turbulence SPS;' (docs/models.md).
# height=H: the wave maker's target height instead of case A's 6 cm; the theory stays case A's
# (compare with --phase's figures, which are taken against the height that arrives).
# relax=lattice: no relaxed start beside the cylinder (the tutorial's since session 30), as every
# run of this script documented before then. maxDt=S: controlDict's maxDeltaT S s instead of the
# tutorial's 0.002 (at h = 2.5 dx and cfl=0.4 that cap sets the step); minWall=M: minWallDistance M
# (fluid laid M dx from every boundary particle, docs/geometry.md); cfl=C: cflNumber C instead of
# the tutorial's 0.4. Until session 33 the tutorial was h = 1.5 dx, 2 layers, delta 0.1, maxDt
# 0.001 and cfl 0.2: `hCoef=1.5 layers=2 delta=0.1 maxDt=0.001 cfl=0.2` is a run of then.
set -eu
root=$(cd "$(dirname "$0")/../.." && pwd)
dir=$1 dx=$2 walls=${3:-paper}
case "$walls" in paper | dfp | ghost) ;; *) echo "cylinderChannel.sh: walls '$walls': expected paper, dfp or ghost" >&2; exit 1 ;; esac
for v in delta hCoef height maxDt minWall cfl; do  # checked before DIR is replaced
  val=${!v:-}
  [ -z "$val" ] || [[ "$val" =~ ^[0-9]*\.?[0-9]+$ ]] || { echo "cylinderChannel.sh: $v '$val': expected a positive number" >&2; exit 1; }
done
case "${layers:-1}" in [1-9]) ;; *) echo "cylinderChannel.sh: layers '$layers': expected 1 to 9" >&2; exit 1 ;; esac
. "$root/etc/bashrc"
PY=${PY:-/usr/bin/python3}
rm -rf "$dir"
mkdir -p "$(dirname "$dir")"
cp -r "$root/tutorials/verticalCylinder3D" "$dir"
cd "$dir"
rm -f Allrun Allclean
f=system/setupDict
case "${relax:-}" in "") ;; lattice) sed -i "/^        relaxFluid /d" $f ;; *) echo "cylinderChannel.sh: relax '$relax': expected lattice" >&2; exit 1 ;; esac
sed -i "s/^dx .*/dx          $dx;/; s/(12.1 5.3 1.5)/(8.1 1.8 1.5)/; s/(12 5 0.8)/(8 1.5 0.8)/; s/(0.2 5 0.8)/(0.2 1.5 0.8)/" $f
sed -i 's/(12 5 $depth)/(8 1.5 $depth)/; s/(6.6 2.5 -0.3)/(3.6 0.75 -0.3)/; s/(6.6 2.5 0.8)/(3.6 0.75 0.8)/' $f
sed -i 's/x0              9;/x0              5;/' constant/waveProperties
c=system/controlDict
sed -i 's/^endTime .*/endTime         9.6;/; s/(6.6 2.5 0)/(3.6 0.75 0)/; s/(6.6 2.5 0.8)/(3.6 0.75 0.8)/' $c
sed -i 's/((4 2.5) (6.0 2.5) (6.35 2.5) (6.85 2.5) (6.6 2.25) (6.6 0.5))/((2 0.75) (3.0 0.75) (3.35 0.75) (3.85 0.75) (3.6 0.5) (3.6 0.1))/' $c
sed -i 's/(6.35 2.5 /(3.35 0.75 /g; s/(6.6 2.25 /(3.6 0.5 /g; s/(6.85 2.5 /(3.85 0.75 /g' $c
if [ "$walls" = dfp ]; then
  sed -i 's/^\(    beta  *[0-9.]*;\)/\1\n    densityFromPressure yes;/' constant/sphProperties
elif [ "$walls" = ghost ]; then
  sed -i 's/^\(    type  *\)modifiedDBC;/\1ghostNodeDBC;/; /^    beta  *[0-9.]*;/d' constant/sphProperties
  grep -q ghostNodeDBC constant/sphProperties || { echo "cylinderChannel.sh: no modifiedDBC entry to replace" >&2; exit 1; }
fi
if [ -n "${delta:-}" ]; then
  sed -i "s/^\(    delta  *\)[0-9.]*;/\1$delta;/" constant/sphProperties
  grep -q "^    delta  *$delta;" constant/sphProperties || { echo "cylinderChannel.sh: no delta entry to set" >&2; exit 1; }
fi
if [ -n "${hCoef:-}" ]; then
  sed -i "s/^hCoef  *[0-9.]*;/hCoef           $hCoef;/" constant/sphProperties
  grep -q "^hCoef  *$hCoef;" constant/sphProperties || { echo "cylinderChannel.sh: no hCoef entry to set" >&2; exit 1; }
fi
if [ -n "${height:-}" ]; then
  sed -i "s/^\(        height  *\)[0-9.]*;/\1$height;/" constant/waveProperties
  grep -q "^        height  *$height;" constant/waveProperties || { echo "cylinderChannel.sh: no height entry to set" >&2; exit 1; }
fi
if [ -n "${cfl:-}" ]; then
  sed -i "s/^\(    cflNumber  *\)[0-9.]*;/\1$cfl;/" constant/sphProperties
  grep -q "^    cflNumber  *$cfl;" constant/sphProperties || { echo "cylinderChannel.sh: no cflNumber entry to set" >&2; exit 1; }
fi
if [ -n "${maxDt:-}" ]; then
  sed -i "s/^maxDeltaT .*/maxDeltaT       $maxDt;/" $c
  grep -q "^maxDeltaT  *$maxDt;" $c || { echo "cylinderChannel.sh: no maxDeltaT entry to set" >&2; exit 1; }
fi
if [ -n "${minWall:-}" ]; then
  sed -i "s/^depth .*/&\nminWallDistance $minWall;/" $f
  grep -q "^minWallDistance $minWall;" $f || { echo "cylinderChannel.sh: no depth entry in $f" >&2; exit 1; }
fi
if [ -n "${models:-}" ]; then
  printf '%s\n' "$models" >> constant/sphProperties
fi
# the plates, back wall, cylinder's foot and domain fitted to DX and the layers (the tutorial's
# are at dx 0.05)
. "$root/tests/validation/cylinderBasin.sh.inc"
setCylinderLayers "${layers:-$(sed -n 's/^wallLayout { layers \([0-9]*\); }.*/\1/p' $f)}" 1.5 || exit 1
grep -q "x0              5;" constant/waveProperties && grep -q "(8 1.5 0.8)" $f && grep -q "(3.6 0.75 0)" $c && grep -q "(3.85 0.75 0.4)" $c &&
  grep -q "^    max (8.1 [0-9.]* 1.5);" $f && grep -q "(3.6 0.75 -[0-9.]*)" $f || {
  echo "cylinderChannel.sh: the tutorial's dictionaries changed; update the edits" >&2
  exit 1
}
setupCase > log.setupCase 2>&1 || { tail -5 log.setupCase >&2; exit 1; }
wcsphSolver > log.wcsphSolver 2>&1 || { tail -5 log.wcsphSolver >&2; exit 1; }
grep "End of run" -A1 log.wcsphSolver
$PY "$root/tests/regression/checks/linearBasin.py" --case . --width 1.5 --length 8 --centre 3.6 0.75 --sponge 5 \
  --end 9.6 --first 3.6 --window 6 9.6 --gauges --probes --phase
if [ -d postProcessing/cylinderPressure ]; then
  echo "the pressure integrated over the face (cylinderPressure):"
  $PY "$root/tests/regression/checks/linearBasin.py" --case . --width 1.5 --length 8 --centre 3.6 0.75 --sponge 5 \
    --end 9.6 --first 3.6 --window 6 9.6 --phase --force cylinderPressure
fi
