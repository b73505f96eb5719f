// SPS-LES closure (paper Eq. 8-9, Eq. 12's tau term; src/sph/turbulence/SPS.hpp) on a linear
// shear flow u = (gamma z, 0, 0): |S| = gamma and nu_t = (Cs dx)^2 |S| away from walls, the
// Bradbrook limit (kappa l_v)^2 |S| next to a wall, no stress divergence in uniform shear, and
// the eddy viscosity field allocated only when the model is on.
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

constexpr double dx = 0.01, rho0 = 1000, shear = 2.0;  // gamma [1/s]

SchemeSettings settings(int dim, KernelCorrectionType corr, TurbulenceType turb) {
  SchemeSettings s = test::plainSettings(dim, dx);
  s.kernelCorrection = corr;
  s.turbulence = turb;
  return s;
}

// Fluid lattice nx^dim (2D: x-z) in shear u = (gamma z, 0, 0); with `wallGap` > 0 a row
// (2D) or layer (3D) of wall particles wallGap below the bottom row, moving with the shear too.
ParticleStore shearBlock(int dim, int nx, double wallGap = 0) {
  ParticleStore ps =
      test::fluidLattice(dim, nx, dx, rho0, [](const double* r, double* u) { u[0] = shear * r[2]; });
  std::uint64_t id = ps.size();
  const double m = dim == 2 ? rho0 * dx * dx : rho0 * dx * dx * dx;
  if (wallGap > 0)
    for (int j = 0; j < (dim == 3 ? nx : 1); ++j)
      for (int i = 0; i < nx; ++i)
        ps.push_back(i * dx, dim == 3 ? j * dx : 0, -wallGap, real(-shear * wallGap), 0, 0, rho0, 0, m, id++,
                     ParticleType::wall, 1);
  return ps;
}

// Distance of a particle to the nearest face of the fluid block.
double faceDistance(const ParticleStore& ps, std::size_t i, int dim, int nx) {
  const double edge = (nx - 1) * dx;
  double d = std::min({ps.x[i], edge - ps.x[i], ps.z[i], edge - ps.z[i]});
  if (dim == 3) d = std::min({d, ps.y[i], edge - ps.y[i]});
  return d;
}

}  // namespace

// Away from the surface (full support): nu_t = (Cs dx)^2 gamma within 0.5 % with the plain
// gradient (the lattice sum of the Wendland gradient is not exactly 1), and to 1e-9 under CSPM,
// which makes the gradient of the linear field exact at every particle.
TEST(SpsTurbulence, EddyViscosityOfUniformShear) {
  const ScopedThreads one(1);
  for (int dim : {2, 3}) {
    const int nx = dim == 2 ? 16 : 9;
    const double want = std::pow(0.1 * dx, 2) * shear;  // Eq. 9, |S| = gamma
    for (auto corr : {KernelCorrectionType::none, KernelCorrectionType::CSPM}) {
      SchemeSettings s = settings(dim, corr, TurbulenceType::SPS);
      s.cspmMinDeterminant = 1e-12;  // no fallback: every particle corrected
      s.cspmMaxCondition = 1e12;
      ParticleStore ps = shearBlock(dim, nx);
      auto scheme = Scheme::create(s);
      const ForceStats st = scheme->evaluateForces(ps);
      ASSERT_TRUE(ps.hasField("nuT"));
      const auto& nuT = ps.field("nuT");
      double worstInterior = 0, worstAll = 0;
      int interior = 0;
      for (std::size_t i = 0; i < ps.size(); ++i) {
        const double e = std::abs(nuT[i] - want) / want;
        worstAll = std::max(worstAll, e);
        if (faceDistance(ps, i, dim, nx) >= 3 * dx - 1e-12) {  // >= 2h = 3 dx: full support
          worstInterior = std::max(worstInterior, e);
          ++interior;
        }
      }
      ASSERT_GT(interior, 0);
      if (corr == KernelCorrectionType::none) {
        EXPECT_LT(worstInterior, 5e-3) << dim << "D plain gradient";
        EXPECT_GT(worstAll, 0.1) << dim << "D: the plain gradient is truncated at the surface";
      } else {
        EXPECT_LT(worstAll, 1e-9) << dim << "D CSPM";
      }
      EXPECT_NEAR(st.maxNuT, *std::max_element(nuT.begin(), nuT.end()), 1e-15);
      std::printf("[ info ] %dD %s: nu_t interior error %.2e, worst %.2e\n", dim, toName(corr), worstInterior,
                  worstAll);
    }
  }
}

