#!/usr/bin/env python3
"""Relax the fluid beside a vertical cylinder in a case's 0/particles.h5 (session 29's experiment,
docs/validation.md): the fluid within BAND of the face and more than 2 dx below the still level is
moved ITER times down the gradient of the kernel sum, dr = -0.5 h^2 sum_j V_j grad W_ij (Fickian
shifting; capped at 0.02 dx a move; every other particle fixed; V_j = dx^3), then given the
hydrostatic (Tait) density of its new height. A stand-in for a relaxed start in setupCase.

  relaxFluidNearCylinder.py CASE --centre 6.6 2.5 --radius 0.23 --depth 0.5 [--band 0.4] [--iter 300]
"""
import argparse

import h5py
import numpy as np
from scipy.spatial import cKDTree

ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
ap.add_argument("case")
ap.add_argument("--centre", type=float, nargs=2, required=True, help="the axis' x y [m]")
ap.add_argument("--radius", type=float, required=True, help="[m]")
ap.add_argument("--depth", type=float, required=True, help="still water level [m]")
ap.add_argument("--band", type=float, default=0.4, help="how far from the face the fluid moves [m]")
ap.add_argument("--iter", type=int, default=300)
a = ap.parse_args()

f = h5py.File(a.case + "/0/particles.h5", "r+")
if int(f.attrs["dimension"]) != 3:
    raise SystemExit("relaxFluidNearCylinder.py: a 3D case only")
dx, h = float(f.attrs["dx"]), float(f.attrs["h"])
x, ty, rho = f["position"][:], f["type"][:], f["density"][:]
fluid = ty == 0
r = np.hypot(x[:, 0] - a.centre[0], x[:, 1] - a.centre[1]) - a.radius
mov = np.where(fluid & (r < a.band) & (x[:, 2] < a.depth - 2 * dx))[0]
# rho0 and B from the fluid's own hydrostatic density (formulas.md (e)): p = rho0 g (depth - z).
rho0, g = 1000.0, 9.81
deep = fluid & (x[:, 2] < 0.5 * a.depth)
B = np.median(rho0 * g * (a.depth - x[deep, 2]) / ((rho[deep] / rho0) ** 7 - 1))
ad, V = 21 / (16 * np.pi * h**3), dx**3  # Wendland C2 in 3D
print("moving %d fluid particles; h = %g m, B = %.4g Pa" % (len(mov), h, B))
for it in range(a.iter):
    tree, grad = cKDTree(x), np.zeros((len(mov), 3))
    for k, nb in enumerate(tree.query_ball_point(x[mov], 2 * h)):
        d = x[mov[k]] - x[nb]
        q = np.linalg.norm(d, axis=1)
        m = q > 1e-12
        dW = ad * (-5 * (q[m] / h) * (1 - q[m] / (2 * h)) ** 3) / h
        grad[k] = (V * dW[:, None] * d[m] / q[m][:, None]).sum(0)
    step = -0.5 * h * h * grad
    n = np.linalg.norm(step, axis=1)
    step *= np.minimum(1, 0.02 * dx / np.maximum(n, 1e-30))[:, None]
    x[mov] += step
    x[mov, 2] = np.clip(x[mov, 2], 0.5 * dx, a.depth - 0.5 * dx)
    if it % 100 == 0 or it == a.iter - 1:
        print("  iteration %d: mean |sum V grad W| h = %.5f" % (it, np.linalg.norm(grad, axis=1).mean() * h))
rho[mov] = rho0 * (1 + rho0 * g * (a.depth - x[mov, 2]) / B) ** (1 / 7)
f["position"][...] = x
f["density"][...] = rho
p = f["pressure"][:]
p[mov] = B * ((rho[mov] / rho0) ** 7 - 1)
f["pressure"][...] = p
f.close()
