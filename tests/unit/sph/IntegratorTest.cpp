// Integrators on ODEs with known solutions: independent harmonic oscillators a = -w^2 r
// (observed order of convergence, energy over many periods) and exponential density growth
// D = lambda rho; boundary particles carried by their prescribed velocity.
#include <gtest/gtest.h>
#include <omp.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <numbers>
#include <vector>

#include "sph/integrators/Integrator.hpp"

using namespace sph;

namespace {

constexpr double w = 2 * std::numbers::pi;  // period 1

// The integrators' loops are OpenMP loops; for 3 particles the fork-join would dominate (and the
// arithmetic does not depend on the thread count): run these tests on one thread.
struct ScopedOneThread {
  int saved = omp_get_max_threads();
  ScopedOneThread() { omp_set_num_threads(1); }
  ~ScopedOneThread() { omp_set_num_threads(saved); }
};

struct Init {
  double r[3], v[3];
};
const Init inits[] = {{{1.0, 0.0, -0.5}, {0.0, 0.7, 2.0}},
                      {{-0.3, 0.2, 0.1}, {1.5, 0.0, -0.4}},
                      {{0.05, -0.8, 0.6}, {-2.5, 3.0, 0.0}}};

ParticleStore oscillators() {
  ParticleStore ps;
  std::uint64_t id = 0;
  for (const auto& s : inits)
    ps.push_back(s.r[0], s.r[1], s.r[2], s.v[0], s.v[1], s.v[2], 1000, 0, 1, id++, ParticleType::fluid, 0);
  return ps;
}

// a = -w^2 r, D = lambda rho.
Integrator::Evaluate oscillatorRates(ParticleStore& ps, Rates& rates, double lambda = 0) {
  return [&ps, &rates, lambda](double) {
    rates.resize(ps.size());
    for (std::size_t i = 0; i < ps.size(); ++i) {
      rates.ax[i] = -w * w * ps.x[i];
      rates.ay[i] = -w * w * ps.y[i];
      rates.az[i] = -w * w * ps.z[i];
      rates.drho[i] = lambda * ps.rho[i];
    }
  };
}

std::unique_ptr<Integrator> makeIntegrator(IntegratorType type, int verletSteps) {
  SchemeSettings s;
  s.integrator = type;
  s.verletSteps = verletSteps;
  return Integrator::create(s);
}

// Max error in (w r, v) over particles and components at t = steps dt, relative to the amplitude.
double oscillatorError(IntegratorType type, int verletSteps, int steps, double dt) {
  ParticleStore ps = oscillators();
  Rates rates;
  auto integ = makeIntegrator(type, verletSteps);
  integ->reset(ps);
  const auto eval = oscillatorRates(ps, rates);
  for (int n = 0; n < steps; ++n) integ->step(ps, rates, dt, eval);
  const double t = steps * dt, c = std::cos(w * t), s = std::sin(w * t);
  double err = 0;
  for (std::size_t i = 0; i < ps.size(); ++i) {
    const Init& in = inits[ps.id[i]];
    const double r[3] = {ps.x[i], ps.y[i], ps.z[i]}, v[3] = {ps.vx[i], ps.vy[i], ps.vz[i]};
    for (int d = 0; d < 3; ++d) {
      const double amp = std::hypot(w * in.r[d], in.v[d]);
      if (amp == 0) continue;
      const double re = in.r[d] * c + in.v[d] / w * s, ve = -in.r[d] * w * s + in.v[d] * c;
      err = std::max({err, std::abs(w * (r[d] - re)) / amp, std::abs(v[d] - ve) / amp});
    }
  }
  return err;
}

// Observed orders log2(e(dt) / e(dt/2)) for dt = T/n0, T/2n0, ... at t = tEnd periods.
std::vector<double> observedOrders(IntegratorType type, int verletSteps, int n0, int levels, int tEnd,
                                   const char* label) {
  std::vector<double> e, p;
  for (int l = 0; l < levels; ++l) {
    const int n = n0 << l;
    e.push_back(oscillatorError(type, verletSteps, n * tEnd, 1.0 / n));
  }
  std::printf("[   order  ] %s: errors", label);
  for (double x : e) std::printf(" %.3e", x);
  std::printf("; orders");
  for (std::size_t l = 1; l < e.size(); ++l) {
    p.push_back(std::log2(e[l - 1] / e[l]));
    std::printf(" %.3f", p.back());
  }
  std::printf("\n");
  return p;
}

}  // namespace

