#!/bin/bash
# Case A's wave with nothing in its way (docs/validation.md, session 25): the cylinder basin's
# scheme, wave maker and sponge (tutorials/verticalCylinder3D's constant/) in a 3D flume about
# 0.4 m wide with periodic sides (tutorials/waveBasin3D's geometry), 13 s. Gauges at x = 1-8 m,
# at the cylinder's face (6.37 m) and axis (6.6 m) on the centre line, each as a crossing
# (surfaceElevation) and from the column's volume (meanLevel); p and U every 5 cm up the column
# at x = 6 m. A few minutes a run at dx 0.05 on 2 threads, against the basin's 35 minutes.
#   [hCoef=C] [layers=N] [absorption=no] [models='TEXT'] [dim=2] [width=W] [length=L endTime=T]
#   tests/validation/incidentFlume.sh DIR DX
# Prints the first harmonic of eta per period at each gauge over H/2, the mean at the axis over
# the cylinder's window 9-13 s (emptyBasin.py), and the kinematics at x = 6 m per the volume
# gauge's eta (incidentKinematics.py); with endTime >= 20 s also the wave's celerity over 1-8 m.
# hCoef=C: h = C dx instead of the tutorial's (2.5 since session 34), with ceil(2C) wall layers and
# a paddle as thick (the kernel's support; before session 34 a run without hCoef was at 1.5 dx
# with waveBasin3D's 2 layers: `hCoef=1.5 layers=2` now, the wall behind the paddle aside);
# layers=N: N wall layers instead;
# absorption=no: the paddle's active absorption off; models:
# entries appended to constant/sphProperties (e.g. 'shifting fickian;'); dim=2: the same case in
# the x-z plane (2D kernel, no y), to tell what is 3D's from what is the scheme's; width: the
# flume's width in m (default 0.4; whole spacings, at least 4); length: the flume's length in m
# (default 12; the sponge keeps its 3 m at the far end), so that a longer run (endTime, default 13 s)
# sees no wave come back from it.
set -eu
root=$(cd "$(dirname "$0")/../.." && pwd)
[ $# -eq 2 ] || { echo "usage: [hCoef=C] [layers=N] [absorption=no] [models=TEXT] [dim=2] [width=W] [length=L endTime=T] incidentFlume.sh DIR DX" >&2; exit 1; }
dir=$1 dx=$2
for v in dx hCoef width length endTime; do
  val=${!v:-}
  [ -z "$val" ] || [[ "$val" =~ ^[0-9]*\.?[0-9]+$ ]] || { echo "incidentFlume.sh: $v '$val': expected a positive number" >&2; exit 1; }
done
case "${layers:-1}" in [1-9]) ;; *) echo "incidentFlume.sh: layers '$layers': expected 1 to 9" >&2; exit 1 ;; esac
case "${absorption:-yes}" in yes | no) ;; *) echo "incidentFlume.sh: absorption '$absorption': expected yes or no" >&2; exit 1 ;; esac
case "${dim:-3}" in 2 | 3) ;; *) echo "incidentFlume.sh: dim '$dim': expected 2 or 3" >&2; exit 1 ;; esac
. "$root/etc/bashrc"
PY=${PY:-/usr/bin/python3}
rm -rf "$dir"
mkdir -p "$(dirname "$dir")"
cp -r "$root/tutorials/waveBasin3D" "$dir"
cd "$dir"
rm -f Allrun Allclean
cp "$root/tutorials/verticalCylinder3D/constant/sphProperties" "$root/tutorials/verticalCylinder3D/constant/waveProperties" constant/
[ "${dim:-3}" = 2 ] || echo "periodic        (y);" >> constant/sphProperties
sed -i 's/^\(    cflNumber  *\)[0-9.]*;/\10.4;/' constant/sphProperties
[ -z "${models:-}" ] || echo "$models" >> constant/sphProperties
# the width: whole lattice spacings, about 0.4 m (or width)
read -r W yc <<< "$($PY -c "n = max(4, round(${width:-0.4} / $dx)); print('%.10g %.10g' % (n * $dx, n * $dx / 2))")"
[ "${dim:-3}" = 3 ] || W=0 yc=0
L=${length:-12} tEnd=${endTime:-13}
read -r L1 L4 x0 <<< "$($PY -c "print('%.10g %.10g %.10g' % ($L + 0.1, $L + 0.4, $L - 3))")"
f=system/setupDict
sed -i "s/^dx .*/dx          $dx;/; s/(12.1 2  1.5)/($L1 $W 1.5)/; s/(12 2 0.8)/($L $W 0.8)/; s/(0.2 2 0.8)/(0.2 $W 0.8)/; s/(12 2 0.5)/($L $W 0.5)/" $f
sed -i "s/^\( *x0 *\)9;/\1$x0;/" constant/waveProperties
grep -q "x0 *$x0;" constant/waveProperties || { echo "incidentFlume.sh: the sponge's x0 entry was not found" >&2; exit 1; }
hCoef=${hCoef:-$(sed -n 's/^hCoef  *\([0-9.]*\);.*/\1/p' constant/sphProperties)}
if [ -n "$hCoef" ]; then
  sed -i "s/^hCoef  *[0-9.]*;/hCoef           $hCoef;/" constant/sphProperties
  grep -q "^hCoef  *$hCoef;" constant/sphProperties || { echo "incidentFlume.sh: no hCoef entry to set" >&2; exit 1; }
  read -r N px wx dmin <<< "$($PY -c "import math; n = ${layers:-math.ceil(2 * $hCoef)}; px = 0.2 - max(n, 3) * $dx; print(n, '%.10g %.10g %.10g' % (px, px - 0.25, px - 0.25 - (n + 1) * $dx))")"
  sed -i "s/^\(dx .*\)/\1\nwallLayout { layers $N; }/; s/min (-0.1 0 -0.1);/min ($dmin 0 -0.4);/" $f
  sed -i "s/max ($L1 $W 1.5);/max ($L4 $W 1.5);/; s/        min     (0 0 0);/        min     ($wx 0 0);/; s/        min     (0.05 0 0);/        min     ($px 0 0);/" $f
  grep -q "^wallLayout { layers $N; }" $f && grep -q "min ($dmin 0 -0.4);" $f && grep -q "min     ($px 0 0);" $f ||
    { echo "incidentFlume.sh: waveBasin3D's domain, walls or paddle were not found in $f" >&2; exit 1; }
