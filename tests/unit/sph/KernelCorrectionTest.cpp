// CSPM kernel correction (paper Eq. 4, src/sph/kernelCorrection/CSPM.hpp): the corrected
// gradient of a linear field is exact, also where the support is truncated by a free surface,
// where the plain gradient is not; the fallback to the plain gradient for an ill-conditioned
// correction matrix (an isolated particle, a pair).
//
// The gradient is read through the continuity equation (Eq. 11): for u = A r,
// drho_i/dt = rho_i sum_j V_j u_ij . grad~_i W_ij = -rho_i div u = -rho_i tr A exactly.
#include <gtest/gtest.h>
#include <omp.h>

#include <algorithm>
#include <cmath>
#include <cstdint>

#include "SchemeTestUtils.hpp"
#include "sph/Scheme.hpp"

using namespace sph;
using sph::test::ScopedThreads;

namespace {

constexpr double dx = 0.01, rho0 = 1000;

SchemeSettings settings(int dim, KernelCorrectionType corr) {
  SchemeSettings s = test::plainSettings(dim, dx);
  s.densityDiffusion = DensityDiffusionType::none;
  s.kernelCorrection = corr;
  s.cspmContinuity = true;  // the corrected gradient is read through the continuity equation
  return s;
}

// A free block of fluid on a lattice (every face a free surface), u = A r with
// A = ((0.3, 0.2, -0.7), (0.1, -0.4, 0.5), (0.6, -0.2, 0.9)) (2D: the x, z rows and columns).
ParticleStore block(int dim, int nx) {
  const double A[3][3] = {{0.3, 0.2, -0.7}, {0.1, -0.4, 0.5}, {0.6, -0.2, 0.9}};
  return test::fluidLattice(dim, nx, dx, rho0, [&](const double* r, double* u) {
    for (int c = 0; c < 3; ++c) u[c] = A[c][0] * r[0] + A[c][1] * r[1] + A[c][2] * r[2];
  });
}
double divergence(int dim) { return dim == 2 ? 0.3 + 0.9 : 0.3 - 0.4 + 0.9; }

// Max over particles of |drho/dt + rho div u| / (rho |div u|); `surface`: only particles
// within 2h of a face (truncated support).
double worstError(const ParticleStore& ps, const Rates& rt, int dim, int nx, bool surface) {
  const double h = 1.5 * dx, edge = (nx - 1) * dx;
  double worst = 0;
  for (std::size_t i = 0; i < ps.size(); ++i) {
    double d = std::min({ps.x[i], edge - ps.x[i], ps.z[i], edge - ps.z[i]});
    if (dim == 3) d = std::min({d, ps.y[i], edge - ps.y[i]});
    if (surface && d >= 2 * h) continue;
    const double want = -ps.rho[i] * divergence(dim);
    worst = std::max(worst, std::abs(rt.drho[i] - want) / std::abs(want));
  }
  return worst;
}

}  // namespace

// With thresholds that never fall back, the corrected divergence is exact to round-off
// (1e-9 relative) at every particle, corners included; the plain one is off by more than
// 10 % at the free surface.
TEST(KernelCorrection, LinearFieldExactAtFreeSurface) {
  const ScopedThreads one(1);
  for (int dim : {2, 3}) {
    const int nx = dim == 2 ? 14 : 8;
    SchemeSettings s = settings(dim, KernelCorrectionType::CSPM);
    s.cspmMinDeterminant = 1e-12;
    s.cspmMaxCondition = 1e12;
    ParticleStore ps = block(dim, nx);
    auto scheme = Scheme::create(s);
    const ForceStats st = scheme->evaluateForces(ps);
    EXPECT_EQ(st.correctionFallbacks, 0u);
    EXPECT_LT(worstError(ps, scheme->rates(), dim, nx, false), 1e-9) << dim << "D, CSPM";

    ParticleStore plain = block(dim, nx);
    auto uncorrected = Scheme::create(settings(dim, KernelCorrectionType::none));
    uncorrected->evaluateForces(plain);
    EXPECT_GT(worstError(plain, uncorrected->rates(), dim, nx, true), 0.1) << dim << "D, no correction";
  }
}

