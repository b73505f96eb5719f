"""Linear diffraction by a vertical cylinder of radius a (MacCamy & Fuchs 1954; formulas.md (c)):
the radial factor of the m = 1 mode of the total potential, J1(kr) - J1'(ka)/H1'(ka) H1(kr)."""
from scipy.special import h1vp, hankel1, jv, jvp


def radialMode1(k, a, r):
    return jv(1, k * r) - jvp(1, k * a) / h1vp(1, k * a) * hankel1(1, k * r)
