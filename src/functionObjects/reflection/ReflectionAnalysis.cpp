#include "functionObjects/reflection/ReflectionAnalysis.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <sstream>
#include <unsupported/Eigen/FFT>

#include "core/Error.hpp"
#include "waves/Dispersion.hpp"

namespace sph::reflection {

namespace {

constexpr double pi = std::numbers::pi;
constexpr double excludedEnergyWarning = 0.05;  // warn when more of the band's energy is dropped
constexpr double singularPivot = 1e-6;          // of the harmonic fit, relative to the sample count
const Complex I(0, 1);

double omegaOf(double f) { return 2 * pi * f; }

// The largest m <= n with no prime factor above 5, so the FFT is O(m log m) (a prime length
// would cost O(m^2)); 5-smooth numbers are dense, the record loses under 1 % above 1000 samples.
std::size_t smoothLength(std::size_t n) {
  for (std::size_t m = n; m > 1; --m) {
    std::size_t r = m;
    for (const std::size_t p : {2, 3, 5})
      while (r % p == 0) r /= p;
    if (r == 1) return m;
  }
  return n;
}

void checkInput(const Settings& s, const std::vector<double>& t,
                const std::vector<std::vector<double>>& eta) {
  const std::size_t need = s.method == Method::GodaSuzuki ? 2 : 3;
  if (s.method == Method::GodaSuzuki ? s.x.size() != 2 : s.x.size() < 3)
    throw FatalError(std::string("reflection: ") + methodName(s.method) + " needs " +
                     (need == 2 ? "exactly 2" : "at least 3") + " gauges (got " + std::to_string(s.x.size()) +
                     ")");
  if (eta.size() != s.x.size())
    throw FatalError("reflection: " + std::to_string(eta.size()) + " records for " +
                     std::to_string(s.x.size()) + " gauges");
  for (const auto& e : eta)
    if (e.size() != t.size()) throw FatalError("reflection: a record's length differs from the times'");
  if (t.size() < 8) throw FatalError("reflection: too few samples (" + std::to_string(t.size()) + ")");
  if (!(s.depth > 0)) throw FatalError("reflection: the depth must be > 0");
}

Split separate(const Settings& s, const std::vector<Complex>& b, double k) {
  return s.method == Method::GodaSuzuki ? godaSuzuki(b[0], b[1], k, s.x[0], s.x[1]) : mansardFunke(b, s.x, k);
}

void finishResult(Result& r) {
  r.hi = 2 * std::sqrt(2 * r.ei);
  r.hr = 2 * std::sqrt(2 * r.er);
  r.kr = r.ei > 0 ? std::sqrt(r.er / r.ei) : 0;
}

}  // namespace

const char* methodName(Method m) { return m == Method::GodaSuzuki ? "GodaSuzuki" : "MansardFunke"; }

Split godaSuzuki(Complex b1, Complex b2, double k, double x1, double x2) {
  const Complex den = 2.0 * I * std::sin(k * (x2 - x1));
  return {(b1 * std::exp(I * k * x2) - b2 * std::exp(I * k * x1)) / den,
          (b2 * std::exp(-I * k * x1) - b1 * std::exp(-I * k * x2)) / den};
}

// [N, S; conj(S), N] [Z_I; Z_R] = [sum B e^{ikx}; sum B e^{-ikx}], S = sum e^{2ikx}.
Split mansardFunke(const std::vector<Complex>& b, const std::vector<double>& x, double k) {
  const double n = double(x.size());
  Complex s = 0, ri = 0, rr = 0;
  for (std::size_t p = 0; p < x.size(); ++p) {
    s += std::exp(2.0 * I * k * x[p]);
    ri += b[p] * std::exp(I * k * x[p]);
    rr += b[p] * std::exp(-I * k * x[p]);
  }
  const double det = n * n - std::norm(s);
  return {(n * ri - s * rr) / det, (n * rr - std::conj(s) * ri) / det};
}

double conditioning(double k, const std::vector<double>& x) {
  const double n = double(x.size());
  Complex s = 0;
  for (const double xp : x) s += std::exp(2.0 * I * k * xp);
  return std::sqrt(std::max(0.0, n * n - std::norm(s))) / n;
}

// Normal equations of [1, cos wt, sin wt] (times shifted to the record's start for conditioning).
Complex harmonicAmplitude(const std::vector<double>& t, const std::vector<double>& eta, double omega) {
  double m[3][3] = {}, r[3] = {};
  for (std::size_t i = 0; i < t.size(); ++i) {
    const double f[3] = {1, std::cos(omega * t[i]), std::sin(omega * t[i])};
    for (int a = 0; a < 3; ++a) {
      r[a] += f[a] * eta[i];
      for (int c = 0; c < 3; ++c) m[a][c] += f[a] * f[c];
    }
  }
  // Gaussian elimination with partial pivoting (3x3).
  int idx[3] = {0, 1, 2};
  for (int col = 0; col < 3; ++col) {
    int piv = col;
    for (int row = col + 1; row < 3; ++row)
      if (std::abs(m[idx[row]][col]) > std::abs(m[idx[piv]][col])) piv = row;
    std::swap(idx[col], idx[piv]);
    const double d = m[idx[col]][col];
    // Pivots are ~n/2 for samples spread over the periods; ~0 when every sample falls on the
    // same phases (e.g. two samples a period, at the zeros of sin).
    if (!(std::abs(d) > singularPivot * double(t.size())))
      throw FatalError("reflection: the samples cannot resolve the frequency " +
                       std::to_string(omega / (2 * pi)) +
                       " Hz (too few samples a period, or all at the same phases)");
    for (int row = col + 1; row < 3; ++row) {
      const double f = m[idx[row]][col] / d;
      for (int c = col; c < 3; ++c) m[idx[row]][c] -= f * m[idx[col]][c];
      r[idx[row]] -= f * r[idx[col]];
    }
  }
  double c[3];
  for (int row = 2; row >= 0; --row) {
    double v = r[idx[row]];
    for (int k = row + 1; k < 3; ++k) v -= m[idx[row]][k] * c[k];
    c[row] = v / m[idx[row]][row];
  }
  // eta = A cos + B sin = Re{(A - iB) e^{iwt}}
  return {c[1], -c[2]};
}

Spectra spectra(const std::vector<double>& t, const std::vector<std::vector<double>>& eta, double dt) {
  Spectra out;
  if (t.size() < 2) return out;
  if (!(dt > 0)) {
    std::vector<double> steps(t.size() - 1);
    for (std::size_t i = 0; i + 1 < t.size(); ++i) steps[i] = t[i + 1] - t[i];
    std::nth_element(steps.begin(), steps.begin() + long(steps.size() / 2), steps.end());
    dt = steps[steps.size() / 2];
  }
  if (!(dt > 0)) throw FatalError("reflection: the sample times do not increase");
  out.dt = dt;
  const std::size_t n = smoothLength(std::size_t(std::floor((t.back() - t.front()) / dt * (1 + 1e-12))) + 1);
  Eigen::FFT<double> fft;
  std::vector<double> u(n);
  std::vector<Complex> spec;
  for (std::size_t m = 1; m < (n + 1) / 2; ++m) out.frequency.push_back(double(m) / (double(n) * dt));
  for (const auto& e : eta) {
    std::size_t j = 0;
    for (std::size_t i = 0; i < n; ++i) {  // linear interpolation
      const double ti = t.front() + double(i) * dt;
      while (j + 2 < t.size() && t[j + 1] < ti) ++j;
      const double w = t[j + 1] > t[j] ? std::clamp((ti - t[j]) / (t[j + 1] - t[j]), 0.0, 1.0) : 0.0;
      u[i] = (1 - w) * e[j] + w * e[j + 1];
    }
    fft.fwd(spec, u);
    std::vector<Complex> b(out.frequency.size());
    // eta_i = (1/n) sum X_m e^{2 pi i m i/n}: a real component of frequency m is 2 X_m / n.
    for (std::size_t m = 1; m <= b.size(); ++m) b[m - 1] = 2.0 * spec[m] / double(n);
    out.b.push_back(std::move(b));
  }
  return out;
}

std::string spacingProblem(const Settings& s, double frequency, bool& fatal) {
  fatal = false;
  const double k = waves::wavenumber(omegaOf(frequency), s.depth, s.g), L = 2 * pi / k;
  const double c = conditioning(k, s.x);
  std::ostringstream os;
  os.precision(3);
  if (c < minConditioning) {
    fatal = true;
    os << "the gauges cannot separate incident and reflected waves at f = " << frequency << " Hz (L = " << L
       << " m): conditioning " << c << " < " << minConditioning;
    if (s.x.size() == 2)
      os << "; the spacing dl = " << s.x[1] - s.x[0] << " m is " << (s.x[1] - s.x[0]) / L
         << " L, too near a multiple of L/2 (Goda & Suzuki: use 0.05 < dl/L < 0.45)";
    else
      os << " (Mansard & Funke: e.g. x12 = L/10, L/6 < x13 < L/3)";
  } else if (s.x.size() == 2 && std::abs(s.x[1] - s.x[0]) / L > 0.5) {
    os << "the spacing dl = " << std::abs(s.x[1] - s.x[0]) / L
       << " L lies beyond Goda & Suzuki's range 0.05 < dl/L < 0.45 (resolved, but more sensitive to noise)";
  }
  return os.str();
}

Result analyse(const Settings& s, const std::vector<double>& t, const std::vector<std::vector<double>>& eta) {
  checkInput(s, t, eta);
  Result r;
  if (s.frequency) {
    bool fatal = false;
    const std::string problem = spacingProblem(s, *s.frequency, fatal);
    if (fatal) throw FatalError("reflection: " + problem);
    if (!problem.empty()) r.warnings.push_back(problem);
    const double w = omegaOf(*s.frequency), k = waves::wavenumber(w, s.depth, s.g);
    if (t.back() - t.front() < 1 / *s.frequency)
      throw FatalError("reflection: the record (" + std::to_string(t.back() - t.front()) +
                       " s) is shorter than one period (" + std::to_string(1 / *s.frequency) + " s)");
    std::vector<Complex> b;
    for (const auto& e : eta) b.push_back(harmonicAmplitude(t, e, w));
    const Split z = separate(s, b, k);
    r.ei = std::norm(z.incident) / 2;
    r.er = std::norm(z.reflected) / 2;
    r.bins = 1;
    r.worstConditioning = conditioning(k, s.x);
    finishResult(r);
    return r;
  }
  const Spectra sp = spectra(t, eta);
  double total = 0, dropped = 0;
  std::vector<Complex> b(eta.size());
  for (std::size_t m = 0; m < sp.frequency.size(); ++m) {
    const double f = sp.frequency[m];
    if (f < s.fMin || f > s.fMax) continue;
    double e = 0;
    for (std::size_t p = 0; p < b.size(); ++p) {
      b[p] = sp.b[p][m];
      e += std::norm(b[p]) / 2 / double(b.size());
    }
    total += e;
    const double k = waves::wavenumber(omegaOf(f), s.depth, s.g), c = conditioning(k, s.x);
    if (c < minConditioning) {
      ++r.excludedBins;
      dropped += e;
      continue;
    }
    const Split z = separate(s, b, k);
    r.ei += std::norm(z.incident) / 2;
    r.er += std::norm(z.reflected) / 2;
    r.worstConditioning = std::min(r.worstConditioning, c);
    ++r.bins;
  }
  if (r.bins == 0) {
    std::ostringstream os;
    os << "reflection: no frequency of the band (" << s.fMin << " " << s.fMax << ") Hz is resolved: "
       << (r.excludedBins ? "the gauges are spaced near multiples of L/2 for all of them"
                          : "the record is too short for the band");
    throw FatalError(os.str());
  }
  r.excludedEnergy = total > 0 ? dropped / total : 0;
  if (r.excludedEnergy > excludedEnergyWarning) {
    std::ostringstream os;
    os.precision(3);
    os << r.excludedEnergy * 100 << " % of the band's energy lies at frequencies the gauges cannot resolve ("
       << r.excludedBins << " bins near dl = n L/2): left out of E_I and E_R";
    r.warnings.push_back(os.str());
  }
  finishResult(r);
  return r;
}

}  // namespace sph::reflection
