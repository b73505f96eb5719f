#!/usr/bin/env python3
"""What a run cost and how well it held together (issue 8's stability figures), from a case's
log.wcsphSolver and its time folders:

  cost       particles, steps, wall time, ns per particle per step (the solver's end report)
  dt         the smallest and largest stable time step the scheme asked for
  lost       fluid particles removed outside the domain, and the fluid count first and last
  mass       change of the fluid mass between the first and the last time folder
  energy     change of the mechanical energy sum m (|u|^2/2 + g z + e(rho)), e the Tait
             equation's elastic energy per unit mass, in units of M g H (M the fluid mass,
             H the initial height of the fluid), first to last folder
  walls      fluid particles in a wall, the most in any time folder, by the boundary share of
             their kernel support, sum_b V_b W / sum_j V_j W (at a flat wall of two layers: 0.25
             dx/2 inside the fluid, 0.44 in a corner, 0.5 on the wall's surface, 0.74 on its
             first layer, 0.90 one dx inside it): entered the layers (> 0.5) and through a
             wall (> 0.9, past the first layer)

Prints one line per figure; --json FILE writes them as a JSON object for bin/validate's report;
--stable makes it a check of the stability suite (exit 1 on a blow-up, a lost particle or a
wall crossing)."""
import argparse
import glob
import math
import os
import re
import sys

import numpy as np
from scipy.spatial import cKDTree

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import metrics  # noqa: E402
import particles  # noqa: E402


def wendland(r, h, dim):
    q = np.clip(r / h, 0, 2)
    c = 7 / (4 * np.pi * h * h) if dim == 2 else 21 / (16 * np.pi * h ** 3)
    return c * (1 - q / 2) ** 4 * (2 * q + 1)


def fromLog(case):
    """The solver's report; a run resumed after a stop (bin/validate) has its earlier sittings'
    logs as log.wcsphSolver.partN: steps and wall time are summed over all of them."""
    path = os.path.join(case, "log.wcsphSolver")
    if not os.path.exists(path):
        return {}
    parts = sorted(glob.glob(path + ".part*"), key=lambda p: int(re.sub(r".*\.part", "", p)))
    outs = [fromText(open(p, errors="replace").read()) for p in parts + [path]]
    out = dict(outs[-1])
    if len(outs) > 1 and all("steps" in o for o in outs):
        wall = sum(o["wallSeconds"] for o in outs)
        out.update(sittings=len(outs), steps=sum(o["steps"] for o in outs), wallSeconds=round(wall, 3),
                   nsPerParticleStep=round(1e9 * wall / sum(o["steps"] * o["particles"] for o in outs), 1),
                   removed=sum(o["removed"] for o in outs), blowUp=any(o["blowUp"] for o in outs))
        small = min(outs, key=lambda o: o.get("dtSmallest", math.inf))
        if "dtSmallest" in small:
            out.update(dtSmallest=small["dtSmallest"], dtSmallestAt=small["dtSmallestAt"],
                       dtLargest=max(o.get("dtLargest", 0) for o in outs))
    return out


def fromText(text):
    out = {}
    m = re.search(r"End of run: (\d+) steps in \S+ \(([\d.e+]+) s wall\), (\d+) particles", text)
    if m:
        out.update(steps=int(m.group(1)), wallSeconds=float(m.group(2)), particles=int(m.group(3)))
    m = re.search(r"([\d.e+]+) ns per particle per step", text)
    if m:
        out["nsPerParticleStep"] = float(m.group(1))
    m = re.search(r"deltaT from the stability limits: smallest ([\d.e+-]+) s \(at t = ([\d.e+-]+) s\), "
                  r"largest ([\d.e+-]+) s", text)
    if m:
        out.update(dtSmallest=float(m.group(1)), dtSmallestAt=float(m.group(2)), dtLargest=float(m.group(3)))
    m = re.search(r"c0 = ([\d.e+-]+) m/s", text)
    if m:
        out["c0"] = float(m.group(1))
    removed = re.findall(r"Removed (\d+) fluid particles outside the domain", text)
    out["removed"] = sum(int(r) for r in removed)
    out["blowUp"] = "stopped on a blow-up" in text
    out["finished"] = "Finished in" in text and "(stopped by signal)" not in text
    return out


def seconds(w):
    """The progress line's wall: 1h20m24s, 11m21s, 58.3s."""
    m = re.fullmatch(r"(?:(\d+)h)?(?:(\d+)m)?([\d.]+)s", w)
    return 3600 * int(m.group(1) or 0) + 60 * int(m.group(2) or 0) + float(m.group(3))


