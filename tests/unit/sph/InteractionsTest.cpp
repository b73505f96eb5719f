// Pair loop cross-check in the manner of SWIFT (DESIGN §9): a slow, obvious, serial O(N^2)
// double-precision evaluation of Eq. 10-15 and the documented viscosity and density-diffusion
// terms, with the CSPM correction (Eq. 4) and the SPS stress (Eq. 8-9, Eq. 12's tau term), compared with
// Scheme::evaluateForces (sorted cells, staged SIMD loop, OpenMP) for every built combination. Plus momentum
// conservation, thread-count independence and errors.
#include <gtest/gtest.h>
#include <omp.h>

#include <algorithm>
#include <array>
#include <bit>
#include <cmath>
#include <map>
#include <numbers>
#include <random>
#include <set>
#include <string>
#include <tuple>
#include <vector>

#include "SchemeTestUtils.hpp"
#include "core/Error.hpp"
#include "sph/BuiltSchemes.hpp"
#include "sph/Scheme.hpp"
#include "sph/densityDiffusion/Antuono.hpp"

using namespace sph;
using sph::test::ScopedThreads;

namespace {

constexpr double pi = std::numbers::pi;
using V3 = std::array<double, 3>;

V3 sub(const V3& a, const V3& b) { return {a[0] - b[0], a[1] - b[1], a[2] - b[2]}; }
double dot(const V3& a, const V3& b) { return a[0] * b[0] + a[1] * b[1] + a[2] * b[2]; }
double norm(const V3& a) { return std::sqrt(dot(a, a)); }

// Reference kernel, formulas.md (f): W(r) and dW/dr.
struct RefKernel {
  KernelType type;
  int dim;
  double h;
  double alpha() const {
    if (type == KernelType::WendlandC2) return dim == 2 ? 7 / (4 * pi * h * h) : 21 / (16 * pi * h * h * h);
    return dim == 2 ? 10 / (7 * pi * h * h) : 1 / (pi * h * h * h);
  }
  double W(double r) const {
    const double q = r / h;
    if (q >= 2) return 0;
    if (type == KernelType::WendlandC2) return alpha() * std::pow(1 - q / 2, 4) * (2 * q + 1);
    return alpha() * (q < 1 ? 1 - 1.5 * q * q + 0.75 * q * q * q : 0.25 * std::pow(2 - q, 3));
  }
  double dWdr(double r) const {
    const double q = r / h;
    if (q >= 2) return 0;
    if (type == KernelType::WendlandC2) return alpha() * -5 * q * std::pow(1 - q / 2, 3) / h;
    return alpha() * (q < 1 ? -3 * q + 2.25 * q * q : -0.75 * std::pow(2 - q, 2)) / h;
  }
  // grad_i W_ij for r_ij = r_i - r_j (zero at r = 0).
  V3 grad(const V3& rij) const {
    const double r = norm(rij);
    if (r == 0) return {0, 0, 0};
    const double f = dWdr(r) / r;
    return {f * rij[0], f * rij[1], f * rij[2]};
  }
};

// Small problems run on one thread: their OpenMP fork-joins would dominate (on a loaded machine
// each can wait a time slice). The threaded path is tied to this one bitwise by InteractionsThreads.

struct Combo {
  int dim;
  KernelType kernel;
  ViscosityType visc;
  DensityDiffusionType diff;
  BoundaryType bnd;
  PairPrecision prec;
  KernelCorrectionType corr = KernelCorrectionType::none;
  TurbulenceType turb = TurbulenceType::none;
  bool wallMean = true;  // symmetricCSPM's fluid-boundary pairs
  bool region = false;   // the correction only in the block's left half (x < 0.065 / 0.035)
};

SchemeSettings settingsFor(const Combo& c) {
  SchemeSettings s;
  s.dimension = c.dim;
  s.dx = 0.01;
  s.hCoef = 1.3;
  s.kernel = c.kernel;
  s.c0 = 20;
  s.gravity = {0, c.dim == 3 ? 0.7 : 0.0, -9.81};  // a y component in 3D tests g . r fully
  // Large coefficients, so that every term is well above the comparison tolerance.
  s.nu0 = 0.01;
  s.viscosity = c.visc;
  s.alpha = 0.3;
  s.densityDiffusion = c.diff;
  s.delta = 0.5;
  s.boundary = c.bnd;
  s.beta = 0.7;
  s.precision = c.prec;
  s.kernelCorrection = c.corr;
  s.turbulence = c.turb;
  s.cspmWallMean = c.wallMean;
  if (c.region) {  // the left half of perturbedBlock's fluid; the paddle's side (x < 0) inside
    s.cspmRegion = true;
    s.cspmRegionMin = {-1, -1, -1};
    s.cspmRegionMax = {c.dim == 2 ? 0.065 : 0.035, 1, 1};
  }
  s.smagorinskyCs = 2;  // large, so that the SPS stress is well above the tolerance
  s.spsCI = 0.5;
  return s;
}

// Perturbed lattice of fluid over a few wall layers (type 1) and beside a moving paddle (type 2).
ParticleStore perturbedBlock(int dim, double dx, unsigned seed) {
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> u(-1, 1);
  ParticleStore ps;
  std::uint64_t id = 100;
  const int nx = dim == 2 ? 14 : 8, ny = dim == 2 ? 1 : 6, nz = dim == 2 ? 10 : 6, layers = 4;
  const double mass2 = 1000 * dx * dx, mass3 = mass2 * dx;
  const double m0 = dim == 2 ? mass2 : mass3;
  auto jitter = [&](double a) { return a * dx * u(rng); };
  for (int k = 0; k < nz; ++k)
    for (int j = 0; j < ny; ++j)
      for (int i = 0; i < nx; ++i) {
        const double x = i * dx + jitter(0.2), y = dim == 3 ? j * dx + jitter(0.2) : 0,
                     z = k * dx + jitter(0.2);
        ps.push_back(x, y, z, real(0.5 * u(rng)), real(dim == 3 ? 0.5 * u(rng) : 0), real(0.5 * u(rng)),
                     real(1000 * (1 + 0.01 * u(rng))), 0, real(m0 * (1 + 0.1 * u(rng))), id++,
                     ParticleType::fluid, 0);
      }
  // Bottom wall: layers below z = 0, wider than the fluid (lattice, at rest, rho >= rho0).
  for (int l = 1; l <= layers; ++l)
    for (int j = dim == 3 ? -layers : 0; j < (dim == 3 ? ny + layers : 1); ++j)
      for (int i = -layers; i < nx + 2; ++i)
        ps.push_back(i * dx, dim == 3 ? j * dx : 0, -l * dx, 0, 0, 0, real(1000 * (1 + 0.005 * (u(rng) + 1))),
                     0, real(m0), id++, ParticleType::wall, 1);
  // Paddle at the left (x < 0), moving.
  for (int l = 1; l <= layers; ++l)
    for (int j = 0; j < ny; ++j)
      for (int k = 0; k < nz; ++k)
        ps.push_back(-l * dx, dim == 3 ? j * dx : 0, k * dx, real(0.3), 0, real(-0.1),
                     real(1000 * (1 + 0.003 * l)), 0, real(m0), id++, ParticleType::paddle, 2);
  // A wall particle with no fluid in reach (modified DBC falls back to the EOS).
  ps.push_back(nx * dx + 0.1, 0, -0.1, 0, 0, 0, 1002, 0, real(m0), id++, ParticleType::wall, 1);
  // Ghost-node walls: each boundary particle's vector to its wall's surface (the bed's at
  // z = -dx/2, the paddle's at x = -dx/2; the lone particle's mirror has no fluid either).
  // The first bed column's particles have none (they keep DBC's continuity).
  std::vector<real>*wx = &ps.addField("toWallX"), *wz = &ps.addField("toWallZ");
  ps.addField("toWallY");
  for (std::size_t i = 0; i < ps.size(); ++i) {
    if (ps.type[i] == std::uint8_t(ParticleType::wall) && ps.x[i] > -layers * dx + 0.5 * dx)
      (*wz)[i] = real(-ps.z[i] - 0.5 * dx);
    if (ps.type[i] == std::uint8_t(ParticleType::paddle)) (*wx)[i] = real(-ps.x[i] - 0.5 * dx);
  }
  (*wz)[ps.size() - 1] = real(0.02);
  return ps;
}

struct RefResult {
  std::map<std::uint64_t, V3> a;
  std::map<std::uint64_t, double> drho, p;
  std::map<std::uint64_t, double> rho;  // ghost-node walls: the boundary density set
  // Magnitude scales: sum of |terms| (the comparison is relative to them). A pressure's scale is
  // B (rho/rho0)^gamma + B, the size of what Eq. 10 subtracts (its round-off does not vanish at p = 0).
  std::map<std::uint64_t, double> aMag, drhoMag, pMag;
  std::map<std::uint64_t, double> nuT;  // SPS, fluid
  double maxAccel2 = 0, maxMu = 0;
  std::uint64_t fallbacks = 0;  // CSPM
};

using M3 = std::array<std::array<double, 3>, 3>;
V3 mul(const M3& m, const V3& v) { return {dot(m[0], v), dot(m[1], v), dot(m[2], v)}; }

// Eq. 4's L^{-1} over the dim x dim block (2D: x, z), or I where CSPM falls back: det <= minDet
// or |L|_F |L^-1|_F > maxCond.
M3 cspmInverse(const M3& L, int dim, double minDet, double maxCond, bool& fellBack) {
  M3 inv{};
  for (int d = 0; d < 3; ++d) inv[d][d] = 1;
  double det, nL = 0, nI = 0;
  M3 a{};
  if (dim == 2) {
    det = L[0][0] * L[2][2] - L[0][2] * L[2][0];
    a[0][0] = L[2][2], a[0][2] = -L[0][2], a[2][0] = -L[2][0], a[2][2] = L[0][0];
    a[1][1] = det;  // (y stays 1)
  } else {
    det = L[0][0] * (L[1][1] * L[2][2] - L[1][2] * L[2][1]) -
          L[0][1] * (L[1][0] * L[2][2] - L[1][2] * L[2][0]) +
          L[0][2] * (L[1][0] * L[2][1] - L[1][1] * L[2][0]);
    for (int r = 0; r < 3; ++r)
      for (int c = 0; c < 3; ++c) {
        const int r1 = (c + 1) % 3, r2 = (c + 2) % 3, c1 = (r + 1) % 3, c2 = (r + 2) % 3;
        a[r][c] = L[r1][c1] * L[r2][c2] - L[r1][c2] * L[r2][c1];  // adjugate
      }
  }
  for (int r = 0; r < 3; ++r)
    for (int c = 0; c < 3; ++c)
      if (dim == 3 || (r != 1 && c != 1)) {
        nL += L[r][c] * L[r][c];
        nI += a[r][c] * a[r][c];
      }
  fellBack = !(det > minDet && std::sqrt(nL * nI) <= maxCond * det);
  if (!fellBack)
    for (int r = 0; r < 3; ++r)
      for (int c = 0; c < 3; ++c)
        inv[r][c] = (dim == 2 && (r == 1 || c == 1)) ? (r == c ? 1 : 0) : a[r][c] / det;
  return inv;
}

// The slow, obvious twin: Eq. 10-15, the viscosity and diffusion headers' formulas.
RefResult reference(const ParticleStore& ps, const SchemeSettings& s) {
  const std::size_t n = ps.size();
  const double h = s.h(), rho0 = s.rho0, gam = s.gamma, B = s.c0 * s.c0 * rho0 / gam, eta2 = 0.01 * h * h;
  const V3 g = {s.gravity[0], s.dimension == 3 ? s.gravity[1] : 0.0, s.gravity[2]};
  const RefKernel K{s.kernel, s.dimension, h};
  std::vector<V3> r(n), v(n);
  std::vector<double> rho(n), m(n), p(n), Vol(n), pScale(n);
  std::vector<bool> fluid(n);
  std::vector<V3> toWall(n, V3{0, 0, 0});
  for (std::size_t i = 0; i < n; ++i) {
    r[i] = {ps.x[i], ps.y[i], ps.z[i]};
    v[i] = {ps.vx[i], ps.vy[i], ps.vz[i]};
    rho[i] = ps.rho[i];
    m[i] = ps.mass[i];
    fluid[i] = ps.type[i] == 0;
    if (s.boundary == BoundaryType::ghostNodeDBC)
      toWall[i] = {ps.field("toWallX")[i], ps.field("toWallY")[i], ps.field("toWallZ")[i]};
    p[i] = B * (std::pow(rho[i] / rho0, gam) - 1);  // Eq. 10
    pScale[i] = B * (std::pow(rho[i] / rho0, gam) + 1);
    Vol[i] = m[i] / rho[i];
  }
  RefResult out;
  auto mu = [&](std::size_t i, std::size_t j) {
    const V3 rij = sub(r[i], r[j]);
    const double r2 = dot(rij, rij);
    if (r2 >= 4 * h * h) return 0.0;
    return std::abs(dot(sub(v[i], v[j]), rij)) / (r2 + eta2);
  };
  // Boundary particles: continuity from fluid (Eq. 11), modified DBC pressure (Eq. 13-15); the
  // density from the pressure with densityFromPressure, and for a moving paddle's particles and
  // the walls with a moving paddle or structure particle within 2h.
  std::vector<double> pb = p;
  const auto wall = std::uint8_t(ParticleType::wall), paddle = std::uint8_t(ParticleType::paddle);
  for (std::size_t k = 0; k < n; ++k) {
    if (fluid[k]) continue;
    double dr = 0, drMag = 0, num = 0, numMag = 0, den = 0;
    bool swept = ps.type[k] == paddle && dot(v[k], v[k]) > 0;
    for (std::size_t j = 0; j < n; ++j) {
      const V3 rkj = sub(r[k], r[j]);
      if (!fluid[j]) {
        if (ps.type[k] == wall && ps.type[j] != wall && dot(v[j], v[j]) > 0 && dot(rkj, rkj) < 4 * h * h)
          swept = true;
        continue;
      }
      const double t = Vol[j] * dot(sub(v[k], v[j]), K.grad(rkj));
      dr += t;
      drMag += std::abs(t);
      const double w = Vol[j] * K.W(norm(rkj));
      const double pj = p[j] + rho[j] * dot(g, rkj);  // Eq. 15
      num += pj * w;
      numMag += (pScale[j] + std::abs(rho[j] * dot(g, rkj))) * w;
      den += w;
      out.maxMu = std::max(out.maxMu, mu(k, j));
    }
    const std::uint64_t id = ps.id[k];
    out.drho[id] = rho[k] * dr;
    out.drhoMag[id] = rho[k] * drMag;
    out.a[id] = {0, 0, 0};
    out.aMag[id] = 0;
    if (s.boundary == BoundaryType::modifiedDBC && den > 0) {
      pb[k] = s.beta * num / den + (1 - s.beta) * p[k];  // Eq. 13, 14
      pScale[k] = s.beta * numMag / den + (1 - s.beta) * pScale[k];
    }
    out.pMag[id] = pScale[k];
    out.p[id] = pb[k];
    if (s.boundary == BoundaryType::modifiedDBC && (s.wallDensityFromPressure || swept)) {
      // The wall's density follows its pressure (Tait inverted, not below rho0).
      rho[k] = std::max(rho0, rho0 * std::pow(1 + std::max(pb[k], 0.0) / B, 1 / gam));
      Vol[k] = m[k] / rho[k];
    }
    if (s.boundary == BoundaryType::ghostNodeDBC && norm(toWall[k]) > 0) {
      // Ghost node (English et al. 2022): a linear fit rho_g + grad rho . (r_j - g) to the fluid
      // around the mirror g, weighted by V_j W and V_j grad W, extrapolated back to r_k.
      const int N = s.dimension + 1;
      const int ax[3] = {0, s.dimension == 3 ? 1 : 2, 2};
      const V3 gk = {r[k][0] + 2 * toWall[k][0], r[k][1] + 2 * toWall[k][1], r[k][2] + 2 * toWall[k][2]};
      double A[4][4] = {}, b[4] = {};
      for (std::size_t j = 0; j < n; ++j) {
        const V3 d = sub(gk, r[j]);
        if (!fluid[j] || dot(d, d) >= 4 * h * h) continue;
        const V3 gW = K.grad(d);
        double w[4] = {K.W(norm(d))}, e[4] = {1};
        for (int c = 0; c < s.dimension; ++c)
          w[c + 1] = gW[std::size_t(ax[c])], e[c + 1] = d[std::size_t(ax[c])];
        for (int p = 0; p < N; ++p) {
          for (int q = 0; q < N; ++q) A[p][q] += Vol[j] * w[p] * e[q];
          b[p] += m[j] * w[p];
        }
      }
      double rk = rho0;
      if (A[0][0] > 0) {
        rk = b[0] / A[0][0];  // Shepard where the fit is singular
        // Gaussian elimination with partial pivoting: det and x = (rho_g, -grad rho).
        double M[4][5], det = 1, x[4] = {};
        for (int p = 0; p < N; ++p) {
          for (int q = 0; q < N; ++q) M[p][q] = A[p][q];
          M[p][N] = b[p];
        }
        for (int c = 0; c < N; ++c) {
          int piv = c;
          for (int p = c + 1; p < N; ++p)
            if (std::abs(M[p][c]) > std::abs(M[piv][c])) piv = p;
          if (piv != c) {
            for (int q = 0; q <= N; ++q) std::swap(M[c][q], M[piv][q]);
            det = -det;
          }
          det *= M[c][c];
          if (M[c][c] == 0) break;
          for (int p = c + 1; p < N; ++p) {
            const double f = M[p][c] / M[c][c];
            for (int q = c; q <= N; ++q) M[p][q] -= f * M[c][q];
          }
        }
        if (std::abs(det) >= s.ghostMinDeterminant) {
          for (int p = N - 1; p >= 0; --p) {
            x[p] = M[p][N];
            for (int q = p + 1; q < N; ++q) x[p] -= M[p][q] * x[q];
            x[p] /= M[p][p];
          }
          rk = x[0];
          for (int c = 0; c < s.dimension; ++c) rk += x[c + 1] * 2 * toWall[k][std::size_t(ax[c])];
        }
      }
      rho[k] = std::max(rho0, rk);  // a wall never pulls
      Vol[k] = m[k] / rho[k];
      pb[k] = B * (std::pow(rho[k] / rho0, gam) - 1);
      pScale[k] = B * (std::pow(rho[k] / rho0, gam) + 1);
      out.p[id] = pb[k];
      out.pMag[id] = pScale[k];
      out.drho[id] = 0;
      out.rho[id] = rho[k];
    }
  }
  // CSPM (Eq. 4) and SPS (Eq. 8-9) per fluid particle, over all neighbours in the support.
  const bool symCorr = s.kernelCorrection == KernelCorrectionType::symmetricCSPM;
  const bool cspm = s.kernelCorrection == KernelCorrectionType::CSPM || symCorr,
             sps = s.turbulence == TurbulenceType::SPS;
  std::vector<M3> Linv(n), tau(n);  // L^{-1}; tau/rho^2
  for (std::size_t i = 0; i < n; ++i) {
    Linv[i] = M3{};
    tau[i] = M3{};
    for (int d = 0; d < 3; ++d) Linv[i][d][d] = 1;
    if (!fluid[i]) continue;
    M3 L{}, G{};
    double lv = 1e300;
    if (cspm) {
      for (std::size_t j = 0; j < n; ++j) {
        const V3 gW = K.grad(sub(r[i], r[j])), rji = sub(r[j], r[i]);
        for (int c = 0; c < 3; ++c)
          for (int d = 0; d < 3; ++d) L[c][d] += Vol[j] * rji[c] * gW[d];
      }
      const auto &lo = s.cspmRegionMin, &hi = s.cspmRegionMax;
      bool inside = true;
      for (int c = 0; c < 3; ++c)
        if (c != 1 || s.dimension == 3) inside = inside && r[i][c] >= lo[c] && r[i][c] <= hi[c];
      if (inside || !s.cspmRegion) {
        bool fb = false;
        Linv[i] = cspmInverse(L, s.dimension, s.cspmMinDeterminant, s.cspmMaxCondition, fb);
        out.fallbacks += fb;
      }
    }
    if (!sps) continue;
    for (std::size_t j = 0; j < n; ++j) {
      const V3 rij = sub(r[i], r[j]);
      if (j == i || dot(rij, rij) >= 4 * h * h) continue;
      const V3 gW = mul(Linv[i], K.grad(rij)), uji = sub(v[j], v[i]);  // L_i^{-1} alone here
      for (int c = 0; c < 3; ++c)
        for (int d = 0; d < 3; ++d) G[c][d] += Vol[j] * uji[c] * gW[d];  // du_c/dx_d
      if (!fluid[j]) lv = std::min(lv, norm(rij));
    }
    M3 S{};
    double s2 = 0;
    for (int c = 0; c < 3; ++c)
      for (int d = 0; d < 3; ++d) {
        S[c][d] = 0.5 * (G[c][d] + G[d][c]);
        s2 += S[c][d] * S[c][d];
      }
    const double absS = std::sqrt(2 * s2), l = std::min(s.smagorinskyCs * s.dx, s.vonKarman * lv);
    const double nuT = l * l * absS, k = s.spsCI * s.dx * s.dx * absS * absS;  // Eq. 9; Yoshizawa k
    for (int c = 0; c < 3; ++c)
      for (int d = 0; d < 3; ++d)
        if (s.dimension == 3 || (c != 1 && d != 1))
          tau[i][c][d] = (2 * nuT * S[c][d] - (c == d ? 2.0 / 3.0 * k : 0.0)) / rho[i];  // Eq. 8 / rho
    out.nuT[ps.id[i]] = nuT;
  }
  // Antuono: <grad rho>^L_i = L_i^{-1} sum_j (rho_j - rho_i) grad_i W_ij V_j, fluid neighbours.
  const bool antuono = s.densityDiffusion == DensityDiffusionType::Antuono;
  std::vector<V3> gradRho(n, V3{0, 0, 0});
  for (std::size_t i = 0; i < n && antuono; ++i) {
    if (!fluid[i]) continue;
    M3 L{};
    V3 sum{0, 0, 0};
    for (std::size_t j = 0; j < n; ++j) {
      if (!fluid[j]) continue;
      const V3 gW = K.grad(sub(r[i], r[j])), rji = sub(r[j], r[i]);
      for (int c = 0; c < 3; ++c) {
        sum[c] += (rho[j] - rho[i]) * gW[c] * Vol[j];
        for (int d = 0; d < 3; ++d) L[c][d] += Vol[j] * rji[c] * gW[d];
      }
    }
    bool fb = false;
    gradRho[i] = mul(
        cspmInverse(L, s.dimension, Antuono<double>::minDeterminant, Antuono<double>::maxCondition, fb), sum);
  }
  // Fluid particles: Eq. 11, Eq. 12 with the chosen viscosity, density diffusion.
  for (std::size_t i = 0; i < n; ++i) {
    if (!fluid[i]) continue;
    V3 a = g;
    double aMag = norm(g), dr = 0, drMag = 0, dd = 0, ddMag = 0;
    const double ci2 = gam * (B + p[i]) / rho[i];  // dp/drho, Fourtakas
    for (std::size_t j = 0; j < n; ++j) {
      if (j == i) continue;
      const V3 rij = sub(r[i], r[j]), uij = sub(v[i], v[j]), gW0 = K.grad(rij);
      M3 Lij = Linv[i];  // CSPM: grad~_i W_ij (Eq. 4); symmetricCSPM: the pair's mean; else I
      if (symCorr && (fluid[j] || s.cspmWallMean))
        for (int c = 0; c < 3; ++c)
          for (int d = 0; d < 3; ++d) Lij[c][d] = 0.5 * (Linv[i][c][d] + Linv[j][c][d]);
      const V3 gW = mul(Lij, gW0);
      const double r2 = dot(rij, rij);
      if (r2 >= 4 * h * h) continue;
      const double t = Vol[j] * dot(uij, s.cspmContinuity ? gW : gW0);  // Eq. 11 (plain unless asked)
      dr += t;
      drMag += std::abs(t);
      V3 term{0, 0, 0};
      const double Pij = pb[i] / (rho[i] * rho[i]) + pb[j] / (rho[j] * rho[j]);
      for (int d = 0; d < 3; ++d) term[d] -= m[j] * Pij * gW[d];  // Eq. 12, pressure
      for (int c = 0; c < 3; ++c)
        for (int d = 0; d < 3; ++d) term[c] += m[j] * (tau[i][c][d] + tau[j][c][d]) * gW[d];  // Eq. 12, tau
      aMag += m[j] * (pScale[i] / (rho[i] * rho[i]) + pScale[j] / (rho[j] * rho[j])) * norm(gW);
      if (s.viscosity == ViscosityType::laminar) {
        // Eq. 12, Lo & Shao: 4 nu0 m_j (r_ij . grad_i W_ij) u_ij / ((rho_i + rho_j)(r^2 + psi^2)).
        const double c = 4 * s.nu0 * m[j] * dot(rij, gW) / ((rho[i] + rho[j]) * (r2 + eta2));
        for (int d = 0; d < 3; ++d) term[d] += c * uij[d];
      } else {
        // Monaghan: Pi_ij = -alpha c0 h mu_ij / rho_bar for u_ij . r_ij < 0; a_i -= m_j Pi_ij grad_i W_ij.
        const double ur = dot(uij, rij);
        const double Pi = ur < 0 ? -s.alpha * s.c0 * h * (ur / (r2 + eta2)) / (0.5 * (rho[i] + rho[j])) : 0;
        for (int d = 0; d < 3; ++d) term[d] -= m[j] * Pi * gW[d];
      }
      for (int d = 0; d < 3; ++d) a[d] += term[d];
      aMag += norm(term);  // viscosity included
      if (s.densityDiffusion != DensityDiffusionType::none && fluid[j]) {
        // Molteni-Colagrossi: 2 delta h c0 (rho_j - rho_i) (r_ji . grad_i W_ij) V_j / (r^2 + eta^2);
        // Fourtakas: rho_j - rho_i - rho^H_ji, rho^H_ji = rho0 g . (r_j - r_i) / c_i^2.
        double drho = rho[j] - rho[i];
        if (s.densityDiffusion == DensityDiffusionType::Fourtakas)
          drho -= rho0 * dot(g, sub(r[j], r[i])) / ci2;
        // Antuono: rho_j - rho_i - 1/2 (<grad rho>_i + <grad rho>_j) . (r_j - r_i).
        if (antuono)
          for (int d = 0; d < 3; ++d) drho -= 0.5 * (gradRho[i][d] + gradRho[j][d]) * (r[j][d] - r[i][d]);
        const double td = 2 * s.delta * h * s.c0 * drho * dot(sub(r[j], r[i]), gW0) * Vol[j] / (r2 + eta2);
        dd += td;
        ddMag += std::abs(td);
      }
      out.maxMu = std::max(out.maxMu, mu(i, j));
    }
    const std::uint64_t id = ps.id[i];
    out.a[id] = a;
    out.aMag[id] = aMag;
    out.drho[id] = rho[i] * dr + dd;
    out.drhoMag[id] = rho[i] * drMag + ddMag;
    out.p[id] = p[i];
    out.pMag[id] = pScale[i];
    out.maxAccel2 = std::max(out.maxAccel2, dot(a, a));
  }
  return out;
}

std::string comboName(const Combo& c) {
  SchemeSettings s = settingsFor(c);
  s.kernelCorrection = c.corr;
  s.turbulence = c.turb;
  std::string n = s.combinationName() + ' ' + toName(c.bnd);
  std::replace(n.begin(), n.end(), ' ', '_');
  if (!c.wallMean) n += "_wallOwn";
  if (c.region) n += "_region";
  return n;
}

using ComboTuple =
    std::tuple<int, KernelType, ViscosityType, DensityDiffusionType, BoundaryType, PairPrecision>;
Combo toCombo(const ComboTuple& t) {
  return {std::get<0>(t), std::get<1>(t), std::get<2>(t), std::get<3>(t), std::get<4>(t), std::get<5>(t)};
}

class InteractionsCrossCheck : public ::testing::TestWithParam<ComboTuple> {};

// The built CSPM / SPS combinations (BuiltSchemes.cpp), with both boundary treatments.
std::vector<Combo> modelCombos() {
  std::vector<Combo> v;
  for (int dim : {2, 3})
    for (auto visc : {ViscosityType::laminar, ViscosityType::artificial})
      for (auto diff :
           {DensityDiffusionType::none, DensityDiffusionType::Fourtakas, DensityDiffusionType::Antuono})
        for (auto bnd : {BoundaryType::modifiedDBC, BoundaryType::DBC, BoundaryType::ghostNodeDBC})
          for (auto prec : {PairPrecision::double_, PairPrecision::single})
            for (auto [corr, turb] : {std::pair{KernelCorrectionType::CSPM, TurbulenceType::none},
                                      std::pair{KernelCorrectionType::none, TurbulenceType::SPS},
                                      std::pair{KernelCorrectionType::CSPM, TurbulenceType::SPS}}) {
              if (turb == TurbulenceType::SPS && corr == KernelCorrectionType::CSPM &&
                  visc != ViscosityType::laminar)
                continue;
              if (diff == DensityDiffusionType::Antuono && visc != ViscosityType::laminar) continue;
              v.push_back({dim, KernelType::WendlandC2, visc, diff, bnd, prec, corr, turb});
              // symmetricCSPM: with Fourtakas diffusion; with SPS, laminar viscosity only.
              if (corr == KernelCorrectionType::CSPM && diff == DensityDiffusionType::Fourtakas)
                for (bool wallMean : {true, false})
                  v.push_back({dim, KernelType::WendlandC2, visc, diff, bnd, prec,
                               KernelCorrectionType::symmetricCSPM, turb, wallMean});
            }
  // The correction confined to a region (CSPM's `region`), a few combinations.
  for (int dim : {2, 3})
    for (auto prec : {PairPrecision::double_, PairPrecision::single})
      for (auto [corr, turb] : {std::pair{KernelCorrectionType::CSPM, TurbulenceType::none},
                                std::pair{KernelCorrectionType::CSPM, TurbulenceType::SPS},
                                std::pair{KernelCorrectionType::symmetricCSPM, TurbulenceType::none}})
        v.push_back({dim, KernelType::WendlandC2, ViscosityType::laminar, DensityDiffusionType::Fourtakas,
                     BoundaryType::modifiedDBC, prec, corr, turb, true, true});
  return v;
}

class ModelsCrossCheck : public ::testing::TestWithParam<Combo> {};

}  // namespace

