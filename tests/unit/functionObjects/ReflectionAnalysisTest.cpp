// Incident/reflected separation (formulas.md (d)): Goda & Suzuki (two gauges) and Mansard &
// Funke (three) on synthetic records with known incident and reflected waves; the singular
// spacings dl = n L/2 are refused.
#include <gtest/gtest.h>

#include <cmath>
#include <iostream>
#include <numbers>
#include <random>

#include "core/Error.hpp"
#include "functionObjects/reflection/ReflectionAnalysis.hpp"
#include "waves/Dispersion.hpp"

using namespace sph::reflection;
namespace waves = sph::waves;

namespace {

constexpr double pi = std::numbers::pi;

struct Component {
  double f, aI, aR, phiI = 0, phiR = 0;
};

// eta_p(t) = sum aI cos(wt - k x_p + phiI) + aR cos(wt + k x_p + phiR) + N(0, noise).
std::vector<std::vector<double>> records(const std::vector<Component>& waves, const std::vector<double>& x,
                                         const std::vector<double>& t, double depth, double noise,
                                         unsigned seed = 7) {
  std::mt19937 rng(seed);
  std::normal_distribution<double> n(0.0, noise);
  std::vector<std::vector<double>> eta(x.size(), std::vector<double>(t.size(), 0.0));
  for (const Component& c : waves) {
    const double w = 2 * pi * c.f, k = waves::wavenumber(w, depth);
    for (std::size_t p = 0; p < x.size(); ++p)
      for (std::size_t i = 0; i < t.size(); ++i)
        eta[p][i] +=
            c.aI * std::cos(w * t[i] - k * x[p] + c.phiI) + c.aR * std::cos(w * t[i] + k * x[p] + c.phiR);
  }
  if (noise > 0)
    for (auto& e : eta)
      for (double& v : e) v += n(rng);
  return eta;
}

std::vector<double> uniformTimes(double t0, double dt, std::size_t n) {
  std::vector<double> t(n);
  for (std::size_t i = 0; i < n; ++i) t[i] = t0 + double(i) * dt;
  return t;
}

Settings settings(Method m, const std::vector<double>& x, double depth) {
  Settings s;
  s.method = m;
  s.x = x;
  s.depth = depth;
  return s;
}

}  // namespace

// formulas.md (d) check: T = 1.5, d = 0.6, a_I = 0.05, a_R = 0.015, gauges 0, 0.10 L, 0.25 L:
// both methods return a_I, a_R and K_R = 0.3 to 1e-14.
TEST(ReflectionAnalysis, CheckValueExactAmplitudes) {
  const double d = 0.6, k = waves::wavenumberFromPeriod(1.5, d), L = 2 * pi / k;
  const std::vector<double> x = {0, 0.10 * L, 0.25 * L};
  const Complex zi = std::polar(0.05, 0.3), zr = std::polar(0.015, -1.1);
  std::vector<Complex> b;
  for (const double xp : x)
    b.push_back(zi * std::exp(Complex(0, -k * xp)) + zr * std::exp(Complex(0, k * xp)));
  const Split g = godaSuzuki(b[0], b[1], k, x[0], x[1]);
  const Split m = mansardFunke(b, x, k);
  for (const Split& s : {g, m}) {
    EXPECT_NEAR(std::abs(s.incident), 0.05, 1e-14);
    EXPECT_NEAR(std::abs(s.reflected), 0.015, 1e-14);
    EXPECT_NEAR(std::abs(s.reflected) / std::abs(s.incident), 0.3, 1e-13);
    EXPECT_NEAR(std::abs(s.incident - zi), 0.0, 1e-14);  // phases too
  }
  // Two gauges: conditioning |sin k dl|; three: sqrt(det)/N with det from formulas.md.
  EXPECT_NEAR(conditioning(k, {0, 0.1 * L}), std::sin(0.2 * pi), 1e-14);
  const double det = 4 * (std::pow(std::sin(k * x[1]), 2) + std::pow(std::sin(k * x[2]), 2) +
                          std::pow(std::sin(k * (x[2] - x[1])), 2));
  EXPECT_NEAR(conditioning(k, x), std::sqrt(det) / 3, 1e-14);
}

