"""Reads sphbasin time folders (DESIGN §3) for the regression checks (Debian's python3-h5py)."""
import os

import h5py
import numpy as np


def times(case):
    """Time folder names holding particles.h5, sorted by value."""
    out = []
    for d in os.listdir(case):
        try:
            v = float(d)
        except ValueError:
            continue
        if os.path.exists(os.path.join(case, d, "particles.h5")):
            out.append((v, d))
    return [d for v, d in sorted(out)]


def read(case, time):
    """The datasets of one particle file as numpy arrays, plus the root attributes."""
    with h5py.File(os.path.join(case, time, "particles.h5"), "r") as f:
        data = {k: np.array(f[k]) for k in f.keys()}
        data["attrs"] = {k: f.attrs[k] for k in f.attrs.keys()}
    return data