// Relative tolerance against the sum of |terms| of each result: 1e-10 in double (round-off of
// ~100 terms, the 4-Newton-step square root), 1e-4 in single (float pair terms).
static void crossCheck(const Combo& c) {
  const ScopedThreads oneThread(1);
  SchemeSettings s = settingsFor(c);
  s.wallDensityFromPressure = c.dim == 3;  // both settings of the modified DBC are checked
  ParticleStore ps = perturbedBlock(c.dim, s.dx, 42u + unsigned(c.dim));
  const RefResult ref = reference(ps, s);  // before the scheme re-sorts the store
  const double tol = c.prec == PairPrecision::double_ ? 1e-10 : 1e-4;

  auto scheme = Scheme::create(s);
  const ForceStats st = scheme->evaluateForces(ps);
  const Rates& rt = scheme->rates();
  ASSERT_EQ(rt.ax.size(), ps.size());
  ASSERT_EQ(ref.a.size(), ps.size());
  int checked = 0;
  for (std::size_t i = 0; i < ps.size(); ++i) {
    const std::uint64_t id = ps.id[i];
    const V3 a = {rt.ax[i], rt.ay[i], rt.az[i]};
    const V3& ra = ref.a.at(id);
    EXPECT_LE(norm(sub(a, ra)), tol * ref.aMag.at(id)) << "a of id " << id << " type " << int(ps.type[i]);
    EXPECT_LE(std::abs(rt.drho[i] - ref.drho.at(id)), tol * ref.drhoMag.at(id) + 1e-300)
        << "drho of id " << id << " type " << int(ps.type[i]) << ": " << rt.drho[i] << " vs "
        << ref.drho.at(id);
    EXPECT_LE(std::abs(ps.p[i] - ref.p.at(id)), tol * ref.pMag.at(id) + 1e-300)
        << "p of id " << id << " type " << int(ps.type[i]);
    if (c.dim == 2) {
      EXPECT_EQ(rt.ay[i], 0.0);
    }
    if (ref.rho.count(id)) {
      EXPECT_LE(std::abs(ps.rho[i] - ref.rho.at(id)), tol * ref.rho.at(id))
          << "ghost-node density of id " << id;
    }
    ++checked;
    if (::testing::Test::HasFailure()) break;  // one particle's report is enough
  }
  EXPECT_EQ(checked, int(ps.size()));
  EXPECT_NEAR(st.maxAccel2, ref.maxAccel2, tol * ref.maxAccel2);
  EXPECT_NEAR(st.maxMu, ref.maxMu, tol * ref.maxMu);
  EXPECT_EQ(st.correctionFallbacks, ref.fallbacks);
  EXPECT_EQ(ps.hasField("nuT"), c.turb == TurbulenceType::SPS) << "nuT only with SPS";
  if (c.turb == TurbulenceType::SPS) {
    double worst = 0, maxNu = 0;
    for (std::size_t i = 0; i < ps.size(); ++i)
      if (ps.type[i] == 0) {
        const double want = ref.nuT.at(ps.id[i]);
        worst = std::max(worst, std::abs(ps.field("nuT")[i] - want) / want);
        maxNu = std::max(maxNu, want);
      }
    EXPECT_LE(worst, tol) << "nu_t (Eq. 9)";
    EXPECT_NEAR(st.maxNuT, maxNu, tol * maxNu);
  }
}

