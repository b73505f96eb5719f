#!/usr/bin/env python3
"""Compares two particles.h5 files particle by particle (matched by id).

Differences are relative to a scale per field: positions to dx, velocities to the largest
speed, density to the largest density, pressure to the largest |p|. Exits 1 if any field
differs by more than --tol (relative), or if the id sets differ. --exact asks for bitwise
equality of every dataset and attribute in file order (decompose + reconstruct round trip).
"""
import argparse
import sys

import h5py
import numpy as np


def load(path):
    with h5py.File(path, "r") as f:
        data = {k: f[k][()] for k in f.keys()}
        attrs = {k: f.attrs[k] for k in f.attrs.keys()}
    return data, attrs


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("a")
    ap.add_argument("b")
    ap.add_argument("--tol", type=float, default=1e-6)
    ap.add_argument("--exact", action="store_true")
    args = ap.parse_args()
    a, aa = load(args.a)
    b, ba = load(args.b)
    if args.exact:
        bad = [k for k in sorted(set(a) | set(b)) if k not in a or k not in b or a[k].dtype != b[k].dtype
               or a[k].shape != b[k].shape or a[k].tobytes() != b[k].tobytes()]
        def same(x, y):
            x, y = np.asarray(x), np.asarray(y)
            if x.dtype == object or y.dtype == object:  # strings: compare the values
                return x.shape == y.shape and [str(v) for v in x.ravel()] == [str(v) for v in y.ravel()]
            return x.dtype == y.dtype and x.tobytes() == y.tobytes()
        bad += ["attr " + k for k in sorted(set(aa) | set(ba)) if k not in aa or k not in ba or not same(aa[k], ba[k])]
        print("bitwise: %d datasets, %d attributes compared; differing: %s" % (len(a), len(aa), bad or "none"))
        return 1 if bad else 0
    ia, ib = np.argsort(a["id"]), np.argsort(b["id"])
    if not np.array_equal(a["id"][ia], b["id"][ib]):
        print("the id sets differ (%d vs %d particles)" % (len(ia), len(ib)))
        return 1
    dx = float(aa["dx"])
    speed = max(np.abs(a["velocity"]).max(), 1e-12)
    scales = {"position": dx, "velocity": speed, "density": np.abs(a["density"]).max(),
              "pressure": max(np.abs(a["pressure"]).max(), 1e-12), "mass": np.abs(a["mass"]).max()}
    worst = 0.0
    for k, s in scales.items():
        d = np.abs(a[k][ia] - b[k][ib]).max() / s
        worst = max(worst, d)
        print("%-9s max difference %.3e relative (scale %.4g)" % (k, d, s))
    for k in ("type", "group"):
        if not np.array_equal(a[k][ia], b[k][ib]):
            print(k, "differs")
            return 1
    ok = worst <= args.tol
    print("%d particles: worst %.3e, tolerance %.1e: %s" % (len(ia), worst, args.tol, "ok" if ok else "FAIL"))
    return 0 if ok else 1


if __name__ == "__main__":
    sys.exit(main())
