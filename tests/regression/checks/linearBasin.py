#!/usr/bin/env python3
"""Linear theory of the §6 basin in time: what MacCamy & Fuchs's cylinder feels in a basin with
side walls, a paddle that ramps up and a sponge, so that a run's force can be read against the
basin it ran in as well as against open water.

For a cylinder from the bed through the surface on a flat bed the linear problem separates: the
pressure is rho g eta cosh k(z+d) / cosh kd, and eta(x, y, t) at the carrier frequency w obeys
the Helmholtz equation (MacCamy & Fuchs 1954; formulas.md (c)). In time this is the
time-dependent mild-slope equation on a constant depth (Smith & Sprinks 1975):
    eta_tt + gamma eta_t = c cg lap(eta) - (w^2 - k^2 c cg) eta,
which has the dispersion relation's phase speed and group speed at w (formulas.md (a)), so a
ramped wave train's front and the scattered waves travel as they should.

Discretisation: a square grid of spacing h (finite volumes, leapfrog in time). The walls and the
cylinder (the cells whose centre lies inside it) have no flux through their faces; the paddle's
face at x0 holds eta = H/2 r(t) sin(w t), with the wave makers' half-cosine ramp r over rampTime;
the sponge is gamma = gmax s^2 over its length (s from 0 to 1). The force is the pressure's
depth integral, rho g tanh(kd)/k, over the cylinder's faces, each taking the eta of its fluid
cell extrapolated to the face. The moment's depth profile is the same at every point, so in this
theory the moment's ratio to MacCamy & Fuchs equals the force's.

    linearBasin.py [--width 5] [--length 12] [--centre 6.6 2.5] [--sponge 9] [--h 0.02] [--end 13] [--case DIR --window 9 13] [--harmonic] [--surface] [--gauges] [--probes] [--phase]
prints the force per wave period against MacCamy & Fuchs and, with --case, a run's force
(postProcessing/cylinder) against both (the window's figure always as cylinderForce.py takes it:
half the mean range). --surface also compares the rise and fall of the water
beside the cylinder: in the run's time folders within the window, the mean height of the three
highest fluid particles in sectors (+-20 degrees) in front of, beside and behind the cylinder, at
its face (r 0.23-0.30 m) and further out; half its range over those instants against the
theory's eta sampled at the same instants (the sectors' mid radius). --gauges: the wave height
per period at the run's surfaceElevation gauges against the theory's at the same points.
--probes: the pressure amplitude per period at the run's facePressure probes against the
theory's, rho g eta cosh(k z)/cosh(k d) (the one propagating mode, z above the bed); for probes
sampled only at the time folders (`postProcess -func facePressure` on a run made before the
tutorial had them) a sinusoid at the wave's frequency fitted over --window instead. --phase: the
run's force as a complex ratio to the theory's (sinusoids at the wave's frequency fitted over
--window), the difference between the run's and the theory's wave phase at the first gauge taken
out: its part in phase with the theory's force and its part 90 degrees ahead."""
import argparse
import json
import math
import os
import sys

import numpy as np

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import cylinderForce  # noqa: E402  (MacCamy & Fuchs, the amplitude over whole periods)
from records import latest  # noqa: E402


def waves(T, d, g=9.81):
    """w, k, c, cg at the period T on the depth d (formulas.md (a))."""
    w = 2 * math.pi / T
    k = cylinderForce.ppp.wavenumber(w, d, g)
    c = w / k
    return w, k, c, 0.5 * c * (1 + 2 * k * d / math.sinh(2 * k * d))