TEST_P(InteractionsCrossCheck, MatchesBruteForce) { crossCheck(toCombo(GetParam())); }
TEST_P(ModelsCrossCheck, MatchesBruteForce) { crossCheck(GetParam()); }

INSTANTIATE_TEST_SUITE_P(Models, ModelsCrossCheck, ::testing::ValuesIn(modelCombos()),
                         [](const ::testing::TestParamInfo<Combo>& info) { return comboName(info.param); });

INSTANTIATE_TEST_SUITE_P(
    Interactions, InteractionsCrossCheck,
    ::testing::Combine(::testing::Values(2, 3),
                       ::testing::Values(KernelType::WendlandC2, KernelType::cubicSpline),
                       ::testing::Values(ViscosityType::laminar, ViscosityType::artificial),
                       ::testing::Values(DensityDiffusionType::none, DensityDiffusionType::MolteniColagrossi,
                                         DensityDiffusionType::Fourtakas, DensityDiffusionType::Antuono),
                       ::testing::Values(BoundaryType::modifiedDBC, BoundaryType::DBC,
                                         BoundaryType::ghostNodeDBC),
                       ::testing::Values(PairPrecision::double_, PairPrecision::single)),
    [](const ::testing::TestParamInfo<ComboTuple>& info) { return comboName(toCombo(info.param)); });