// A wall 0.2 dx below the bottom row: there kappa l_v = 0.08 dx < Cs dx, so nu_t =
// (0.4 * 0.2 dx)^2 gamma; one row up (l_v = 1.2 dx) the Smagorinsky length holds. CSPM keeps the
// gradient exact beside the wall row, so both to 1e-9.
TEST(SpsTurbulence, BradbrookLimitNextToWall) {
  const ScopedThreads one(1);
  for (int dim : {2, 3}) {
    const int nx = dim == 2 ? 12 : 7;
    SchemeSettings s = settings(dim, KernelCorrectionType::CSPM, TurbulenceType::SPS);
    s.cspmMinDeterminant = 1e-12;
    s.cspmMaxCondition = 1e12;
    ParticleStore ps = shearBlock(dim, nx, 0.2 * dx);
    auto scheme = Scheme::create(s);
    scheme->evaluateForces(ps);
    const auto& nuT = ps.field("nuT");
    int bottom = 0, second = 0;
    for (std::size_t i = 0; i < ps.size(); ++i) {
      if (ps.type[i] != 0) {
        EXPECT_EQ(nuT[i], 0.0) << "a wall particle has no eddy viscosity";
        continue;
      }
      if (std::abs(ps.z[i]) < 1e-9) {
        EXPECT_NEAR(nuT[i], std::pow(0.4 * 0.2 * dx, 2) * shear, 1e-9 * std::pow(0.1 * dx, 2) * shear);
        ++bottom;
      } else if (std::abs(ps.z[i] - dx) < 1e-9) {
        EXPECT_NEAR(nuT[i], std::pow(0.1 * dx, 2) * shear, 1e-9 * std::pow(0.1 * dx, 2) * shear);
        ++second;
      }
    }
    EXPECT_EQ(bottom, dim == 2 ? nx : nx * nx);
    EXPECT_EQ(second, bottom);
  }
}

// Uniform shear: tau is the same at every particle with a full support, so its divergence
// (Eq. 12) vanishes at particles 4h (= 6 dx) inside the block, to round-off (1e-10 of the
// size of one pair term's sum); near the surface the same term is not zero (the test can fail).
TEST(SpsTurbulence, NoStressDivergenceInUniformShear) {
  const ScopedThreads one(1);
  const int dim = 2, nx = 20;
  SchemeSettings s = settings(dim, KernelCorrectionType::none, TurbulenceType::SPS);
  s.smagorinskyCs = 1;  // a large stress, so that the surface term stands out
  ParticleStore ps = shearBlock(dim, nx), plain = ps;
  auto scheme = Scheme::create(s);
  scheme->evaluateForces(ps);
  auto noSps = Scheme::create(settings(dim, KernelCorrectionType::none, TurbulenceType::none));
  noSps->evaluateForces(plain);
  ASSERT_FALSE(plain.hasField("nuT")) << "SPS off allocates no field";
  ASSERT_EQ(ps.id, plain.id);
  // Scale: |tau/rho| / h, the size of one particle's stress term with truncated support.
  const double tauRho = 2 * std::pow(1.0 * dx, 2) * shear * 0.5 * shear;  // 2 nu_t S_xz
  const double scale = tauRho / (1.5 * dx);
  double interior = 0, surface = 0;
  for (std::size_t i = 0; i < ps.size(); ++i) {
    const double d = std::hypot(scheme->rates().ax[i] - noSps->rates().ax[i],
                                scheme->rates().az[i] - noSps->rates().az[i]);
    if (faceDistance(ps, i, dim, nx) >= 6 * dx - 1e-12)
      interior = std::max(interior, d);
    else
      surface = std::max(surface, d);
  }
  EXPECT_LT(interior, 1e-10 * scale);
  EXPECT_GT(surface, 0.1 * scale);
}

// A store read from an SPS run (with nuT) and continued with SPS off drops the field, so the
// time folders of that run carry no stale eddy viscosity; with SPS on it is kept and updated.
TEST(SpsTurbulence, RestartWithoutSpsDropsTheField) {
  const ScopedThreads one(1);
  for (auto turb : {TurbulenceType::none, TurbulenceType::SPS}) {
    ParticleStore ps = shearBlock(2, 8);
    ps.addField("nuT").assign(ps.size(), real(1));
    auto scheme = Scheme::create(settings(2, KernelCorrectionType::none, turb));
    scheme->initialise(ps);
    EXPECT_EQ(ps.hasField("nuT"), turb == TurbulenceType::SPS);
    if (turb == TurbulenceType::SPS) {
      EXPECT_LT(*std::max_element(ps.field("nuT").begin(), ps.field("nuT").end()), 1e-3);
    }
  }
}