// With the default thresholds (minDeterminant 0.5), exactly the surface layer falls back (det L
// is 0.37 in 2D, 0.28 in 3D there, and above 0.5 one row in, corners included); every particle
// below it is corrected and exact to 1e-9.
TEST(KernelCorrection, DefaultThresholdsDropOnlyTheSurfaceLayer) {
  const ScopedThreads one(1);
  for (int dim : {2, 3}) {
    const int nx = dim == 2 ? 14 : 8;
    ParticleStore ps = block(dim, nx);
    auto scheme = Scheme::create(settings(dim, KernelCorrectionType::CSPM));
    const ForceStats st = scheme->evaluateForces(ps);
    const std::size_t inner = std::size_t(std::pow(nx - 2, dim));
    EXPECT_EQ(st.correctionFallbacks, ps.size() - inner) << dim << "D";
    const double edge = (nx - 1) * dx;
    double worst = 0;
    for (std::size_t i = 0; i < ps.size(); ++i) {
      double d = std::min({ps.x[i], edge - ps.x[i], ps.z[i], edge - ps.z[i]});
      if (dim == 3) d = std::min({d, ps.y[i], edge - ps.y[i]});
      if (d < 0.5 * dx) continue;  // the surface layer
      const double want = -ps.rho[i] * divergence(dim);
      worst = std::max(worst, std::abs(scheme->rates().drho[i] - want) / std::abs(want));
    }
    EXPECT_LT(worst, 1e-9) << dim << "D: a particle below the surface layer fell back";
  }
}

// An isolated particle (L = 0) and a pair (L of rank 1) fall back: 3 counted, and their rates
// are those of the uncorrected scheme.
TEST(KernelCorrection, FallbackForIllConditionedMatrix) {
  const ScopedThreads one(1);
  for (int dim : {2, 3}) {
    ParticleStore ps;
    const double m = dim == 2 ? rho0 * dx * dx : rho0 * dx * dx * dx;
    ps.push_back(0, 0, 0, 0.1, 0, -0.2, 1001, 0, m, 1, ParticleType::fluid, 0);  // isolated
    ps.push_back(1, 0, 1, 0.3, 0, 0.1, 1002, 0, m, 2, ParticleType::fluid, 0);   // a pair
    ps.push_back(1 + 0.8 * dx, 0, 1 + 0.6 * dx, -0.2, 0, 0.4, 999, 0, m, 3, ParticleType::fluid, 0);
    ParticleStore plain = ps;
    SchemeSettings s = settings(dim, KernelCorrectionType::CSPM);
    s.gravity = {0, 0, -9.81};
    s.nu0 = 1e-3;
    auto scheme = Scheme::create(s);
    const ForceStats st = scheme->evaluateForces(ps);
    EXPECT_EQ(st.correctionFallbacks, 3u) << dim << "D";
    SchemeSettings p = s;
    p.kernelCorrection = KernelCorrectionType::none;
    auto uncorrected = Scheme::create(p);
    uncorrected->evaluateForces(plain);
    for (std::size_t i = 0; i < ps.size(); ++i) {
      const std::size_t k =
          std::size_t(std::find(plain.id.begin(), plain.id.end(), ps.id[i]) - plain.id.begin());
      const Rates &a = scheme->rates(), &b = uncorrected->rates();
      EXPECT_NEAR(a.ax[i], b.ax[k], 1e-12 * (1 + std::abs(b.ax[k]))) << "id " << ps.id[i];
      EXPECT_NEAR(a.az[i], b.az[k], 1e-12 * (1 + std::abs(b.az[k]))) << "id " << ps.id[i];
      EXPECT_NEAR(a.drho[i], b.drho[k], 1e-12 * (1 + std::abs(b.drho[k]))) << "id " << ps.id[i];
    }
    EXPECT_NE(scheme->rates().drho[0] + scheme->rates().drho[1] + scheme->rates().drho[2], 0.0)
        << "the pair interacts";
  }
}