// The brute force sees the terms it is meant to check (the cross-check is not vacuous): the
// fluid block has wall neighbours, walls with and without fluid in reach, and switching each
// model changes the result, on the cross-check's own scales, by more than 10x the single
// precision tolerance (so both precisions would see a wrong term; double by 10^7 and more).
TEST(InteractionsReference, TermsAreSignificant) {
  const Combo base{3,
                   KernelType::WendlandC2,
                   ViscosityType::laminar,
                   DensityDiffusionType::none,
                   BoundaryType::DBC,
                   PairPrecision::double_};
  const SchemeSettings s = settingsFor(base);
  const ParticleStore ps = perturbedBlock(3, s.dx, 45u);
  auto maxRelDiff = [&](const SchemeSettings& s0, const SchemeSettings& s1, bool density) {
    const RefResult r0 = reference(ps, s0), r1 = reference(ps, s1);
    double worst = 0;
    for (const auto& [id, a] : r0.a) {
      const double d = density ? std::abs(r1.drho.at(id) - r0.drho.at(id)) / r0.drhoMag.at(id)
                               : norm(sub(r1.a.at(id), a)) / r0.aMag.at(id);
      if (std::isfinite(d)) worst = std::max(worst, d);
    }
    return worst;
  };
  SchemeSettings mdbc = s, art = s, inviscid = s, mc = s, fo = s, an = s, cspm = s, sps = s;
  cspm.kernelCorrection = KernelCorrectionType::CSPM;
  sps.turbulence = TurbulenceType::SPS;
  EXPECT_GT(maxRelDiff(s, cspm, false), 1e-3) << "CSPM correction (Eq. 4), momentum";
  SchemeSettings cspmContinuity = cspm;
  cspmContinuity.cspmContinuity = true;
  EXPECT_GT(maxRelDiff(s, cspmContinuity, true), 1e-3) << "CSPM correction (Eq. 4), continuity";
  EXPECT_LT(maxRelDiff(s, cspm, true), 1e-14) << "CSPM, continuity no: the plain gradient";
  SchemeSettings symCspm = s;
  symCspm.kernelCorrection = KernelCorrectionType::symmetricCSPM;
  // The mean of two near-identity matrices differs less: above the single-precision tolerance (1e-4).
  EXPECT_GT(maxRelDiff(cspm, symCspm, false), 2e-4) << "symmetricCSPM: the pair's mean correction";
  SchemeSettings symOwn = symCspm;
  symOwn.cspmWallMean = false;
  EXPECT_GT(maxRelDiff(symCspm, symOwn, false), 2e-4) << "symmetricCSPM, wallMean no: L_i^{-1} in wall pairs";
  EXPECT_GT(maxRelDiff(s, sps, false), 1e-3) << "SPS stress (Eq. 8-9, 12)";
  // The region (the left half, as the `_region` cross-checks): it differs from both the whole
  // correction and none (above the single-precision tolerance), so a loop that ignored it either
  // way would fail those checks.
  SchemeSettings half = settingsFor({3, KernelType::WendlandC2, ViscosityType::laminar,
                                     DensityDiffusionType::none, BoundaryType::DBC, PairPrecision::double_,
                                     KernelCorrectionType::CSPM, TurbulenceType::none, true, true});
  EXPECT_GT(maxRelDiff(cspm, half, false), 2e-4) << "CSPM's region: the right half uncorrected (6e-4)";
  EXPECT_GT(maxRelDiff(s, half, false), 1e-3) << "CSPM's region: the left half corrected";
  mdbc.boundary = BoundaryType::modifiedDBC;
  art.viscosity = ViscosityType::artificial;
  inviscid.nu0 = 0;
  mc.densityDiffusion = DensityDiffusionType::MolteniColagrossi;
  fo.densityDiffusion = DensityDiffusionType::Fourtakas;
  EXPECT_GT(maxRelDiff(s, mdbc, false), 1e-3) << "modified DBC pressure (Eq. 13-15)";
  EXPECT_GT(maxRelDiff(s, art, false), 1e-3) << "artificial viscosity";
  EXPECT_GT(maxRelDiff(s, inviscid, false), 1e-3) << "laminar viscosity (Eq. 12)";
  EXPECT_GT(maxRelDiff(s, mc, true), 1e-3) << "Molteni-Colagrossi diffusion";
  // Fourtakas differs from Molteni-Colagrossi by the hydrostatic part only (small by nature).
  EXPECT_GT(maxRelDiff(mc, fo, true), 1e-4) << "Fourtakas hydrostatic part";
  an.densityDiffusion = DensityDiffusionType::Antuono;
  EXPECT_GT(maxRelDiff(mc, an, true), 1e-3) << "Antuono renormalised-gradient part";
}