def simulate(H=0.06, T=1.2, d=0.5, a=0.23, h=0.02, width=5.0, length=12.0, x0=0.2, centre=(6.6, None),
             sponge=9.0, gmax=10.0, ramp=2.4, end=13.0, cylinder=True, gauges=((4.0, None),), g=9.81, rho=1000.0):
    """The basin's linear response: times, the cylinder's in-line force [N] and eta at the gauges
    (x, y; y None: the basin's centre line)."""
    w, k, c, cg = waves(T, d, g)
    C2, mass = c * cg, w * w - k * k * c * cg
    nx, ny = int(round((length - x0) / h)), int(round(width / h))
    x, y = x0 + (np.arange(nx) + 0.5) * h, (np.arange(ny) + 0.5) * h
    X, Y = np.meshgrid(x, y, indexing="ij")
    xc, yc = centre[0], width / 2 if centre[1] is None else centre[1]
    fluid = np.ones((nx, ny))
    if cylinder:
        fluid[(X - xc) ** 2 + (Y - yc) ** 2 < a * a] = 0
    fx, fy = fluid[1:, :] * fluid[:-1, :], fluid[:, 1:] * fluid[:, :-1]
    s = np.clip((x - sponge) / (length - sponge), 0, None)
    gam = (gmax * s * s)[:, None]
    dt = T / math.ceil(T / (0.9 * 2 / math.sqrt(C2 * 8 / h ** 2 + mass)))  # leapfrog's limit, whole steps per T
    # faces of the body: the solid east (its outward normal -x: F_x += p h) or west of a fluid cell
    # whose own other neighbour is fluid too (for the extrapolation to the face)
    east = np.argwhere((fluid[1:-1, :] == 1) & (fluid[2:, :] == 0)) + (1, 0)
    west = np.argwhere((fluid[1:-1, :] == 1) & (fluid[:-2, :] == 0)) + (1, 0)
    zf = rho * g * math.tanh(k * d) / k * h
    gi = [(min(nx - 1, int((gx - x0) / h)), min(ny - 1, int((yc if gy is None else gy) / h))) for gx, gy in gauges]
    eta, old = np.zeros((nx, ny)), np.zeros((nx, ny))
    cp, cm = 1 + 0.5 * gam * dt, 1 - 0.5 * gam * dt
    steps = int(round(end / dt))
    t, F, E = np.arange(1, steps + 1) * dt, np.zeros(steps), np.zeros((steps, len(gi)))
    lap = np.zeros_like(eta)
    for n in range(steps):
        tn = n * dt
        r = 1.0 if tn >= ramp else 0.5 * (1 - math.cos(math.pi * tn / ramp))
        lap[:] = 0
        q = fx * (eta[1:, :] - eta[:-1, :])
        lap[:-1, :] += q
        lap[1:, :] -= q
        q = fy * (eta[:, 1:] - eta[:, :-1])
        lap[:, :-1] += q
        lap[:, 1:] -= q
        lap[0, :] += 2 * (0.5 * H * r * math.sin(w * tn) - eta[0, :])  # the paddle's face holds eta
        new = (2 * eta - cm * old + dt * dt * (C2 / h ** 2 * lap - mass * eta)) / cp * fluid
        old, eta = eta, new
        pe = 1.5 * eta[east[:, 0], east[:, 1]] - 0.5 * eta[east[:, 0] - 1, east[:, 1]]
        pw = 1.5 * eta[west[:, 0], west[:, 1]] - 0.5 * eta[west[:, 0] + 1, west[:, 1]]
        F[n] = zf * (pe.sum() - pw.sum())
        E[n] = [eta[i, j] for i, j in gi]
    return t, F, E


def sinusoid(ts, v, w):
    """Least squares v ~ c0 cos(w t) + c1 sin(w t) + mean: (c0, c1)."""
    c = np.linalg.lstsq(np.c_[np.cos(w * ts), np.sin(w * ts), np.ones_like(ts)], v, rcond=None)[0]
    return c[0], c[1]


def periods(t, v, start, T, harmonic=False):
    """Each whole period from start: [(t0, amplitude)], the amplitude half the range, or with
    harmonic that of the first harmonic (a least-squares fit of the mean and the first two
    harmonics over the period: blind to noise well above the wave's frequency)."""
    out, t0, w = [], start, 2 * math.pi / T
    while t0 + T <= t[-1] + 1e-9:
        s = (t >= t0 - 1e-9) & (t < t0 + T - 1e-9)
        if harmonic:
            out.append((t0, float(abs(cylinderForce.first_harmonic(t[s], v[s], w)))))
        else:
            out.append((t0, 0.5 * float(np.ptp(v[s]))))
        t0 += T
    return out


SECTORS = (("front", math.pi), ("side", math.pi / 2), ("back", 0.0))
RINGS = ((0.23, 0.30), (0.30, 0.40), (0.55, 0.65))