// Regular waves with noise, a non-integer number of periods, jittered sampling times (as a
// solver with an adaptive step writes them) and the incident wave's bound second harmonic:
// K_R within 0.01 for both methods (the fit at f = 1/T).
TEST(ReflectionAnalysis, RegularWaveWithNoise) {
  const double d = 0.5, T = 1.2, H = 0.12, kr = 0.2;
  const double k = waves::wavenumberFromPeriod(T, d), L = 2 * pi / k;
  const std::vector<double> x = {4.0, 4.0 + 0.12 * L, 4.0 + 0.3 * L};
  std::mt19937 rng(3);
  std::uniform_real_distribution<double> jitter(0.6, 1.4);
  std::vector<double> t = {10.0};
  while (t.back() < 10.0 + 23.37 * T) t.push_back(t.back() + 0.01 * jitter(rng));
  auto eta = records({{1 / T, H / 2, kr * H / 2, 0.4, 2.0}, {2 / T, 0.006, 0.0, 0.8, 0}}, x, t, d, 0.004);
  for (const Method m : {Method::GodaSuzuki, Method::MansardFunke}) {
    Settings s = settings(m, m == Method::GodaSuzuki ? std::vector<double>{x[0], x[1]} : x, d);
    s.frequency = 1 / T;
    const Result r =
        analyse(s, t, m == Method::GodaSuzuki ? std::vector<std::vector<double>>{eta[0], eta[1]} : eta);
    std::cout << "[ regular ] " << methodName(m) << ": Hi " << r.hi << " Hr " << r.hr << " K_R " << r.kr
              << " (error " << r.kr - kr << ")\n";
    EXPECT_NEAR(r.kr, kr, 0.01) << methodName(m);
    EXPECT_NEAR(r.hi / H, 1.0, 0.01) << methodName(m);
    EXPECT_TRUE(r.warnings.empty());
  }
}

// Bichromatic waves with different reflection at each frequency, on the DFT bins, with noise:
// the band value sqrt(E_R/E_I) within 0.01 for both methods.
TEST(ReflectionAnalysis, BichromaticBand) {
  const double d = 0.6, dt = 0.02;
  const std::size_t n = 3000;  // 60 s: bins every 1/60 Hz
  const auto t = uniformTimes(0.0, dt, n);
  const std::vector<Component> waves = {{48.0 / 60, 0.04, 0.012, 0.1, 1.3},
                                        {57.0 / 60, 0.025, 0.0025, 2.0, -0.7}};
  const double expected = std::sqrt((0.012 * 0.012 + 0.0025 * 0.0025) / (0.04 * 0.04 + 0.025 * 0.025));
  const std::vector<double> x = {2.0, 2.35, 2.9};
  const auto eta = records(waves, x, t, d, 0.003);
  for (const Method m : {Method::GodaSuzuki, Method::MansardFunke}) {
    Settings s = settings(m, m == Method::GodaSuzuki ? std::vector<double>{x[0], x[1]} : x, d);
    s.fMin = 0.5, s.fMax = 1.5;
    const Result r =
        analyse(s, t, m == Method::GodaSuzuki ? std::vector<std::vector<double>>{eta[0], eta[1]} : eta);
    std::cout << "[ bichrom ] " << methodName(m) << ": K_R " << r.kr << " (expected " << expected
              << ", error " << r.kr - expected << "), " << r.bins << " bins\n";
    EXPECT_NEAR(r.kr, expected, 0.01) << methodName(m);
    EXPECT_NEAR(r.hi, 2 * std::sqrt(0.04 * 0.04 + 0.025 * 0.025), 0.002);
  }
}