// Antuono's delta-SPH leaves a linear density field alone everywhere, the free surface and the
// block's corners included (L^{-1} makes the gradient exact), where Molteni-Colagrossi diffuses
// it: a block of fluid at rest, rho = rho0 (1 + a . r), no walls, no gravity.
TEST(InteractionsDiffusion, AntuonoKeepsALinearDensityField) {
  const ScopedThreads oneThread(1);
  for (int dim : {2, 3}) {
    SchemeSettings s =
        settingsFor({dim, KernelType::WendlandC2, ViscosityType::laminar, DensityDiffusionType::Antuono,
                     BoundaryType::modifiedDBC, PairPrecision::double_});
    s.hCoef = 1.5;
    s.gravity = {0, 0, 0};
    const V3 a = {0.3, dim == 3 ? -0.2 : 0.0, 0.5};  // [1/m]: a 0.5 % density change over the block
    ParticleStore ps;
    const int nx = dim == 2 ? 16 : 8, ny = dim == 2 ? 1 : 8, nz = dim == 2 ? 10 : 8;
    std::uint64_t id = 1;
    for (int k = 0; k < nz; ++k)
      for (int j = 0; j < ny; ++j)
        for (int i = 0; i < nx; ++i) {
          const V3 x = {(i + 0.5) * s.dx, dim == 3 ? (j + 0.5) * s.dx : 0.0, (k + 0.5) * s.dx};
          const double rho = 1000 * (1 + dot(a, x));
          ps.push_back(x[0], x[1], x[2], 0, 0, 0, real(rho), 0, real(rho * std::pow(s.dx, dim)), id++,
                       ParticleType::fluid, 0);
        }
    auto worst = [&](DensityDiffusionType d) {
      SchemeSettings t = s;
      t.densityDiffusion = d;
      ParticleStore q = ps;
      auto scheme = Scheme::create(t);
      scheme->evaluateForces(q);
      double w = 0;
      for (real v : scheme->rates().drho) w = std::max(w, std::abs(double(v)));
      return w;
    };
    // The scale: Molteni-Colagrossi's rate at the surface, 2 delta c0 rho0 |a| ~ 10^4 kg/m3/s.
    const double mc = worst(DensityDiffusionType::MolteniColagrossi),
                 an = worst(DensityDiffusionType::Antuono);
    EXPECT_GT(mc, 1e3) << dim << "D";
    EXPECT_LT(an, 1e-9 * mc) << dim << "D: Antuono diffuses a linear field";
  }
}

