#pragma once
// Separation of incident and reflected waves from wave-gauge records (formulas.md (d)), as pure
// functions. Per frequency, with B_p the complex amplitude of gauge p at x_p
// (eta_p(t) = Re{B_p e^{i omega t}}) and eta = Re{[Z_I e^{-ikx} + Z_R e^{ikx}] e^{i omega t}}
// (the incident wave travels towards +x):
//   Goda & Suzuki (1976), two gauges:  Z_I = (B1 e^{ik x2} - B2 e^{ik x1}) / (2i sin k dl),
//                                       Z_R = (B2 e^{-ik x1} - B1 e^{-ik x2}) / (2i sin k dl);
//   Mansard & Funke (1980), N >= 3 gauges: the least-squares solution of the 2x2 system.
// Conditioning (both methods): sqrt(det)/N with det = N^2 - |sum_p e^{2ik x_p}|^2, which is
// |sin k dl| for two gauges; 0 where the gauges cannot separate the waves (dl = n L/2).
// Heights: H = 2 sqrt(2 E), E = sum |Z|^2/2 over the analysed frequencies: the height of a
// regular wave (for a spectrum, Hm0 = 4 sqrt(E) = sqrt(2) H); K_R = sqrt(E_R / E_I).
#include <complex>
#include <limits>
#include <optional>
#include <string>
#include <vector>

namespace sph::reflection {

using Complex = std::complex<double>;

enum class Method { GodaSuzuki, MansardFunke };
const char* methodName(Method m);  // "GodaSuzuki" | "MansardFunke"

struct Split {
  Complex incident, reflected;  // Z_I, Z_R
};

Split godaSuzuki(Complex b1, Complex b2, double k, double x1, double x2);
Split mansardFunke(const std::vector<Complex>& b, const std::vector<double>& x, double k);
// sqrt(det)/N in [0, 1] (1: best).
double conditioning(double k, const std::vector<double>& x);

// Below this conditioning a frequency is not resolved: sin(0.1 pi), so for two gauges the
// Goda & Suzuki range 0.05 < dl/L < 0.45 (and its repeats beyond L/2).
inline const double minConditioning = 0.30901699437494745;

// Least-squares fit of eta(t) = m + Re{B e^{i omega t}} to samples at any times: B.
Complex harmonicAmplitude(const std::vector<double>& t, const std::vector<double>& eta, double omega);

// Spectra of several records sampled at the times t: linear resampling onto a uniform grid of
// step dt (dt = 0: the median sampling interval) from t.front(), then a DFT per record. The
// grid holds the largest count n <= (t.back() - t.front())/dt + 1 whose prime factors are 2, 3
// and 5 (the end of the record is dropped), so the FFT stays fast.
// b[gauge][m] is the complex amplitude B of frequency[m] = m / (n dt), m = 1 .. n/2 - 1.
struct Spectra {
  std::vector<double> frequency;
  std::vector<std::vector<Complex>> b;
  double dt = 0;
};
Spectra spectra(const std::vector<double>& t, const std::vector<std::vector<double>>& eta, double dt = 0);

struct Settings {
  Method method = Method::GodaSuzuki;
  std::vector<double> x;  // gauge positions along the incident direction [m]
  double depth = 0, g = 9.81;
  std::optional<double> frequency;  // regular waves: only this frequency [Hz] (harmonicAmplitude)
  // else: the DFT bins in this band, each separated at its own k. A regular wave between two
  // bins leaks into its neighbours, separated at their (wrong) k: K_R = 0.2 came out 0.217-0.221
  // over 20.5 periods, exact over whole periods; use `frequency` for regular waves.
  double fMin = 0, fMax = std::numeric_limits<double>::infinity();
};

struct Result {
  double hi = 0, hr = 0, kr = 0;   // incident and reflected heights [m], K_R
  double ei = 0, er = 0;           // energies sum |Z|^2 / 2 [m2]
  int bins = 0, excludedBins = 0;  // frequencies analysed / dropped as unresolved
  double excludedEnergy = 0;       // fraction of the mean gauge energy in the band that was dropped
  double worstConditioning = 1;    // of the frequencies analysed
  std::vector<std::string> warnings;
};

// The analysis of eta[gauge][sample] at times t (seconds; increasing) with the settings.
// Throws FatalError when the gauges cannot resolve the frequency (regular) or any frequency of
// the band, or when the input is inconsistent (gauge count for the method, lengths).
Result analyse(const Settings& s, const std::vector<double>& t, const std::vector<std::vector<double>>& eta);

// A message on the gauge spacing for one frequency, empty when it is fine; `fatal` set when it
// is singular (conditioning below minConditioning). For the function object's checks.
std::string spacingProblem(const Settings& s, double frequency, bool& fatal);

}  // namespace sph::reflection
