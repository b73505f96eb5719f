// Fickian particle shifting (src/sph/shifting/FickianShifting.hpp, run by the pair loop's
// shifting pass): the pass against a brute-force sum over every pair; zero on a lattice's
// interior, at the free surface and at rest; a particle pushed off its lattice site is moved
// back; and, through the scheme, steps with shifting even out a disordered block that steps
// without it leave as it is.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <random>
#include <type_traits>

#include "SchemeTestUtils.hpp"
#include "core/Error.hpp"
#include "sph/BuiltSchemes.hpp"
#include "sph/CellList.hpp"
#include "sph/ReadSchemeSettings.hpp"
#include "sph/Scheme.hpp"
#include "sph/kernels/WendlandC2.hpp"

using namespace sph;
using sph::test::ScopedThreads;

namespace {

constexpr double dx = 0.01, rho0 = 1000, hCoef = 1.5;

// A jittered fluid lattice nx^dim over two wall layers (2D: x-z), velocity random in [-1, 1].
ParticleStore jitteredBlock(int dim, int nx, double jitter, unsigned seed) {
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> u(-1, 1);
  ParticleStore ps = test::fluidLattice(
      dim, nx, dx, rho0, [&](const double*, double* v) { v[0] = u(rng), v[1] = u(rng), v[2] = u(rng); });
  for (std::size_t i = 0; i < ps.size(); ++i) {
    ps.x[i] += jitter * dx * u(rng);
    ps.z[i] += jitter * dx * u(rng);
    if (dim == 3) ps.y[i] += jitter * dx * u(rng);
    ps.rho[i] = real(rho0 * (1 + 0.01 * u(rng)));
  }
  const double m = dim == 2 ? rho0 * dx * dx : rho0 * dx * dx * dx;
  std::uint64_t id = ps.size();
  for (int l = 1; l <= 2; ++l)
    for (int j = 0; j < (dim == 3 ? nx : 1); ++j)
      for (int i = 0; i < nx; ++i)
        ps.push_back(i * dx, dim == 3 ? j * dx : 0, -l * dx, 0, 0, 0, real(rho0), 0, real(m), id++,
                     ParticleType::wall, 1);
  return ps;
}

PairParams params(int dim) {
  PairParams p;
  p.dim = dim;
  p.h = hCoef * dx;
  p.dx = dx;
  p.shifting = true;
  p.shiftingCoefficient = 2;
  p.shiftingFreeSurface = dim == 2 ? 1.5 : 2.75;
  return p;
}

// One force evaluation of the built pair loop (Wendland C2, laminar, no diffusion) that asks for
// the shift, on a store sorted by a cell list of 2h (the pass takes V = m / rho).
template <int Dim, class T>
Rates runPass(ParticleStore& ps, const PairParams& p) {
  CellList cells;
  cells.build(ps, Dim, 2 * p.h);
  cells.reorder(ps);
  SchemeSettings s = test::plainSettings(Dim, dx);
  s.precision = std::is_same_v<T, float> ? PairPrecision::single : PairPrecision::double_;
  const auto forces = makeForceModel(s.combinationName(), p);
  if (!forces) ADD_FAILURE() << "not built: " << s.combinationName();
  Rates r;
  r.wantShift = true;
  if (forces) forces->compute(ps, cells, r, nullptr);
  return r;
}

// Brute force: grad C_i and div r_i over every particle, in double.
template <int Dim>
void bruteForce(const ParticleStore& ps, std::size_t i, double h, double g[3], double& div) {
  const WendlandC2<Dim, double> k(h);
  g[0] = g[1] = g[2] = div = 0;
  for (std::size_t j = 0; j < ps.size(); ++j) {
    const double d[3] = {ps.x[i] - ps.x[j], ps.y[i] - ps.y[j], ps.z[i] - ps.z[j]};
    const double r = std::sqrt(d[0] * d[0] + d[1] * d[1] + d[2] * d[2]);
    const double w = double(ps.mass[j]) / ps.rho[j] * k.gradFactor(r);
    for (int c = 0; c < 3; ++c) g[c] += w * d[c];
    div -= w * r * r;
  }
}

template <int Dim, class T>
void crossCheck(double tol) {
  const ScopedThreads two(2);
  ParticleStore ps = jitteredBlock(Dim, Dim == 2 ? 16 : 8, 0.2, 7u);
  const PairParams p = params(Dim);
  const Rates r = runPass<Dim, T>(ps, p);
  int shifted = 0, surface = 0;
  for (std::size_t i = 0; i < ps.size(); ++i) {
    double g[3], div;
    bruteForce<Dim>(ps, i, p.h, g, div);
    const double u =
        std::sqrt(double(ps.vx[i]) * ps.vx[i] + double(ps.vy[i]) * ps.vy[i] + double(ps.vz[i]) * ps.vz[i]);
    const bool on = ps.type[i] == 0 && div > p.shiftingFreeSurface;
    const double ramp = std::min(1.0, (div - p.shiftingFreeSurface) / (Dim - p.shiftingFreeSurface));
    const double k = on ? -p.shiftingCoefficient * p.h * u * ramp : 0.0;
    const double got[3] = {r.sx[i], r.sy[i], r.sz[i]}, scale = p.shiftingCoefficient * p.h * u / p.h;
    for (int c = 0; c < 3; ++c)
      EXPECT_NEAR(got[c], c == 1 && Dim == 2 ? 0.0 : k * g[c], tol * scale + 1e-300)
          << "particle " << i << " component " << c << " div r " << div;
    shifted += on;
    surface += ps.type[i] == 0 && !on;
    if (::testing::Test::HasFailure()) break;
  }
  EXPECT_GT(shifted, 20) << "interior particles shifted";
  EXPECT_GT(surface, 10) << "surface particles left alone";
}

// Largest |grad C| h over the fluid with div r above the threshold (the interior).
double interiorDisorder(const ParticleStore& ps, int dim) {
  ParticleStore q = ps;
  PairParams p = params(dim);
  for (auto& v : q.vx) v = 1;  // |u| = 1: the pass then returns -A h grad C
  const Rates r = dim == 2 ? runPass<2, double>(q, p) : runPass<3, double>(q, p);
  double worst = 0;
  for (std::size_t i = 0; i < q.size(); ++i)
    worst = std::max(
        worst, std::sqrt(double(r.sx[i]) * r.sx[i] + double(r.sy[i]) * r.sy[i] + double(r.sz[i]) * r.sz[i]) /
                   p.shiftingCoefficient);
  return worst;
}

}  // namespace