// Symplectic (position Verlet, drift-kick-drift; Symplectic.hpp): second order.
TEST(IntegratorSymplectic, OscillatorSecondOrder) {
  const ScopedOneThread oneThread;
  const auto p = observedOrders(IntegratorType::symplectic, 40, 20, 5, 2, "symplectic");
  for (double x : p) EXPECT_NEAR(x, 2.0, 0.05);
  EXPECT_LT(oscillatorError(IntegratorType::symplectic, 40, 320 * 2, 1.0 / 320), 2e-3);
}

// Symplectic: no energy drift. For the harmonic oscillator drift-kick-drift conserves
// E~ = (1 - (w dt)^2/4) v^2/2 + w^2 r^2/2 exactly, so |E/E0 - 1| <= (w dt)^2/4 / (1 - (w dt)^2/4)
// for all time; a non-symplectic second-order scheme (e.g. RK2, |amplification|^2 = 1 + (w dt)^4/4)
// would grow E by a factor ~20 in these 50 000 steps.
TEST(IntegratorSymplectic, EnergyBoundedOverManyPeriods) {
  const ScopedOneThread oneThread;
  const int perPeriod = 50, periods = 1000;
  const double dt = 1.0 / perPeriod, h2 = w * w * dt * dt;
  const double bound = 0.25 * h2 / (1 - 0.25 * h2);
  ParticleStore ps = oscillators();
  Rates rates;
  auto integ = makeIntegrator(IntegratorType::symplectic, 40);
  integ->reset(ps);
  const auto eval = oscillatorRates(ps, rates);
  auto energy = [&](std::size_t i, int d) {
    const double r = d == 0 ? ps.x[i] : d == 1 ? ps.y[i] : ps.z[i];
    const double v = d == 0 ? ps.vx[i] : d == 1 ? ps.vy[i] : ps.vz[i];
    return 0.5 * v * v + 0.5 * w * w * r * r;
  };
  double e0[3][3];
  for (std::size_t i = 0; i < 3; ++i)
    for (int d = 0; d < 3; ++d) e0[i][d] = energy(i, d);
  double worstFirst = 0, worstLast = 0;
  for (int n = 1; n <= perPeriod * periods; ++n) {
    integ->step(ps, rates, dt, eval);
    for (std::size_t i = 0; i < 3; ++i)
      for (int d = 0; d < 3; ++d) {
        const double rel = std::abs(energy(i, d) / e0[i][d] - 1);
        if (n <= perPeriod * 10) worstFirst = std::max(worstFirst, rel);
        if (n > perPeriod * (periods - 10)) worstLast = std::max(worstLast, rel);
      }
  }
  std::printf(
      "[   energy ] symplectic, w dt = %.4f: max |E/E0 - 1| first 10 periods %.4e, last 10 %.4e, bound "
      "%.4e\n",
      std::sqrt(h2), worstFirst, worstLast, bound);
  EXPECT_LE(worstFirst, bound * (1 + 1e-9));
  EXPECT_LE(worstLast, bound * (1 + 1e-9));
  EXPECT_GT(worstLast, 0.5 * bound);  // the oscillation of E is really there (test sees it)
}

// Verlet (Verlet.hpp): v^{n+1} = v^{n-1} + 2 dt a^n, r^{n+1} = r^n + dt v^n + dt^2/2 a^n is
// consistent to second order; its parasitic root (about -(1 - (w dt)^2/2)) is damped. It
// carries two velocity sequences (even and odd n). An Euler step at step n replaces the
// sequence of parity n+1 by v^n + dt a^n, with an O(dt^2) error. Measured and explained:
//  - verletSteps even (default 40): the Euler steps always restart the odd sequence from the
//    exact-to-O(dt^2) even one, so errors do not add up: second order. (Coarse dt, where
//    verletSteps dt is about a period, shows a transition, so the order is asserted only
//    where verletSteps dt << 1 period.)
//  - verletSteps odd (and 1): the restarts alternate parity, each inherits the other
//    sequence's error and adds its own, t / (verletSteps dt) of them: first order,
//    error ~ dt / verletSteps.
TEST(IntegratorVerlet, OscillatorSecondOrderWithoutPeriodicEuler) {
  const ScopedOneThread oneThread;
  const auto p = observedOrders(IntegratorType::verlet, 1 << 30, 20, 5, 2, "verlet, verletSteps = inf");
  for (double x : p) EXPECT_NEAR(x, 2.0, 0.1);
}