// The modified DBC's walls that a paddle moves past, and the paddle's own particles, take their
// density from their pressure (Eq. 10 inverted, not below rho0); the others keep continuity's.
// Fluid over a bed beside a paddle, at rest except for the paddle. The walls' density is set
// off their Tait value, so that a reset shows.
TEST(InteractionsBoundary, WallsAPaddleMovesPastFollowTheirPressure) {
  const ScopedThreads oneThread(1);
  for (int dim : {2, 3})
    for (double u : {0.0, 0.2}) {
      SchemeSettings s =
          settingsFor({dim, KernelType::WendlandC2, ViscosityType::laminar, DensityDiffusionType::none,
                       BoundaryType::modifiedDBC, PairPrecision::double_});
      const double dx = s.dx, h = s.h(), m = 1000 * std::pow(dx, dim);
      const int reach = int(std::ceil(2 * h / dx)) + 1, nx = 6 * reach, ny = dim == 3 ? 3 : 1;
      ParticleStore ps;
      std::uint64_t id = 1;
      for (int k = -reach; k < reach; ++k)
        for (int j = 0; j < ny; ++j)
          for (int i = -reach; i < nx; ++i) {
            const ParticleType t = k < 0   ? ParticleType::wall
                                   : i < 0 ? ParticleType::paddle
                                           : ParticleType::fluid;
            ps.push_back((i + 0.5) * dx, j * dx, (k + 0.5) * dx, real(t == ParticleType::paddle ? u : 0.0), 0,
                         0, t == ParticleType::fluid ? 1000 : 1003, 0, real(m), id++, t, 0);
          }
      auto scheme = Scheme::create(s);
      scheme->evaluateForces(ps);
      const TaitEOS eos(1000, s.c0, s.gamma);
      int reset = 0, kept = 0;
      for (std::size_t i = 0; i < ps.size(); ++i) {
        if (ps.type[i] == 0) continue;
        const double fromP = std::max(1000.0, eos.density(std::max(double(ps.p[i]), 0.0)));
        // A paddle's particle, or a wall within 2h of one.
        bool swept = ps.type[i] == std::uint8_t(ParticleType::paddle);
        for (std::size_t j = 0; j < ps.size() && !swept; ++j)
          swept = ps.type[j] == std::uint8_t(ParticleType::paddle) && std::pow(ps.x[i] - ps.x[j], 2) +
                                                                              std::pow(ps.y[i] - ps.y[j], 2) +
                                                                              std::pow(ps.z[i] - ps.z[j], 2) <
                                                                          4 * h * h;
        swept = swept && u > 0;
        if (swept) {
          ++reset;
          EXPECT_NEAR(ps.rho[i], fromP, 1e-9) << dim << "D x " << ps.x[i] << " z " << ps.z[i];
        } else {
          ++kept;
          EXPECT_EQ(ps.rho[i], real(1003)) << dim << "D u " << u << " x " << ps.x[i] << " z " << ps.z[i];
        }
      }
      EXPECT_GT(kept, 0);
      if (u > 0) {
        EXPECT_GT(reset, 0);
      }
    }
}

