#!/usr/bin/env python3
"""The vertical breakwater's effect (tutorials/verticalBreakwater3D, paper §5): the mean
zero-up-crossing wave height at each of the ten gauges over a window, with the breakwater and
without it (the same basin, `./Allrun without`), and their ratio: at WG4, before the seaward
face, the partial standing wave of the reflection (ratio 1 + K_R at an antinode); at WG7, in the
lee, the diffraction coefficient. The reflection coefficient offshore (the reflection function
object, Mansard & Funke on three gauges 1.55-2.3 m before the face) with and without, the
latter being what the sponge and the basin reflect. Lara et al.'s data are not public: the
figures are reported, the check is only that both runs give waves at every gauge."""
import argparse
import sys

import numpy as np

import metrics
from records import latest


def heights(case, window):
    f = latest(case, "surfaceElevation", "surfaceElevation.dat")
    d = np.loadtxt(f, comments="#")
    sel = (d[:, 0] >= window[0]) & (d[:, 0] <= window[1])
    out = []
    for i in range(1, d.shape[1]):
        e = d[sel, i] - d[sel, i].mean()
        up = np.where((e[:-1] < 0) & (e[1:] >= 0))[0]
        hs = [np.ptp(e[a:b + 1]) for a, b in zip(up[:-1], up[1:])]
        out.append(float(np.mean(hs)) if hs else float("nan"))
    return np.array(out), d


def reflection(case):
    """(Hi, Hr, K_R) of the last method (Mansard & Funke) in the last row, or None."""
    f = latest(case, "reflection", "reflection.dat")
    if not f:
        return None
    r = np.loadtxt(f, comments="#", ndmin=2)
    return tuple(float(v) for v in r[-1, -3:]) if len(r) else None


def plot(path, hw, ho, dw, do, window, H):
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    fig, (a1, a2) = plt.subplots(1, 2, figsize=(11, 4))
    k = np.arange(1, len(hw) + 1)
    a1.bar(k - 0.2, hw / H, 0.4, label="with the breakwater")
    a1.bar(k + 0.2, ho / H, 0.4, label="without")
    a1.set_xticks(k, ["WG%d" % i for i in k])
    a1.set_ylabel("mean wave height / H (%g-%g s)" % tuple(window))
    a1.legend(fontsize=8)
    a1.grid(alpha=0.3, axis="y")
    for d, style, lab in ((dw, "-", "with"), (do, "--", "without")):
        sel = d[:, 0] >= window[0] - 4
        a2.plot(d[sel, 0], d[sel, 4], "C0" + style, lw=1, label="WG4 " + lab)
        a2.plot(d[sel, 0], d[sel, 7], "C3" + style, lw=1, label="WG7 " + lab)
    a2.axvspan(*window, color="0.9")
    a2.set_xlabel("t [s]")
    a2.set_ylabel("eta [m]")
    a2.legend(fontsize=7, ncol=2)
    a2.grid(alpha=0.3)
    fig.tight_layout()
    fig.savefig(path, dpi=110)


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("with_", metavar="WITH")
    ap.add_argument("without")
    ap.add_argument("--window", type=float, nargs=2, required=True)
    ap.add_argument("--H", type=float, default=0.06)
    ap.add_argument("--json", default=None)
    ap.add_argument("--plot", default=None)
    a = ap.parse_args()
    (hw, dw), (ho, do) = heights(a.with_, a.window), heights(a.without, a.window)
    print("gauge   H with [m]  H without [m]  ratio")
    for k, (x, y) in enumerate(zip(hw, ho)):
        print("WG%-3d %10.4f %13.4f %7.3f" % (k + 1, x, y, x / y))
    ok = bool(np.all(np.isfinite(hw)) and np.all(np.isfinite(ho)))
    figures = dict(reflectionRatioWG4=float(hw[3] / ho[3]), diffractionWG7=float(hw[6] / ho[6]),
                   heightWithoutWG1=float(ho[0] / a.H))
    rw, ro = reflection(a.with_), reflection(a.without)
    for name, r in (("with", rw), ("without", ro)):
        if r:
            print("K_R offshore (Mansard-Funke) %s: %.3f (Hi %.4f m, Hr %.4f m)" % (name, r[2], r[0], r[1]))
    if rw and ro:
        figures.update(reflectionKR=rw[2], reflectionKRWithout=ro[2], incidentHeight=rw[0] / a.H)
    if a.plot:
        plot(a.plot, hw, ho, dw, do, a.window, a.H)
    metrics.save(a.json, ok=ok, **figures)
    return 0 if ok else 1


if __name__ == "__main__":
    sys.exit(main())