TEST(Shifting, MatchesBruteForce2D) { crossCheck<2, double>(1e-10); }
TEST(Shifting, MatchesBruteForce3D) { crossCheck<3, double>(1e-10); }
TEST(Shifting, MatchesBruteForce3DSingle) { crossCheck<3, float>(2e-4); }

// On a lattice the interior's grad C vanishes; one particle moved by 0.3 dx along +x is
// shifted back along -x (and only along x); the surface row and particles at rest stay.
TEST(Shifting, LatticeAndDisplacedParticle) {
  for (int dim : {2, 3}) {
    const int nx = dim == 2 ? 16 : 9;
    ParticleStore ps = test::fluidLattice(dim, nx, dx, rho0, [](const double*, double* u) { u[0] = 0.5; });
    const std::size_t mid = dim == 2 ? std::size_t(nx * (nx / 2) + nx / 2)
                                     : std::size_t((nx / 2) * nx * nx + (nx / 2) * nx + nx / 2);
    const std::uint64_t midId = ps.id[mid];
    ParticleStore lattice = ps;
    const Rates r0 =
        dim == 2 ? runPass<2, double>(lattice, params(dim)) : runPass<3, double>(lattice, params(dim));
    double interior = 0;
    int zeroSurface = 0, fluidCount = 0;
    for (std::size_t i = 0; i < lattice.size(); ++i) {
      const double e =
          std::min({lattice.x[i], lattice.z[i], (nx - 1) * dx - lattice.x[i], (nx - 1) * dx - lattice.z[i]});
      const double s = std::abs(r0.sx[i]) + std::abs(r0.sy[i]) + std::abs(r0.sz[i]);
      if (e > 3.5 * dx && (dim == 2 || std::min(lattice.y[i], (nx - 1) * dx - lattice.y[i]) > 3.5 * dx))
        interior = std::max(interior, s);
      if (e < 0.5 * dx) zeroSurface += s == 0;
      fluidCount += e < 0.5 * dx;
    }
    EXPECT_LT(interior, 1e-9) << dim << "D: a lattice's interior is not shifted";
    EXPECT_EQ(zeroSurface, fluidCount) << dim << "D: the outer faces are free surfaces";

    ps.x[mid] += 0.3 * dx;
    const Rates r = dim == 2 ? runPass<2, double>(ps, params(dim)) : runPass<3, double>(ps, params(dim));
    std::size_t k = 0;
    while (ps.id[k] != midId) ++k;
    EXPECT_LT(r.sx[k], 0) << dim << "D: pushed back towards its site";
    EXPECT_LT(std::abs(r.sz[k]) + std::abs(r.sy[k]), 1e-9 * std::abs(r.sx[k])) << dim << "D: along x only";

    for (auto& v : ps.vx) v = 0;
    const Rates rest = dim == 2 ? runPass<2, double>(ps, params(dim)) : runPass<3, double>(ps, params(dim));
    double any = 0;
    for (std::size_t i = 0; i < ps.size(); ++i) any += std::abs(rest.sx[i]) + std::abs(rest.sz[i]);
    EXPECT_EQ(any, 0.0) << dim << "D: nothing moves at rest (D = A h |u| dt)";
  }
}