def wallAt(case, T):
    """Wall seconds at which the first sitting's progress line reached simulated time T (None if
    it did not: a later sitting's wall would not count the earlier ones')."""
    path = os.path.join(case, "log.wcsphSolver")
    first = path + ".part1" if os.path.exists(path + ".part1") else path
    if not os.path.exists(first):
        return None
    for line in open(first, errors="replace"):
        m = re.match(r"Time = ([\d.e+-]+) .* wall (\S+)", line)
        if m and float(m.group(1)) >= T:
            return seconds(m.group(2))
    return None


def energy(d, g, c0, rho0, gamma):
    f = d["type"] == 0
    m, rho = d["mass"][f], d["density"][f].astype(float)
    u, x = d["velocity"][f].astype(float), d["position"][f]
    B = c0 * c0 * rho0 / gamma
    s = rho / rho0
    e = B / rho0 * ((s ** (gamma - 1) - 1) / (gamma - 1) + 1 / s - 1)  # int p/rho^2 drho from rho0
    return float(np.sum(m * (0.5 * np.sum(u * u, axis=1) + g * x[:, 2] + e)))


def inWalls(d):
    """Fluid particles whose kernel support is more than half, and more than 0.9, boundary."""
    dim = int(d["attrs"]["dimension"])
    h = float(d["attrs"]["h"])
    pos = d["position"][:, [0, 2]] if dim == 2 else d["position"]
    vol = d["mass"] / d["density"]
    fluid = np.where(d["type"] == 0)[0]
    wall = d["type"] != 0
    tree = cKDTree(pos)
    pairs = tree.query_ball_point(pos[fluid], 2 * h)
    entered = through = 0
    for i, js in zip(fluid, pairs):
        js = np.asarray(js)
        w = vol[js] * wendland(np.linalg.norm(pos[js] - pos[i], axis=1), h, dim)
        share = w[wall[js]].sum() / w.sum()
        entered += share > 0.5
        through += share > 0.9
    return int(entered), int(through)


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("case")
    ap.add_argument("--g", type=float, default=9.81)
    ap.add_argument("--rho0", type=float, default=1000.0)
    ap.add_argument("--gamma", type=float, default=7.0)
    ap.add_argument("--every", type=int, default=1, help="check walls in every n-th time folder")
    ap.add_argument("--json", default=None)
    ap.add_argument("--stable", action="store_true",
                    help="exit 1 (and record ok false) unless the run finished, lost no particle and none crossed a wall")
    ap.add_argument("--wall-at", type=float, default=None, metavar="T",
                    help="only the wall time at which the first sitting reached simulated time T (wallAtT)")
    a = ap.parse_args()
    if a.wall_at is not None:
        w = wallAt(a.case, a.wall_at)
        print("wallAt%g %s" % (a.wall_at, w))
        metrics.save(a.json, **{"wallAt%g" % a.wall_at: w})
        return 0
    out = fromLog(a.case)
    ts = particles.times(a.case)
    if ts:
        first, last = particles.read(a.case, ts[0]), particles.read(a.case, ts[-1])
        f0, f1 = first["type"] == 0, last["type"] == 0
        M0, M1 = float(first["mass"][f0].sum()), float(last["mass"][f1].sum())
        H = float(np.ptp(first["position"][f0, 2])) + float(first["attrs"]["dx"])
        out.update(fluidFirst=int(f0.sum()), fluidLast=int(f1.sum()), massChange=(M1 - M0) / M0,
                   tFirst=float(ts[0]), tLast=float(ts[-1]))
        if "c0" in out:
            E0 = energy(first, a.g, out["c0"], a.rho0, a.gamma)
            E1 = energy(last, a.g, out["c0"], a.rho0, a.gamma)
            out["energyChange"] = (E1 - E0) / (M0 * a.g * H)
        entered, worst, at = 0, 0, ts[0]
        for t in ts[:: max(1, a.every)] + ([ts[-1]] if (len(ts) - 1) % max(1, a.every) else []):
            e, n = inWalls(particles.read(a.case, t))
            entered = max(entered, e)
            if n > worst:
                worst, at = n, t
        out.update(wallEntries=entered, wallCrossings=worst, wallCrossingsAt=float(at))
    if a.stable:
        out["ok"] = bool(out.get("finished") and not out.get("blowUp") and out.get("removed", 1) == 0
                         and out.get("wallCrossings", 1) == 0)
    for k, v in out.items():
        print("%-20s %s" % (k, v))
    metrics.save(a.json, **out)
    return 0 if out.get("ok", True) else 1


if __name__ == "__main__":
    sys.exit(main())
