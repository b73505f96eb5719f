// The ghost-node boundary (boundary/GhostNodeBoundary.hpp, English et al. 2022): its fit is
// first-order consistent (a linear density field is extrapolated to the wall exactly), the
// scheme gives still water's walls their hydrostatic density, and the wall vectors are read only
// where the model needs them.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <string>

#include "SchemeTestUtils.hpp"
#include "boundary/GhostNodeBoundary.hpp"
#include "core/Error.hpp"
#include "sph/kernels/WendlandC2.hpp"

using namespace sph;
using namespace sph::test;

namespace {

// A wall particle (1.5 dx below the surface z = 0) under a fluid lattice (z > 0) whose density
// is linear, rho = 1000 (1 + a . r): the fit at its mirror, extrapolated back, returns a . r_k.
template <int Dim>
void linearFieldCheck() {
  const double dx = 0.01, h = 1.5 * dx;
  const WendlandC2<Dim, double> ker(h);
  const double a[3] = {0.4, Dim == 3 ? -0.3 : 0.0, 0.7};
  const double rk[3] = {0.013, Dim == 3 ? -0.007 : 0.0, -1.5 * dx}, v[3] = {0, 0, 1.5 * dx};
  const double g[3] = {rk[0] + 2 * v[0], rk[1] + 2 * v[1], rk[2] + 2 * v[2]};
  GhostNodeMoments<Dim> mom, shepardOnly;
  int n = 0;
  for (int i = -6; i <= 6; ++i)
    for (int j = (Dim == 3 ? -6 : 0); j <= (Dim == 3 ? 6 : 0); ++j)
      for (int k = 0; k < 7; ++k) {
        const double r[3] = {(i + 0.5) * dx, Dim == 3 ? (j + 0.5) * dx : 0.0, (k + 0.5) * dx};
        const double d[3] = {g[0] - r[0], g[1] - r[1], g[2] - r[2]};
        const double dist = std::sqrt(d[0] * d[0] + d[1] * d[1] + d[2] * d[2]);
        if (dist >= 2 * h) continue;
        const double rho = 1000 * (1 + a[0] * r[0] + a[1] * r[1] + a[2] * r[2]);
        const double m = 1000 * std::pow(dx, Dim), dd[3] = {d[0], Dim == 3 ? d[1] : d[2], d[2]};
        mom.add(dd, ker.W(dist), ker.gradFactor(dist), m, m / rho);
        ++n;
      }
  ASSERT_GT(n, Dim == 2 ? 5 : 20);
  const double back[3] = {-2 * v[0], Dim == 3 ? -2 * v[1] : -2 * v[2], -2 * v[2]};
  const double want = 1000 * (1 + a[0] * rk[0] + a[1] * rk[1] + a[2] * rk[2]);
  EXPECT_NEAR(mom.density(back, 1000, 1e-3), want, 1e-9 * want) << Dim << "D";
  // Shepard (a determinant threshold no fit reaches): the kernel-weighted mean, not extrapolated.
  const double shepard = mom.density(back, 1000, 1e30);
  EXPECT_NEAR(shepard, mom.b[0] / mom.A(0, 0), 1e-12 * want);
  EXPECT_GT(shepard - want, 1000 * a[2] * 2 * dx) << "the Shepard value lies above the wall's";
  EXPECT_EQ(shepardOnly.density(back, 1000, 1e-3), 1000) << "no fluid: rho0";
}

}  // namespace

TEST(GhostNode, LinearDensityIsExtrapolatedExactly2D) { linearFieldCheck<2>(); }
TEST(GhostNode, LinearDensityIsExtrapolatedExactly3D) { linearFieldCheck<3>(); }