// A jittered 2D block translating at 1 m/s without gravity: 60 steps with shifting lower the
// interior's largest |grad C| h by more than half; without shifting it stays within 20 %.
TEST(Shifting, StepsEvenOutDisorder) {
  const ScopedThreads two(2);
  double after[2] = {0, 0}, before = 0;
  for (int on = 0; on < 2; ++on) {
    SchemeSettings s = test::plainSettings(2, dx);
    s.hCoef = hCoef;
    s.shifting = on ? ShiftingType::fickian : ShiftingType::none;
    ParticleStore ps = jitteredBlock(2, 20, 0.15, 11u);
    for (std::size_t i = 0; i < ps.size(); ++i)
      if (ps.type[i] == 0) ps.vx[i] = 1, ps.vz[i] = 0, ps.rho[i] = real(rho0);
    // Walls away: a free block.
    std::vector<std::uint8_t> walls(ps.size());
    for (std::size_t i = 0; i < ps.size(); ++i) walls[i] = ps.type[i] != 0;
    ps.eraseFlagged(walls);
    before = interiorDisorder(ps, 2);
    auto scheme = Scheme::create(s);
    scheme->initialise(ps);
    double t = 0;
    for (int n = 0; n < 60; ++n) {
      const double dt = scheme->stableDeltaT();
      scheme->step(ps, t, dt);
      t += dt;
    }
    after[on] = interiorDisorder(ps, 2);
  }
  EXPECT_GT(before, 0.05) << "the jitter gives a measurable grad C";
  EXPECT_GT(after[0], 0.8 * before) << "without shifting the disorder stays";
  EXPECT_LT(after[1], 0.5 * before) << "with shifting it is evened out";
}

// Dictionary errors name the key and the valid choices.
TEST(Shifting, ReadsAndRejects) {
  auto read = [](const std::string& text) {
    const Dictionary d = Dictionary::parse(text, "constant/sphProperties");
    return readSchemeSettings(d, PhysicalProperties{}, 3, dx, 0.5);
  };
  const std::string base = "c0 20;\n";
  EXPECT_EQ(read(base).shifting, ShiftingType::none);
  const SchemeSettings f = read(base + "shifting fickian;\n");
  EXPECT_EQ(f.shifting, ShiftingType::fickian);
  EXPECT_DOUBLE_EQ(f.shiftingThreshold(), 2.75);
  const SchemeSettings g = read(base + "shifting { type fickian; coefficient 1; freeSurface 2.5; }\n");
  EXPECT_DOUBLE_EQ(g.shiftingCoefficient, 1);
  EXPECT_DOUBLE_EQ(g.shiftingThreshold(), 2.5);
  EXPECT_EQ(f.combinationName(), read(base).combinationName()) << "a run-time choice";
  auto message = [&](const std::string& text) {
    try {
      read(base + text);
    } catch (const std::exception& e) {
      return std::string(e.what());
    }
    return std::string();
  };
  EXPECT_NE(message("shifting lind;\n").find("valid: none fickian"), std::string::npos)
      << message("shifting lind;\n");
  EXPECT_NE(message("shifting { type fickian; freeSurface 4; }\n").find("freeSurface"), std::string::npos);
  EXPECT_NE(message("shifting { type none; coefficient 2; }\n").find("only with type fickian"),
            std::string::npos);
  EXPECT_NE(message("shifting { type fickian; coefficient -1; }\n").find("coefficient"), std::string::npos);
}