fi
[ "${dim:-3}" = 3 ] || sed -i 's/^dimension .*/dimension   2;/; s/open    (yMin yMax zMax);.*/open    (zMax);/' $f
[ "${absorption:-yes}" = yes ] || sed -i 's/activeAbsorption yes;/activeAbsorption no; /' constant/waveProperties
grep -q "($L $W 0.5)" $f || { echo "incidentFlume.sh: the water box of waveBasin3D's setupDict was not found" >&2; exit 1; }
g="(1 $yc) (2 $yc) (3 $yc) (4 $yc) (5 $yc) (6 $yc) (6.37 $yc) (6.6 $yc) (7 $yc) (8 $yc)"
p=$($PY -c "print(' '.join('(6 $yc %g)' % (0.025 + 0.05 * k) for k in range(10)))")
c=system/controlDict
sed -i "s/^endTime .*/endTime $tEnd;/; s/^writeInterval .*/writeInterval 1;/" $c
sed -i '/^functions/,$d' $c
cat >> $c <<EOF
functions
{
    surfaceElevation { type surfaceElevation; gauges ($g); stillWaterLevel 0.5; writeInterval 0.01; }
    meanLevel { type surfaceElevation; surface volume; gauges ($g); stillWaterLevel 0.5; writeInterval 0.01; }
    probes { type probes; fields (p U); probeLocations ($p); writeInterval 0.01; }
}
EOF
setupCase > log.setupCase 2>&1 || { tail -5 log.setupCase; exit 1; }
wcsphSolver > log.wcsphSolver 2>&1 || { tail -5 log.wcsphSolver; exit 1; }
grep -A1 "^End of run" log.wcsphSolver
checks="$root/tests/regression/checks"
$PY - "$checks" "$tEnd" <<'P'
import sys
import numpy as np
sys.path.insert(0, sys.argv[1])
from emptyBasin import per_period
from records import header_points, latest
T, t1 = 1.2, float(sys.argv[2])
for obj in ("surfaceElevation", "meanLevel"):
    path = latest(".", obj, "surfaceElevation.dat")
    e, pts = np.loadtxt(path, comments="#"), header_points(path, "Gauge")
    print("%s: first harmonic of eta per period / (H/2), periods from 5.4 s" % obj)
    late = []
    for g, (x, _) in enumerate(pts):
        a = per_period(e[:, 0], e[:, 1 + g], (5.4, t1), T) / 0.03
        print("  x = %-5g %s" % (x, " ".join("%.3f" % v for v in a)))
        late.append((x, a[7:].mean() if len(a) > 8 else None))  # periods from 13.8 s: the train's front has passed 8 m
    if late[0][1] is not None:
        print("  mean over the periods from 13.8 s: " + ", ".join("x = %g: %.3f" % xa for xa in late))
        x0, a0 = late[0]
        for x, a in late[1:]:
            if x == 6.6:
                L = 2 * np.pi / 3.0675  # the wavelength at d = 0.5 m, T = 1.2 s (formulas.md (a))
                print("  loss from x = %g to %g m: %.1f %% of the height, %.2f %% per wavelength" % (x0, x, 100 * (1 - a / a0), 100 * (1 - (a / a0) ** (L / (x - x0)))))
    if obj == "surfaceElevation" and t1 >= 20:
        # celerity: the first harmonic's phase against x over 1-8 m, 13.8-20 s (the train's front
        # past 8 m, no return from the sponge), as a wavenumber, against linear theory's and
        # Stokes's third order (Fenton 1985, the first definition: c / c0 = 1 + (ka)^2 C2 / C0,
        # C0 = sqrt(tanh kd), C2 = (2 + 7 S^2) / (4 (1 - S)^2), S = sech 2kd)
        w, k0, d = 2 * np.pi / T, 3.0675, 0.5
        s = (e[:, 0] >= 13.8) & (e[:, 0] <= 20)
        A = np.column_stack([np.cos(w * e[s, 0]), np.sin(w * e[s, 0]), np.ones(s.sum())])
        xs, ph, am = [], [], []
        for g, (x, _) in enumerate(pts):
            if x <= 8:
                c = np.linalg.lstsq(A, e[s, 1 + g], rcond=None)[0]
                xs.append(x); ph.append(np.arctan2(c[1], c[0])); am.append(np.hypot(c[0], c[1]))
        # the gauges lie 1 m apart, about half a wavelength: unwrap about linear theory's phase
        xs = np.array(xs)
        k = k0 + np.polyfit(xs, np.unwrap(np.array(ph) - k0 * xs), 1)[0]
        ka = k0 * np.mean(am)
        S = 1 / np.cosh(2 * k0 * d)
        c3 = 1 + ka**2 * (2 + 7 * S**2) / (4 * (1 - S) ** 2) / np.sqrt(np.tanh(k0 * d))
        print("  celerity over x = 1-8 m, 13.8-20 s: k = %.4f 1/m, c / c_linear = %.4f (Stokes third order at the mean height: %.4f)" % (k, k0 / k, c3))
P
$PY "$checks/emptyBasin.py" . --H 0.06 --window 9 13 --axis 6.6 "$yc"
$PY "$checks/incidentKinematics.py" . --H 0.06 --gauge 5 --level meanLevel --probes probes --window 9 13
