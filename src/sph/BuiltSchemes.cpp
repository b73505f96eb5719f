// The curated list of compiled pair-loop combinations (DESIGN §9, tier 2): one line each.
// Full 512-bit vectors for the pair loops on AVX-512 (GCC's default tuning uses 256 bits);
// before any include so that everything inlined into the loops shares the option.
#if defined(__GNUC__) && !defined(__clang__) && defined(__AVX512F__)
#pragma GCC target("prefer-vector-width=512")
#endif
#include "sph/BuiltSchemes.hpp"

#include <functional>
#include <string>
#include <type_traits>
#include <utility>

#include "sph/Interactions.hpp"
#include "sph/densityDiffusion/Antuono.hpp"
#include "sph/densityDiffusion/Fourtakas.hpp"
#include "sph/densityDiffusion/MolteniColagrossi.hpp"
#include "sph/densityDiffusion/NoDensityDiffusion.hpp"
#include "sph/kernelCorrection/CSPM.hpp"
#include "sph/kernelCorrection/NoKernelCorrection.hpp"
#include "sph/kernelCorrection/SymmetricCSPM.hpp"
#include "sph/kernels/CubicSpline.hpp"
#include "sph/kernels/WendlandC2.hpp"
#include "sph/turbulence/NoTurbulence.hpp"
#include "sph/turbulence/SPS.hpp"
#include "sph/viscosity/ArtificialViscosity.hpp"
#include "sph/viscosity/LaminarViscosity.hpp"

namespace sph {

namespace {

using Factory = std::function<std::unique_ptr<ForceModel>(const PairParams&)>;

// Named as SchemeSettings::combinationName(): "2D WendlandC2 laminar none single [CSPM] [SPS]".
template <int Dim, template <int, class> class K, template <class> class V, template <class> class D, class T,
          class C = NoKernelCorrection, class S = NoTurbulence>
std::pair<std::string, Factory> entry() {
  std::string name = std::to_string(Dim) + "D " + K<Dim, T>::name + ' ' + V<T>::name + ' ' + D<T>::name +
                     ' ' + (std::is_same_v<T, float> ? "single" : "double");
  if (C::active) name += std::string(" ") + C::name;
  if (S::active) name += std::string(" ") + S::name;
  return {name, [](const PairParams& p) { return std::make_unique<Interactions<Dim, K, V, D, T, C, S>>(p); }};
}

// Every kernel x viscosity x density diffusion, for one dimension and precision.
template <int Dim, class T>
void addAll(std::vector<std::pair<std::string, Factory>>& v) {
  v.push_back(entry<Dim, WendlandC2, LaminarViscosity, NoDensityDiffusion, T>());
  v.push_back(entry<Dim, WendlandC2, LaminarViscosity, MolteniColagrossi, T>());
  v.push_back(entry<Dim, WendlandC2, LaminarViscosity, Fourtakas, T>());
  v.push_back(entry<Dim, WendlandC2, LaminarViscosity, Antuono, T>());
  v.push_back(entry<Dim, WendlandC2, ArtificialViscosity, NoDensityDiffusion, T>());
  v.push_back(entry<Dim, WendlandC2, ArtificialViscosity, MolteniColagrossi, T>());
  v.push_back(entry<Dim, WendlandC2, ArtificialViscosity, Fourtakas, T>());
  v.push_back(entry<Dim, WendlandC2, ArtificialViscosity, Antuono, T>());
  v.push_back(entry<Dim, CubicSpline, LaminarViscosity, NoDensityDiffusion, T>());
  v.push_back(entry<Dim, CubicSpline, LaminarViscosity, MolteniColagrossi, T>());
  v.push_back(entry<Dim, CubicSpline, LaminarViscosity, Fourtakas, T>());
  v.push_back(entry<Dim, CubicSpline, LaminarViscosity, Antuono, T>());
  v.push_back(entry<Dim, CubicSpline, ArtificialViscosity, NoDensityDiffusion, T>());
  v.push_back(entry<Dim, CubicSpline, ArtificialViscosity, MolteniColagrossi, T>());
  v.push_back(entry<Dim, CubicSpline, ArtificialViscosity, Fourtakas, T>());
  v.push_back(entry<Dim, CubicSpline, ArtificialViscosity, Antuono, T>());
}

// The paper's models (Eq. 3-4, 8-9), Wendland C2 only: CSPM and SPS each with both viscosities
// and with or without Fourtakas diffusion; both together with the paper's laminar viscosity.
template <int Dim, class T>
void addModels(std::vector<std::pair<std::string, Factory>>& v) {
  v.push_back(entry<Dim, WendlandC2, LaminarViscosity, NoDensityDiffusion, T, CSPM>());
  v.push_back(entry<Dim, WendlandC2, LaminarViscosity, Fourtakas, T, CSPM>());
  v.push_back(entry<Dim, WendlandC2, ArtificialViscosity, NoDensityDiffusion, T, CSPM>());
  v.push_back(entry<Dim, WendlandC2, ArtificialViscosity, Fourtakas, T, CSPM>());
  v.push_back(entry<Dim, WendlandC2, LaminarViscosity, NoDensityDiffusion, T, NoKernelCorrection, SPS>());
  v.push_back(entry<Dim, WendlandC2, LaminarViscosity, Fourtakas, T, NoKernelCorrection, SPS>());
  v.push_back(entry<Dim, WendlandC2, ArtificialViscosity, NoDensityDiffusion, T, NoKernelCorrection, SPS>());
  v.push_back(entry<Dim, WendlandC2, ArtificialViscosity, Fourtakas, T, NoKernelCorrection, SPS>());
  v.push_back(entry<Dim, WendlandC2, LaminarViscosity, NoDensityDiffusion, T, CSPM, SPS>());
  v.push_back(entry<Dim, WendlandC2, LaminarViscosity, Fourtakas, T, CSPM, SPS>());
  // Antuono's delta-SPH with the paper's models (laminar viscosity).
  v.push_back(entry<Dim, WendlandC2, LaminarViscosity, Antuono, T, CSPM>());
  v.push_back(entry<Dim, WendlandC2, LaminarViscosity, Antuono, T, NoKernelCorrection, SPS>());
  v.push_back(entry<Dim, WendlandC2, LaminarViscosity, Antuono, T, CSPM, SPS>());
  // The momentum-conserving CSPM (SymmetricCSPM.hpp), with Fourtakas diffusion.
  v.push_back(entry<Dim, WendlandC2, LaminarViscosity, Fourtakas, T, SymmetricCSPM>());
  v.push_back(entry<Dim, WendlandC2, ArtificialViscosity, Fourtakas, T, SymmetricCSPM>());
  v.push_back(entry<Dim, WendlandC2, LaminarViscosity, Fourtakas, T, SymmetricCSPM, SPS>());
}

const std::vector<std::pair<std::string, Factory>>& table() {
  static const auto t = [] {
    std::vector<std::pair<std::string, Factory>> v;
    addAll<2, float>(v);
    addAll<3, float>(v);
    addAll<2, double>(v);
    addAll<3, double>(v);
    addModels<2, float>(v);
    addModels<3, float>(v);
    addModels<2, double>(v);
    addModels<3, double>(v);
    return v;
  }();
  return t;
}

}  // namespace

std::vector<std::string> builtForceModelNames() {
  std::vector<std::string> names;
  for (const auto& [n, f] : table()) names.push_back(n);
  return names;
}

std::unique_ptr<ForceModel> makeForceModel(const std::string& name, const PairParams& params) {
  for (const auto& [n, f] : table())
    if (n == name) return f(params);
  return nullptr;
}

}  // namespace sph