def surface(case, window, xc=6.6, yc=2.5):
    """{(sector, ring): (times, heights)} of the run's fluid surface beside the cylinder."""
    import particles  # h5py only where the time folders are read
    out = {}
    for name in particles.times(case):
        t = float(name)
        if not window[0] <= t <= window[1]:
            continue
        p = particles.read(case, name)
        q = p["position"][p["type"] == 0]
        r, th = np.hypot(q[:, 0] - xc, q[:, 1] - yc), np.abs(np.arctan2(q[:, 1] - yc, q[:, 0] - xc))
        for name, s0 in SECTORS:
            for ring in RINGS:
                m = (r >= ring[0]) & (r < ring[1]) & (np.abs(th - s0) < math.radians(20))
                z = np.sort(q[m, 2])[-3:].mean() if m.sum() >= 3 else float("nan")
                out.setdefault((name, ring), ([], []))[0].append(t)
                out[(name, ring)][1].append(z)
    return out


def locations(path, label="Gauge"):
    """The coordinates of each location in a probes-layout header ("# Gauge k (x y)", "# Probe k (x y z)")."""
    return [tuple(float(v) for v in l.split("(")[1].split(")")[0].split()) for l in open(path)
            if l.startswith("# " + label)]


def record(case, obj, name, option, what):
    """The path of a run's postProcessing/OBJ/<time>/NAME, or exit naming what is missing."""
    path = latest(case, obj, name)
    if path is None:
        sys.exit("linearBasin.py: %s%s has no postProcessing/%s/*/%s (the tutorial's %s)"
                 % (option, case, obj, name, what))
    return path


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("--H", type=float, default=0.06)
    ap.add_argument("--T", type=float, default=1.2)
    ap.add_argument("--d", type=float, default=0.5)
    ap.add_argument("--a", type=float, default=0.23)
    ap.add_argument("--h", type=float, default=0.02, help="grid spacing [m]")
    ap.add_argument("--width", type=float, default=5.0, help="the basin's width [m] (the paper's 5 m)")
    ap.add_argument("--length", type=float, default=12.0, help="the basin's length [m] (the paddle's face at 0.2 m)")
    ap.add_argument("--centre", type=float, nargs=2, default=(6.6, 2.5),
                    help="the cylinder's axis (x, y) in the run [m]; the theory puts it on its centre line")
    ap.add_argument("--sponge", type=float, default=9.0, help="where the sponge starts [m] (it ends at --length)")
    ap.add_argument("--end", type=float, default=13.0)
    ap.add_argument("--first", type=float, default=7.8, help="the first period tabulated starts here [s]")
    ap.add_argument("--case", default=None, help="a verticalCylinder3D run: its force against this theory")
    ap.add_argument("--window", type=float, nargs=2, default=(9.0, 13.0))
    ap.add_argument("--force", default="cylinder",
                    help="with --case: the function object whose force.dat is read (cylinder: on the boundary "
                         "particles; cylinderPressure: the pressure integrated over the face)")
    ap.add_argument("--harmonic", action="store_true",
                    help="per period, the first harmonic's amplitude (for a noisy run) instead of half the range")
    ap.add_argument("--surface", action="store_true", help="with --case: the water's rise and fall beside the cylinder")
    ap.add_argument("--gauges", action="store_true",
                    help="with --case: the wave height per period at the run's surfaceElevation gauges against the theory's")
    ap.add_argument("--probes", action="store_true",
                    help="with --case: the pressure amplitude per period at the run's facePressure probes against the "
                         "theory's rho g eta cosh(k z)/cosh(k d)")
    ap.add_argument("--phase", action="store_true",
                    help="with --case: the force's parts in phase and 90 degrees ahead of the theory's, the wave's "
                         "phase at the first gauge taken out")
    ap.add_argument("--json", default=None)
    a = ap.parse_args()
    if not 0.2 < a.sponge < a.length:
        ap.error("--sponge %g: expected between the paddle's face (0.2 m) and --length (%g m)" % (a.sponge, a.length))
    if not (0.2 + a.a < a.centre[0] < a.sponge and a.width > 2 * a.a):
        ap.error("--centre %g %g, --width %g: the cylinder (radius %g m) must lie between the paddle's face and the "
                 "sponge, in a basin wider than it" % (*a.centre, a.width, a.a))
    F0, _, _ = cylinderForce.ppp.maccamy_fuchs(a.H, a.T, a.d, a.a)
    xc, yc = a.centre
    pts = [(name, ring, xc + 0.5 * sum(ring) * math.cos(s0), a.width / 2 + 0.5 * sum(ring) * math.sin(s0))
           for name, s0 in SECTORS for ring in RINGS]
    run, gauges, probes = None, [], []
    if a.case:
        f = np.loadtxt(record(a.case, a.force, "force.dat", "", "function object '%s'" % a.force), comments="#", ndmin=2)
        run = (f[:, 0], f[:, 1])
        if a.gauges or a.phase:
            gpath = record(a.case, "surfaceElevation", "surfaceElevation.dat", "--gauges: ", "surfaceElevation object")
            g = np.loadtxt(gpath, comments="#", ndmin=2)
            # the run's gauges about its cylinder (xc, yc), the theory's about its basin's centre line
            gauges = [(x, y - yc + a.width / 2) for x, y in locations(gpath)]
        if a.probes:
            ppath = record(a.case, "facePressure", "p.dat", "--probes: ", "probes object 'facePressure'")
            pr = np.loadtxt(ppath, comments="#", ndmin=2)
            probes = locations(ppath, "Probe")
    t, F, E = simulate(H=a.H, T=a.T, d=a.d, a=a.a, h=a.h, width=a.width, length=a.length, centre=(xc, None),
                       sponge=a.sponge, end=a.end, gauges=[(x, y) for _, _, x, y in pts] + gauges +
                       [(x, y - yc + a.width / 2) for x, y, _ in probes])
    print("linear theory of the basin: %g m wide, solved on a %g m grid, H = %g m, T = %g s; MacCamy & Fuchs F0 = %.3f N"
          % (a.width, a.h, a.H, a.T, F0))
    print("  period [s]    theory/F0" + ("    run/F0   run/theory" if run else "") +
          ("   (first harmonic)" if a.harmonic else "   (half the range)"))
    for t0, fa in periods(t, F, a.first, a.T, a.harmonic):
        line = "  %5.1f-%5.1f   %7.3f" % (t0, t0 + a.T, fa / F0)
        if run:
            ra = periods(run[0], run[1], t0, a.T, a.harmonic)[0][1] if run[0][-1] >= t0 + a.T else float("nan")
            line += "   %7.3f   %7.3f" % (ra / F0, ra / fa)
        print(line)
    sel = (t >= a.window[0]) & (t <= a.window[1])
    Fw = cylinderForce.amplitude(t[sel], F[sel], a.T)
    res = dict(width=a.width, h=a.h, window=list(a.window), theoryOverMacCamyFuchs=Fw / F0)
    print("window %g-%g s: theory %+.1f %% against MacCamy & Fuchs" % (*a.window, 100 * (Fw / F0 - 1)), end="")
    if run:
        s = (run[0] >= a.window[0]) & (run[0] <= a.window[1])
        Rw = cylinderForce.amplitude(run[0][s], run[1][s], a.T)
        res.update(runOverMacCamyFuchs=Rw / F0, runOverTheory=Rw / Fw)
        print("; the run %+.1f %% against MacCamy & Fuchs, %+.1f %% against this theory"
              % (100 * (Rw / F0 - 1), 100 * (Rw / Fw - 1)), end="")
    print()
    if a.case and a.surface:
        print("the water beside the cylinder, %g-%g s: half the range over the run's time folders [m]" % tuple(a.window))
        print("  sector  ring [m]     run    theory  run/theory")
        runs = surface(a.case, a.window, xc, yc)
        for k, (name, ring, _, _) in enumerate(pts):
            ts, zs = runs[(name, ring)]
            ra, ta = 0.5 * np.ptp(zs), 0.5 * np.ptp(np.interp(ts, t, E[:, k]))
            print("  %-6s  %.2f-%.2f   %.4f   %.4f   %.3f" % (name, *ring, ra, ta, ra / ta))
            res["surface_%s_%g" % (name, ring[0])] = ra / ta
    if a.phase and gauges:
        w = 2 * math.pi / a.T

        def phasor(ts, v):  # v ~ Re(c exp(i w t)) over the window
            m = (ts >= a.window[0]) & (ts <= a.window[1])
            c0, c1 = sinusoid(ts[m], v[m], w)
            return complex(c0, -c1)

        wave = phasor(g[:, 0], g[:, 1]) / phasor(t, E[:, len(pts)])
        force = phasor(run[0], run[1]) / phasor(t, F) / (wave / abs(wave))
        print("force against the theory's, %g-%g s, the wave's phase at gauge (%.2f %.2f) taken out (%+.1f deg, height "
              "ratio %.3f): in phase %.3f, 90 degrees ahead %+.3f (%+.1f deg)"
              % (*a.window, gauges[0][0], gauges[0][1] + yc - a.width / 2, math.degrees(np.angle(wave)), abs(wave),
                 force.real, force.imag, math.degrees(np.angle(force))))
        res.update(forceInPhase=force.real, forceQuadrature=force.imag)
    if gauges and a.gauges:
        print("the wave height over H at the run's gauges, per period (run / theory)")
        print("  period [s]  " + "".join("  (%5.2f %5.2f)" % (x, y + yc - a.width / 2) for x, y in gauges))
        for t0, _ in periods(t, F, a.first, a.T):
            if g[-1, 0] < t0 + a.T - 1e-9:
                break
            sr, st = (g[:, 0] >= t0) & (g[:, 0] < t0 + a.T), (t >= t0) & (t < t0 + a.T)
            print("  %5.1f-%5.1f " % (t0, t0 + a.T) + "".join(
                "    %4.2f / %4.2f" % (np.ptp(g[sr, 1 + k]) / a.H, np.ptp(E[st, len(pts) + k]) / a.H)
                for k in range(len(gauges))))
    if probes:
        w, k, _, _ = waves(a.T, a.d)
        e0 = len(pts) + len(gauges)
        depth = [math.cosh(k * z) / math.cosh(k * a.d) for _, _, z in probes]
        if np.median(np.diff(pr[:, 0])) > a.T / 4:
            # sampled at the time folders (postProcess -func facePressure): a sinusoid at the wave's
            # frequency fitted over the window, to the run and to the theory at the same instants
            s = (pr[:, 0] >= a.window[0] - 1e-9) & (pr[:, 0] <= a.window[1] + 1e-9)
            ts = pr[s, 0]
            fit = lambda v: float(np.hypot(*sinusoid(ts, v, w)))
            print("the pressure amplitude over rho g H/2 at the run's probes, a sinusoid fitted over %g-%g s to "
                  "%d samples (run / theory)" % (*a.window, len(ts)))
            for j, p in enumerate(probes):
                ra = fit(pr[s, 1 + j]) / (1000 * 9.81 * a.H / 2)
                ta = fit(np.interp(ts, t, E[:, e0 + j])) * depth[j] / (a.H / 2)
                res["probe%d" % j] = ra / ta
                print("  (%4.2f %4.2f %4.2f)   %5.2f / %5.2f = %.2f" % (*p, ra, ta, ra / ta))
            probes = []
    if probes:
        print("the pressure amplitude over rho g H/2 at the run's probes, per period (run / theory)")
        print("  period [s]  " + "".join(" (%4.2f %4.2f %4.2f)" % p for p in probes))
        for t0, _ in periods(t, F, a.first, a.T):
            if pr[-1, 0] < t0 + a.T - 1e-9:
                break
            sr, st = (pr[:, 0] >= t0) & (pr[:, 0] < t0 + a.T), (t >= t0) & (t < t0 + a.T)
            # linear theory: p' = rho g eta cosh(k z)/cosh(k d), z above the bed
            cells = []
            for j in range(len(probes)):
                ra = 0.5 * np.ptp(pr[sr, 1 + j]) / (1000 * 9.81 * a.H / 2)
                ta = 0.5 * np.ptp(E[st, e0 + j]) * depth[j] / (a.H / 2)
                cells.append("   %5.2f / %5.2f" % (ra, ta))
                res.setdefault("probe%d" % j, []).append(ra / ta)
            print("  %5.1f-%5.1f " % (t0, t0 + a.T) + "".join(cells))
    if a.json:
        with open(a.json, "w") as out:
            json.dump(res, out, indent=1)
    return 0


if __name__ == "__main__":
    sys.exit(main())