// Irregular waves: 60 components of a JONSWAP-like spectrum (peak 0.8 Hz, gamma 3.3) with
// random phases and K_R = 0.35 at a random reflection phase per frequency, with noise.
TEST(ReflectionAnalysis, IrregularBand) {
  const double d = 0.6, dt = 0.025, duration = 200, kr = 0.35;
  const auto t = uniformTimes(5.0, dt, std::size_t(duration / dt));
  std::mt19937 rng(11);
  std::uniform_real_distribution<double> phase(0, 2 * pi);
  std::vector<Component> waves;
  for (int m = 100; m <= 240; m += 2) {  // 0.5 .. 1.2 Hz
    const double f = m / duration, fp = 0.8, sig = f < fp ? 0.07 : 0.09;
    const double s = std::pow(fp / f, 5) * std::exp(-1.25 * std::pow(fp / f, 4)) *
                     std::pow(3.3, std::exp(-std::pow(f - fp, 2) / (2 * sig * sig * fp * fp)));
    const double a = 0.012 * std::sqrt(s);
    waves.push_back({f, a, kr * a, phase(rng), phase(rng)});
  }
  const std::vector<double> x = {3.0, 3.3, 3.75};
  const auto eta = records(waves, x, t, d, 0.003);
  for (const Method m : {Method::GodaSuzuki, Method::MansardFunke}) {
    Settings s = settings(m, m == Method::GodaSuzuki ? std::vector<double>{x[0], x[1]} : x, d);
    s.fMin = 0.4, s.fMax = 1.4;
    const Result r =
        analyse(s, t, m == Method::GodaSuzuki ? std::vector<std::vector<double>>{eta[0], eta[1]} : eta);
    std::cout << "[ irregul ] " << methodName(m) << ": K_R " << r.kr << " (error " << r.kr - kr << "), "
              << r.bins << " bins, " << r.excludedBins << " excluded\n";
    EXPECT_NEAR(r.kr, kr, 0.01) << methodName(m);
    EXPECT_EQ(r.excludedBins, 0);
  }
}

// dl = L/2 and dl = L: Goda & Suzuki cannot separate the waves; a clear error naming the spacing.
TEST(ReflectionAnalysis, SingularSpacingIsAnError) {
  const double d = 0.5, T = 1.2, L = waves::wavelength(T, d);
  const auto t = uniformTimes(0.0, 0.01, 2400);
  for (const double frac : {0.5, 1.0, 0.52}) {
    const std::vector<double> x = {1.0, 1.0 + frac * L};
    Settings s = settings(Method::GodaSuzuki, x, d);
    s.frequency = 1 / T;
    const auto eta = records({{1 / T, 0.05, 0.01}}, x, t, d, 0.0);
    try {
      analyse(s, t, eta);
      ADD_FAILURE() << "no error at dl = " << frac << " L";
    } catch (const sph::FatalError& e) {
      EXPECT_NE(std::string(e.what()).find("multiple of L/2"), std::string::npos) << e.what();
    }
  }
  // Three gauges at 0, L/2, L: Mansard & Funke is singular too.
  const std::vector<double> x = {0, 0.5 * L, L};
  Settings s = settings(Method::MansardFunke, x, d);
  s.frequency = 1 / T;
  EXPECT_THROW(analyse(s, t, records({{1 / T, 0.05, 0.01}}, x, t, d, 0.0)), sph::FatalError);
  EXPECT_NEAR(conditioning(2 * pi / L, x), 0.0, 1e-7);
}

// Beyond the first lobe (dl = 0.7 L) the frequency is resolved, with a warning.
TEST(ReflectionAnalysis, SpacingBeyondHalfAWavelengthWarns) {
  const double d = 0.5, T = 1.2, L = waves::wavelength(T, d);
  const std::vector<double> x = {1.0, 1.0 + 0.7 * L};
  const auto t = uniformTimes(0.0, 0.01, 2400);
  Settings s = settings(Method::GodaSuzuki, x, d);
  s.frequency = 1 / T;
  const Result r = analyse(s, t, records({{1 / T, 0.05, 0.01}}, x, t, d, 0.0));
  EXPECT_NEAR(r.kr, 0.2, 1e-6);
  ASSERT_EQ(r.warnings.size(), 1u);
  EXPECT_NE(r.warnings[0].find("0.05 < dl/L < 0.45"), std::string::npos);
}

// A band containing a singular frequency: its bins are left out and, when they hold energy,
// a warning says how much; a band with no resolved bin is an error.
TEST(ReflectionAnalysis, BandDropsUnresolvedFrequencies) {
  const double d = 0.6, dt = 0.02;
  const auto t = uniformTimes(0.0, dt, 3000);
  const double f1 = 48.0 / 60, f2 = 57.0 / 60;
  const double L2 = 2 * pi / waves::wavenumber(2 * pi * f2, d);
  const std::vector<double> x = {0.0, 0.5 * L2};  // singular at f2, dl/L = 0.38 at f1
  const auto eta = records({{f1, 0.04, 0.012}, {f2, 0.04, 0.004}}, x, t, d, 0.0);
  Settings s = settings(Method::GodaSuzuki, x, d);
  s.fMin = 0.5, s.fMax = 1.5;
  const Result r = analyse(s, t, eta);
  EXPECT_GT(r.excludedBins, 0);
  EXPECT_NEAR(r.excludedEnergy, 0.5, 0.1);
  EXPECT_NEAR(r.kr, 0.3, 0.01);  // only f1 is left
  ASSERT_FALSE(r.warnings.empty());
  s.fMin = f2 - 0.005, s.fMax = f2 + 0.005;
  EXPECT_THROW(analyse(s, t, eta), sph::FatalError);
}