// Still water 30 dx deep over a bed of three layers (2D, hydrostatic Tait density): after one
// force evaluation each bed particle under the interior holds the hydrostatic density of its
// own depth: the fit is exact for a linear field, and Tait's curvature over the fit's ~5 dx
// leaves about 5e-4 of the hydrostatic excess rho - rho0 (4e-6 of rho0).
TEST(GhostNode, StillWaterGivesTheBedItsHydrostaticDensity) {
  const ScopedThreads oneThread(1);
  for (auto prec : {PairPrecision::double_, PairPrecision::single}) {
    SchemeSettings s = plainSettings(2, 0.01);
    s.gravity = {0, 0, -9.81};
    s.boundary = BoundaryType::ghostNodeDBC;
    s.precision = prec;
    const double D = 0.3, B = s.B();
    auto rhoAt = [&](double z) { return 1000 * std::pow(1 + 1000 * 9.81 * (D - z) / B, 1 / 7.0); };
    ParticleStore ps;
    std::uint64_t id = 0;
    const double m = 1000 * s.dx * s.dx;
    for (int i = 0; i < 40; ++i)
      for (int k = 0; k < 30; ++k) {
        const double z = (k + 0.5) * s.dx;
        ps.push_back((i + 0.5) * s.dx, 0, z, 0, 0, 0, real(rhoAt(z)), 0, real(m), id++, ParticleType::fluid,
                     0);
      }
    for (int i = 0; i < 40; ++i)
      for (int l = 0; l < 3; ++l)
        ps.push_back((i + 0.5) * s.dx, 0, -(l + 0.5) * s.dx, 0, 0, 0, 1000, 0, real(m), id++,
                     ParticleType::wall, 1);
    auto& wz = ps.addField("toWallZ");
    ps.addField("toWallX"), ps.addField("toWallY");
    for (std::size_t i = 0; i < ps.size(); ++i)
      if (ps.type[i] != 0) wz[i] = real(-ps.z[i]);
    auto scheme = Scheme::create(s);
    scheme->initialise(ps);
    scheme->evaluateForces(ps);
    int checked = 0;
    double worst = 0;
    for (std::size_t i = 0; i < ps.size(); ++i) {
      if (ps.type[i] == 0 || ps.x[i] < 0.1 || ps.x[i] > 0.3) continue;
      const double want = rhoAt(ps.z[i]);
      worst = std::max(worst, std::abs(ps.rho[i] - want) / (want - 1000));
      EXPECT_EQ(scheme->rates().drho[i], 0) << "a ghost-node wall's density is set, not integrated";
      ++checked;
    }
    EXPECT_EQ(checked, 60);
    // Relative to the hydrostatic excess rho - rho0 (0.7 % of rho0 at the bed here).
    std::printf("  %s: worst bed density error %.2e of the hydrostatic excess\n", toName(prec), worst);
    EXPECT_LT(worst, 1e-3) << toName(prec);
  }
}

// Other walls drop the vectors (a model that is off carries nothing); ghost nodes without them
// stop with a message that names the field and setupCase.
TEST(GhostNode, WallVectorsAreReadOnlyWhereNeeded) {
  const ScopedThreads oneThread(1);
  SchemeSettings s = plainSettings(2, 0.01);
  ParticleStore ps = fluidLattice(2, 6, 0.01, 1000, [](const double*, double*) {});
  ps.push_back(0.02, 0, -0.01, 0, 0, 0, 1000, 0, real(0.1), 999, ParticleType::wall, 1);
  for (const char* f : {"toWallX", "toWallY", "toWallZ"}) ps.addField(f);
  ParticleStore q = ps;
  Scheme::create(s)->initialise(q);
  EXPECT_FALSE(q.hasField("toWallX") || q.hasField("toWallY") || q.hasField("toWallZ"));
  s.boundary = BoundaryType::ghostNodeDBC;
  try {
    Scheme::create(s)->initialise(q);
    FAIL() << "no error without wall vectors";
  } catch (const FatalError& e) {
    const std::string w = e.what();
    EXPECT_NE(w.find("toWallX"), std::string::npos) << w;
    EXPECT_NE(w.find("setupCase"), std::string::npos) << w;
  }
  q = ps;
  q.field("toWallZ").back() = real(0.015);
  auto scheme = Scheme::create(s);
  EXPECT_NO_THROW(scheme->initialise(q));
  EXPECT_TRUE(q.hasField("toWallZ"));
  // MPI halo: the kernel's support and the skin, plus the farthest mirror (2 x 0.015 m).
  const double h = s.h(), skin = 2 * h * s.neighbourSkin;
  EXPECT_NEAR(scheme->haloWidth(), 2 * h + skin + 0.03, 1e-7);
}