TEST(IntegratorVerlet, OscillatorOrderWithPeriodicEuler) {
  const ScopedOneThread oneThread;
  const auto p40 = observedOrders(IntegratorType::verlet, 40, 20, 9, 2, "verlet, verletSteps = 40");
  EXPECT_NEAR(p40[6], 2.0, 0.3);  // dt = T/1280 -> T/2560: 40 dt = T/32 .. T/64
  EXPECT_NEAR(p40[7], 2.0, 0.2);
  const auto p4 = observedOrders(IntegratorType::verlet, 4, 20, 6, 2, "verlet, verletSteps = 4");
  for (std::size_t l = 2; l < p4.size(); ++l) EXPECT_NEAR(p4[l], 2.0, 0.3);
  const auto p41 = observedOrders(IntegratorType::verlet, 41, 20, 9, 2, "verlet, verletSteps = 41");
  EXPECT_NEAR(p41[7], 1.0, 0.1);
  const auto p1 = observedOrders(IntegratorType::verlet, 1, 20, 6, 2, "verlet, verletSteps = 1");
  for (std::size_t l = 2; l < p1.size(); ++l) EXPECT_NEAR(p1[l], 1.0, 0.15);
  // Odd verletSteps is the less accurate at small dt: error ~ dt / 41 against ~ dt^2 (8.5x here).
  EXPECT_GT(oscillatorError(IntegratorType::verlet, 41, 5120, 1.0 / 2560),
            5 * oscillatorError(IntegratorType::verlet, 40, 5120, 1.0 / 2560));
}

// drho/dt = lambda rho: symplectic's rho (2 - eps)/(2 + eps) is the (1,1) Pade approximant of
// exp(lambda dt), Verlet's leapfrog rho^{n-1} + 2 dt D^n is second order (lambda > 0: its
// parasitic root -(1 - lambda dt) decays), up to the Euler steps.
TEST(IntegratorDensity, ExponentialGrowthOrder) {
  const ScopedOneThread oneThread;
  const double lambda = 0.1;
  for (auto [type, steps] : {std::pair{IntegratorType::symplectic, 40}, {IntegratorType::verlet, 1 << 30}}) {
    std::vector<double> e;
    for (int n : {20, 40, 80, 160}) {
      ParticleStore ps = oscillators();
      Rates rates;
      auto integ = makeIntegrator(type, steps);
      integ->reset(ps);
      const auto eval = oscillatorRates(ps, rates, lambda);
      for (int k = 0; k < 2 * n; ++k) integ->step(ps, rates, 1.0 / n, eval);
      double err = 0;
      for (std::size_t i = 0; i < ps.size(); ++i)
        err = std::max(err, std::abs(ps.rho[i] / (1000 * std::exp(2 * lambda)) - 1));
      e.push_back(err);
    }
    for (std::size_t l = 1; l < e.size(); ++l)
      EXPECT_NEAR(std::log2(e[l - 1] / e[l]), 2.0, 0.1) << toName(type);
  }
}

// Boundary particles (types 1-3) move with their stored velocity, ignore a, and their
// density follows continuity clamped at rho0 from below (Integrator.hpp).
TEST(IntegratorBoundary, PrescribedVelocityAndDensityClamp) {
  const ScopedOneThread oneThread;
  for (auto type : {IntegratorType::symplectic, IntegratorType::verlet}) {
    ParticleStore ps;
    ps.push_back(0.5, 0.0, 0.1, 0.3, 0.0, -0.2, 1000.5, 0, 1, 0, ParticleType::paddle, 0);
    ps.push_back(0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 1001.0, 0, 1, 1, ParticleType::wall, 0);
    Rates rates;
    auto integ = makeIntegrator(type, 40);
    integ->reset(ps);
    const auto eval = [&](double) {
      rates.resize(ps.size());
      for (std::size_t i = 0; i < ps.size(); ++i) {
        rates.ax[i] = rates.ay[i] = rates.az[i] = 100;
        rates.drho[i] = -50;  // would take rho below rho0 within 0.02 s
      }
    };
    const double dt = 1e-3;
    for (int n = 0; n < 100; ++n) integ->step(ps, rates, dt, eval);
    EXPECT_NEAR(ps.x[0], 0.5 + 0.3 * 0.1, 1e-12) << toName(type);
    EXPECT_NEAR(ps.z[0], 0.1 - 0.2 * 0.1, 1e-12) << toName(type);
    EXPECT_EQ(ps.vx[0], 0.3);
    EXPECT_EQ(ps.x[1], 0.0);
    EXPECT_EQ(ps.vz[1], 0.0);
    EXPECT_EQ(ps.rho[0], 1000.0) << toName(type);
    EXPECT_EQ(ps.rho[1], 1000.0) << toName(type);
  }
}