// The DFT gives a bin's sinusoid its complex amplitude and ignores the mean.
TEST(ReflectionAnalysis, SpectraAmplitude) {
  const double dt = 0.05;
  const std::size_t n = 400;
  const auto t = uniformTimes(0.0, dt, n);
  std::vector<double> e(n);
  for (std::size_t i = 0; i < n; ++i) e[i] = 0.3 + 0.02 * std::cos(2 * pi * 7 / (n * dt) * t[i] + 0.5);
  const Spectra sp = spectra(t, {e});
  ASSERT_GT(sp.frequency.size(), 7u);
  EXPECT_NEAR(sp.frequency[6], 7 / (n * dt), 1e-12);
  EXPECT_NEAR(std::abs(sp.b[0][6] - std::polar(0.02, 0.5)), 0.0, 1e-12);
  EXPECT_NEAR(std::abs(sp.b[0][5]), 0.0, 1e-12);
  EXPECT_NEAR(std::abs(harmonicAmplitude(t, e, 2 * pi * 7 / (n * dt)) - std::polar(0.02, 0.5)), 0.0, 1e-12);
}

TEST(ReflectionAnalysis, WrongGaugeCountIsAnError) {
  const auto t = uniformTimes(0.0, 0.01, 100);
  Settings s = settings(Method::MansardFunke, {0, 0.3}, 0.5);
  s.frequency = 1.0;
  EXPECT_THROW(analyse(s, t, {t, t}), sph::FatalError);
  s = settings(Method::GodaSuzuki, {0, 0.3, 0.5}, 0.5);
  s.frequency = 1.0;
  EXPECT_THROW(analyse(s, t, {t, t, t}), sph::FatalError);
}

// Samples the fit cannot use: two a period at the zeros of sin, or a record shorter than a
// period, are errors, not amplitudes.
TEST(ReflectionAnalysis, UnresolvedSamplingIsAnError) {
  const double d = 0.5, L = waves::wavelength(1.0, d);
  const std::vector<double> x = {0.0, 0.2 * L};
  Settings s = settings(Method::GodaSuzuki, x, d);
  s.frequency = 1.0;
  const auto nyquist = uniformTimes(0.0, 0.5, 11);
  EXPECT_THROW(analyse(s, nyquist, records({{1.0, 0.05, 0.01}}, x, nyquist, d, 0.0)), sph::FatalError);
  const auto brief = uniformTimes(0.0, 0.01, 80);
  EXPECT_THROW(analyse(s, brief, records({{1.0, 0.05, 0.01}}, x, brief, d, 0.0)), sph::FatalError);
  const auto fine = uniformTimes(0.0, 0.3, 40);  // 3.3 samples a period, drifting phases: fine
  EXPECT_NEAR(analyse(s, fine, records({{1.0, 0.05, 0.01}}, x, fine, d, 0.0)).kr, 0.2, 1e-9);
}

// A prime sample count (200003) is trimmed to a 5-smooth length: fast, and the result holds.
TEST(ReflectionAnalysis, LongRecordOfPrimeLength) {
  const double d = 0.6, dt = 0.001;
  const auto t = uniformTimes(0.0, dt, 200003);
  const std::vector<double> x = {2.0, 2.35};
  const auto eta = records({{0.8, 0.04, 0.012}}, x, t, d, 0.0);
  const Spectra sp = spectra(t, eta);
  EXPECT_EQ(sp.frequency.size(), (200000u + 1) / 2 - 1);  // 200000 = 2^6 5^5
  Settings s = settings(Method::GodaSuzuki, x, d);
  s.fMin = 0.5, s.fMax = 1.2;
  EXPECT_NEAR(analyse(s, t, eta).kr, 0.3, 0.01);
}