// A pair of fluid particles, no gravity: m_i a_i + m_j a_j = 0 (Eq. 12 is antisymmetric) to round-off.
TEST(InteractionsConservation, PairConservesMomentum) {
  const ScopedThreads oneThread(1);
  for (int dim : {2, 3})
    for (auto visc : {ViscosityType::laminar, ViscosityType::artificial})
      for (auto prec : {PairPrecision::double_, PairPrecision::single})
        for (double sep : {0.4, 1.0, 1.9}) {  // in h; the pair may straddle a cell face
          SchemeSettings s = settingsFor({dim, KernelType::WendlandC2, visc, DensityDiffusionType::none,
                                          BoundaryType::modifiedDBC, prec});
          s.gravity = {0, 0, 0};
          const double h = s.h();
          ParticleStore ps;
          const V3 d = dim == 3 ? V3{0.6, 0.48, -0.64} : V3{0.8, 0, -0.6};  // unit vector
          ps.push_back(0.013, 0, 0.021, 0.4, dim == 3 ? -0.2 : 0, -0.3, 1003, 0, 0.11, 1, ParticleType::fluid,
                       0);
          ps.push_back(0.013 + sep * h * d[0], sep * h * d[1], 0.021 + sep * h * d[2], -0.5,
                       dim == 3 ? 0.1 : 0, 0.2, 998, 0, 0.07, 2, ParticleType::fluid, 0);
          auto scheme = Scheme::create(s);
          scheme->evaluateForces(ps);
          const Rates& rt = scheme->rates();
          V3 mom{0, 0, 0}, mag{0, 0, 0};
          for (std::size_t i = 0; i < 2; ++i) {
            const V3 a = {rt.ax[i], rt.ay[i], rt.az[i]};
            for (int k = 0; k < 3; ++k) {
              mom[k] += ps.mass[i] * a[k];
              mag[k] += std::abs(ps.mass[i] * a[k]);
            }
          }
          ASSERT_GT(norm(mag), 0.0);
          const double tol = prec == PairPrecision::double_ ? 1e-13 : 1e-6;
          EXPECT_LE(norm(mom), tol * norm(mag))
              << dim << "D " << toName(visc) << ' ' << toName(prec) << " separation " << sep << " h";
        }
}

// |sum_i m_i a_i| / sum_i |m_i a_i| over the fluid of perturbedBlock(seed), no gravity, no walls.
static double momentumImbalance(SchemeSettings s, unsigned seed) {
  s.gravity = {0, 0, 0};
  ParticleStore all = perturbedBlock(s.dimension, s.dx, seed), ps;
  for (std::size_t i = 0; i < all.size(); ++i)
    if (all.type[i] == 0) ps.append(all, i, i + 1);
  auto scheme = Scheme::create(s);
  scheme->evaluateForces(ps);
  const Rates& rt = scheme->rates();
  V3 mom{0, 0, 0};
  double mag = 0;
  for (std::size_t i = 0; i < ps.size(); ++i) {
    const V3 ma = {ps.mass[i] * rt.ax[i], ps.mass[i] * rt.ay[i], ps.mass[i] * rt.az[i]};
    for (int k = 0; k < 3; ++k) mom[k] += ma[k];
    mag += norm(ma);
  }
  EXPECT_GT(mag, 0.0);
  return norm(mom) / mag;
}

// symmetricCSPM keeps sum_i m_i a_i = 0 on a perturbed cloud, where plain CSPM (Eq. 4, L_i^{-1}
// alone) does not: the check can fail.
TEST(InteractionsConservation, SymmetricCspmConservesMomentum) {
  const ScopedThreads oneThread(1);
  for (int dim : {2, 3}) {
    auto imbalance = [&](KernelCorrectionType corr) {
      return momentumImbalance(
          settingsFor({dim, KernelType::WendlandC2, ViscosityType::laminar, DensityDiffusionType::Fourtakas,
                       BoundaryType::modifiedDBC, PairPrecision::double_, corr}),
          11u);
    };
    EXPECT_LE(imbalance(KernelCorrectionType::symmetricCSPM), 1e-12) << dim << "D symmetricCSPM";
    EXPECT_GT(imbalance(KernelCorrectionType::CSPM), 1e-4) << dim << "D CSPM (not conservative)";
  }
}

// A cloud of fluid particles, no gravity, no walls: sum_i m_i a_i = 0 to round-off.
TEST(InteractionsConservation, CloudConservesMomentum) {
  const ScopedThreads oneThread(1);
  for (int dim : {2, 3})
    for (auto visc : {ViscosityType::laminar, ViscosityType::artificial})
      EXPECT_LE(
          momentumImbalance(settingsFor({dim, KernelType::cubicSpline, visc, DensityDiffusionType::Fourtakas,
                                         BoundaryType::modifiedDBC, PairPrecision::double_}),
                            7u),
          1e-12)
          << dim << "D " << toName(visc);
}

