#!/usr/bin/env python3
"""Case A's cylinder load checked by the water's momentum (docs/validation.md, session 33).

Adds surfacePressureForces rings r = R about the cylinder's axis to a copy of the finished
case's controlDict, runs postProcess on its time folders over the window, fits a sinusoid at
the wave's frequency to each ring's in-line force and compares it with linear diffraction's
force on that ring (MacCamy & Fuchs's m = 1 mode at r = R). Then the load on the cylinder that
each ring implies, F_ring - dP/dt with P the fluid's x-momentum in a < r < R (linear, the
convective flux left out), against the particles' force (`cylinder`) fitted to the same folders.
  cylinderRings.py CASE [--window 9 13] [--radii 0.23 0.3 0.4 0.5 0.7] [--axis 6.6 2.5]
"""
import argparse
import os
import shutil
import subprocess
import sys

import h5py
import numpy as np

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "regression", "checks"))
from records import latest  # noqa: E402
from diffraction import radialMode1  # noqa: E402
from regularWaves import wavenumber  # noqa: E402


# sphbasin's postProcess, not OpenFOAM's of the same name (Debian's /usr/bin/postProcess)
root = os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "..")
postProcess = os.path.join(os.environ.get("SPH_BUILD_DIR", os.path.join(root, "build")), "bin", "postProcess")


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("case")
    ap.add_argument("--window", type=float, nargs=2, default=(9, 13))
    ap.add_argument("--radii", type=float, nargs="+", default=(0.23, 0.3, 0.4, 0.5, 0.7))
    ap.add_argument("--axis", type=float, nargs=2, default=(6.6, 2.5))
    ap.add_argument("--a", type=float, default=0.23)
    ap.add_argument("--H", type=float, default=0.06)
    ap.add_argument("--T", type=float, default=1.2)
    ap.add_argument("--d", type=float, default=0.5)
    o = ap.parse_args()
    rho, g, w = 1000.0, 9.81, 2 * np.pi / o.T
    k = wavenumber(o.T, o.d)

    def theory(R):  # |F_x| of linear diffraction's pressure on the ring r = R, bed to still level
        return rho * g * o.H / 2 * np.tanh(k * o.d) / k * 2 * np.pi * R * abs(radialMode1(k, o.a, R))

    case = o.case
    if not os.path.isdir(case) or latest(case, "cylinder", "force.dat") is None:
        sys.exit("cylinderRings: %s: not a finished cylinder case (no postProcessing/cylinder/*/force.dat)" % case)
    folders = sorted((f for f in os.listdir(case) if os.path.exists(os.path.join(case, f, "particles.h5"))), key=float)
    times = np.array([float(f) for f in folders if o.window[0] - 1e-9 <= float(f) <= o.window[1] + 1e-9])
    if not os.access(postProcess, os.X_OK):
        sys.exit("cylinderRings: no %s (build sphbasin first: bin/build)" % postProcess)
    if len(times) < 5:
        sys.exit("cylinderRings: fewer than 5 time folders in the window %g-%g s" % tuple(o.window))
    cd = os.path.join(case, "system", "controlDict")
    saved = cd + ".beforeRings"
    shutil.copy(cd, saved)
    names = ["ring%d" % i for i in range(len(o.radii))]
    try:
        s = open(cd).read()
        j = s.rindex("}")
        add = "".join(
            "    %s { type surfacePressureForces; surface { type cylinder; point1 (%g %g 0); point2 (%g %g %g); "
            "radius %g; } CofR (%g %g 0); writeInterval 0.01; }\n"
            % (n, o.axis[0], o.axis[1], o.axis[0], o.axis[1], 1.6 * o.d, R, o.axis[0], o.axis[1])
            for n, R in zip(names, o.radii))
        open(cd, "w").write(s[:j] + add + s[j:])
        cmd = [postProcess, "-case", case, "-time", "%g:%g" % (times[0], times[-1])]
        for n in names:
            cmd += ["-func", n]
        subprocess.run(cmd, check=True, stdout=subprocess.DEVNULL)
    finally:
        shutil.move(saved, cd)

    def phasor(t, F):
        c = np.linalg.lstsq(np.column_stack([np.ones_like(t), np.cos(w * t), np.sin(w * t)]), F, rcond=None)[0]
        return c[1] - 1j * c[2]

    def record(name):
        e = np.loadtxt(latest(case, name, "force.dat"), comments="#")
        return phasor(times, e[[int(np.argmin(abs(e[:, 0] - t))) for t in times], 1])

    Fc = record("cylinder")
    mom = {R: [] for R in o.radii if R > o.a}
    for t in times:
        with h5py.File(os.path.join(case, folders[[float(f) for f in folders].index(t)], "particles.h5"), "r") as h:
            x, ty, v, m = h["position"][:], h["type"][:], h["velocity"][:], h["mass"][:]
        r = np.hypot(x[:, 0] - o.axis[0], x[:, 1] - o.axis[1])
        for R in mom:
            s = (ty == 0) & (r > o.a) & (r < R)
            mom[R].append(float((m[s] * v[s, 0]).sum()))
    print("cylinderRings: %d time folders over %g-%g s; MacCamy & Fuchs %.2f N" % (len(times), o.window[0], o.window[1], theory(o.a)))
    print("  particles' force (the same folders): %.2f N = %.3f" % (abs(Fc), abs(Fc) / theory(o.a)))
    for n, R in zip(names, o.radii):
        Fr = record(n)
        line = "  ring r = %.2f m: pressure force %.2f N, theory %.2f N, ratio %.3f" % (R, abs(Fr), theory(R), abs(Fr) / theory(R))
        if R in mom:
            imp = Fr - 1j * w * phasor(times, np.array(mom[R]))
            line += "; implied cylinder load %.2f N = %.3f (%+.1f deg from the particles')" % (
                abs(imp), abs(imp) / theory(o.a), np.degrees(np.angle(imp / Fc)))
        print(line)


if __name__ == "__main__":
    main()