// Gather form: the result is bitwise the same with 1 and 2 OpenMP threads.
TEST(InteractionsThreads, BitwiseIdenticalWithOneAndTwoThreads) {
  const ScopedThreads restore(omp_get_max_threads());
  for (int dim : {2, 3})
    for (int variant = 0; variant < 3; ++variant) {
      // 0, 1: artificial viscosity, single and double; 2: laminar with CSPM and SPS (their pre-pass).
      const PairPrecision prec = variant == 1 ? PairPrecision::double_ : PairPrecision::single;
      SchemeSettings s =
          settingsFor(variant < 2 ? Combo{dim, KernelType::WendlandC2, ViscosityType::artificial,
                                          DensityDiffusionType::Fourtakas, BoundaryType::modifiedDBC, prec}
                                  : Combo{dim, KernelType::WendlandC2, ViscosityType::laminar,
                                          DensityDiffusionType::Fourtakas, BoundaryType::modifiedDBC, prec,
                                          KernelCorrectionType::CSPM, TurbulenceType::SPS});
      // A bigger block: many cells, so that both threads get work.
      ParticleStore ps;
      for (unsigned b = 0; b < (dim == 2 ? 12u : 4u); ++b) {
        ParticleStore blk = perturbedBlock(dim, s.dx, 100u + b);
        for (std::size_t i = 0; i < blk.size(); ++i) {
          blk.x[i] += 0.3 * b;
          blk.id[i] += 100000 * b;
        }
        ps.append(blk);
      }
      // Two schemes on two copies: an evaluation sets the walls' density (modified DBC).
      ParticleStore ps2 = ps;
      auto scheme = Scheme::create(s), scheme2 = Scheme::create(s);
      omp_set_num_threads(1);
      const ForceStats st1 = scheme->evaluateForces(ps);
      const Rates r1 = scheme->rates();
      const std::vector<real> p1 = ps.p;
      omp_set_num_threads(2);
      const ForceStats st2 = scheme2->evaluateForces(ps2);
      const Rates& r2 = scheme2->rates();
      EXPECT_EQ(ps.id, ps2.id);  // the same sorted order
      ASSERT_GT(scheme->cellList().occupiedCells().size(), 64u);
      auto same = [](const std::vector<real>& a, const std::vector<real>& b) {
        if (a.size() != b.size()) return false;
        for (std::size_t i = 0; i < a.size(); ++i)
          if (std::bit_cast<std::uint64_t>(double(a[i])) != std::bit_cast<std::uint64_t>(double(b[i])))
            return false;
        return true;
      };
      EXPECT_TRUE(same(r1.ax, r2.ax) && same(r1.ay, r2.ay) && same(r1.az, r2.az))
          << dim << "D " << toName(prec);
      EXPECT_TRUE(same(r1.drho, r2.drho)) << dim << "D " << toName(prec);
      EXPECT_TRUE(same(p1, ps2.p)) << dim << "D " << toName(prec);
      EXPECT_TRUE(same(ps.rho, ps2.rho)) << dim << "D " << toName(prec);
      EXPECT_EQ(st1.maxAccel2, st2.maxAccel2);
      EXPECT_EQ(st1.maxMu, st2.maxMu);
      EXPECT_EQ(st1.correctionFallbacks, st2.correctionFallbacks);
      if (variant == 2) {
        EXPECT_TRUE(same(ps.field("nuT"), ps2.field("nuT"))) << dim << "D nuT";
      }
    }
}

// Every combination the settings can name is built (so the "not built" error cannot arise
// from valid settings); unknown names give no model; invalid settings are errors naming them.
TEST(InteractionsCreate, BuiltCombinationsAndErrors) {
  const auto built = Scheme::builtCombinations();
  const std::set<std::string> names(built.begin(), built.end());
  EXPECT_EQ(names.size(), built.size()) << "duplicate combination names";
  std::size_t expected = 0;
  for (int dim : {2, 3})
    for (auto k : {KernelType::WendlandC2, KernelType::cubicSpline})
      for (auto v : {ViscosityType::laminar, ViscosityType::artificial})
        for (auto d : {DensityDiffusionType::none, DensityDiffusionType::MolteniColagrossi,
                       DensityDiffusionType::Fourtakas, DensityDiffusionType::Antuono})
          for (auto p : {PairPrecision::single, PairPrecision::double_}) {
            SchemeSettings s = settingsFor({dim, k, v, d, BoundaryType::modifiedDBC, p});
            EXPECT_TRUE(names.count(s.combinationName())) << s.combinationName();
            EXPECT_NO_THROW(Scheme::create(s));
            ++expected;
          }
  for (const Combo& c : modelCombos())
    if (c.bnd == BoundaryType::modifiedDBC && c.wallMean && !c.region) {  // run-time settings
      const SchemeSettings s = settingsFor(c);
      EXPECT_TRUE(names.count(s.combinationName())) << s.combinationName();
      EXPECT_NO_THROW(Scheme::create(s));
      ++expected;
    }
  EXPECT_EQ(built.size(), expected);
  SchemeSettings cubicCspm =
      settingsFor({2, KernelType::cubicSpline, ViscosityType::laminar, DensityDiffusionType::none,
                   BoundaryType::modifiedDBC, PairPrecision::single, KernelCorrectionType::CSPM});
  EXPECT_THROW(Scheme::create(cubicCspm), FatalError) << "a combination that is not built";
  {  // its error names the built combinations one choice away, one per line
    std::string what;
    try {
      Scheme::create(cubicCspm);
    } catch (const FatalError& e) {
      what = e.what();
    }
    EXPECT_NE(what.find("2D cubicSpline laminar none single CSPM' is not built"), std::string::npos) << what;
    EXPECT_NE(what.find("\n  2D WendlandC2 laminar none single CSPM\n"), std::string::npos) << what;
    EXPECT_NE(what.find("\n  2D cubicSpline laminar none single\n"), std::string::npos) << what;
    EXPECT_EQ(what.find("3D WendlandC2"), std::string::npos) << "only the near ones: " << what;
    EXPECT_NE(what.find(std::to_string(built.size()) + " built"), std::string::npos) << what;
    EXPECT_NE(what.find("docs/models.md"), std::string::npos) << what;
  }
  EXPECT_EQ(makeForceModel("4D WendlandC2 laminar none single", PairParams{}), nullptr);

  auto message = [](const SchemeSettings& s) {
    try {
      Scheme::create(s);
    } catch (const FatalError& e) {
      return std::string(e.what());
    }
    return std::string("no error");
  };
  SchemeSettings s =
      settingsFor({3, KernelType::WendlandC2, ViscosityType::laminar, DensityDiffusionType::none,
                   BoundaryType::modifiedDBC, PairPrecision::single});
  SchemeSettings bad = s;
  bad.dimension = 4;
  EXPECT_NE(message(bad).find("dimension"), std::string::npos) << message(bad);
  bad = s;
  bad.c0 = 0;
  EXPECT_NE(message(bad).find("c0"), std::string::npos) << message(bad);
  bad = s;
  bad.dx = -1;
  EXPECT_NE(message(bad).find("dx"), std::string::npos) << message(bad);
}
