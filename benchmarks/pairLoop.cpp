// Google Benchmark of one force evaluation (Scheme::evaluateForces: EOS, modified-DBC boundary
// pass, fluid pair loop; the cell list is built once, outside the timing) on dam-break-like
// blocks: 2D, 200 x 100 fluid particles at dx = 0.01 m in a tank with 2 staggered wall
// layers; 3D, 56^3 fluid particles with 2 staggered wall layers on the bottom and sides.
// Paper defaults: Wendland C2 (Eq. 5), laminar viscosity (Eq. 12), modified DBC (Eq. 13-15).
//   bin/pairLoop --benchmark_min_time=0.5
// items_per_second: particles per second of evaluation; time_per_particle: wall time per
// particle per evaluation (printed in ns). pairLoopModels: the same with the paper's models
// (model 0: none, 1: CSPM, 2: SPS, 3: CSPM + SPS; single precision, laminar viscosity), for the
// cost ratios of docs/models.md. pairLoopDiffusion: density diffusion 0: none, 1: Molteni-Colagrossi,
// 2: Fourtakas, 3: Antuono (its renormalised density gradient is one more pass).
#include <benchmark/benchmark.h>
#include <omp.h>

#include <cmath>
#include <cstdint>
#include <memory>

#include "sph/Scheme.hpp"

using namespace sph;

namespace {

constexpr double dx = 0.01, rho0 = 1000, g = 9.81;

// Fluid block nx x ny x nz (2D: ny = 1, y = 0) at hydrostatic density, in a tank of
// tankX x tankY with walls on the bottom and the sides, 2 layers, the second staggered by dx/2.
ParticleStore damBreak(int dim, int nx, int ny, int nz, int tankX, int tankY) {
  ParticleStore ps;
  const TaitEOS eos(rho0, 10 * std::sqrt(2 * g * nz * dx), 7);
  const double m = dim == 2 ? rho0 * dx * dx : rho0 * dx * dx * dx, height = nz * dx;
  std::uint64_t id = 0;
  for (int k = 0; k < nz; ++k)
    for (int j = 0; j < ny; ++j)
      for (int i = 0; i < nx; ++i) {
        const double z = (k + 0.5) * dx;
        ps.push_back((i + 0.5) * dx, dim == 3 ? (j + 0.5) * dx : 0, z, 0, 0, 0,
                     real(eos.hydrostaticDensity(g, height - z)), 0, real(m), id++, ParticleType::fluid, 0);
      }
  const int wallZ = nz + 10;  // side walls a little above the fluid
  auto wall = [&](double x, double y, double z) {
    ps.push_back(x, y, z, 0, 0, 0, real(rho0), 0, real(m), id++, ParticleType::wall, 1);
  };
  const int ny3 = dim == 3 ? tankY : 1;
  for (int l = 0; l < 2; ++l) {
    const double s = 0.5 * l * dx, off = -(l + 0.5) * dx;  // layer l: (l + 1/2) dx outside, shifted l dx/2
    auto y = [&](int j) { return dim == 3 ? j * dx + s : 0.0; };
    for (int j = dim == 3 ? -2 : 0; j < (dim == 3 ? tankY + 2 : 1); ++j)  // bottom
      for (int i = -2; i < tankX + 2; ++i) wall(i * dx + s, y(j), off);
    for (int k = 0; k < wallZ; ++k)
      for (int j = 0; j < ny3; ++j) {  // sides x = 0, x = tankX dx
        wall(off, y(j), k * dx + s);
        wall(tankX * dx - off, y(j), k * dx + s);
      }
    if (dim == 3)
      for (int k = 0; k < wallZ; ++k)
        for (int i = 0; i < tankX; ++i) {  // sides y = 0, y = tankY dx
          wall(i * dx + s, off, k * dx + s);
          wall(i * dx + s, tankY * dx - off, k * dx + s);
        }
  }
  return ps;
}

const ParticleStore& block(int dim) {
  static const ParticleStore b2 = damBreak(2, 200, 1, 100, 400, 0);
  static const ParticleStore b3 = damBreak(3, 56, 56, 56, 56, 56);
  return dim == 2 ? b2 : b3;
}

void run(benchmark::State& state, int dim, bool dbl, int threads, int model,
         DensityDiffusionType diff = DensityDiffusionType::none) {
  const int saved = omp_get_max_threads();
  omp_set_num_threads(threads);
  SchemeSettings s;
  s.dimension = dim;
  s.dx = dx;
  s.c0 = dim == 2 ? 10 * std::sqrt(2 * g * 1.0) : 10 * std::sqrt(2 * g * 0.56);
  s.precision = dbl ? PairPrecision::double_ : PairPrecision::single;
  if (model & 1) s.kernelCorrection = KernelCorrectionType::CSPM;
  if (model & 2) s.turbulence = TurbulenceType::SPS;
  s.densityDiffusion = diff;
  auto scheme = Scheme::create(s);
  ParticleStore ps = block(dim);
  scheme->evaluateForces(ps);  // sorts the store and builds the cells (not timed)
  for (auto _ : state) {
    ForceStats st = scheme->evaluateForces(ps);
    benchmark::DoNotOptimize(st);
  }
  const double n = double(ps.size());
  state.SetItemsProcessed(std::int64_t(state.iterations()) * std::int64_t(ps.size()));
  state.counters["particles"] = n;
  // Wall time per particle per evaluation (console: in ns; JSON: in s).
  state.counters["time_per_particle"] = benchmark::Counter(
      double(state.iterations()) * n, benchmark::Counter::kIsRate | benchmark::Counter::kInvert);
  state.counters["sorts"] = double(scheme->timings().sorts);  // 1: the timed loop never re-sorts
  omp_set_num_threads(saved);
}

void pairLoop(benchmark::State& state) {
  run(state, int(state.range(0)), state.range(1) != 0, int(state.range(2)), 0);
}
void pairLoopModels(benchmark::State& state) {
  run(state, int(state.range(0)), false, 1, int(state.range(1)));
}
void pairLoopDiffusion(benchmark::State& state) {
  constexpr DensityDiffusionType types[] = {DensityDiffusionType::none,
                                            DensityDiffusionType::MolteniColagrossi,
                                            DensityDiffusionType::Fourtakas, DensityDiffusionType::Antuono};
  run(state, int(state.range(0)), false, 1, 0, types[state.range(1)]);
}

}  // namespace

BENCHMARK(pairLoop)
    ->ArgNames({"dim", "double", "threads"})
    ->ArgsProduct({{2, 3}, {0, 1}, {1, 2}})
    ->UseRealTime()
    ->Unit(benchmark::kMillisecond);

BENCHMARK(pairLoopModels)
    ->ArgNames({"dim", "model"})
    ->ArgsProduct({{2, 3}, {0, 1, 2, 3}})
    ->UseRealTime()
    ->Unit(benchmark::kMillisecond);

BENCHMARK(pairLoopDiffusion)
    ->ArgNames({"dim", "diffusion"})
    ->ArgsProduct({{2, 3}, {0, 1, 2, 3}})
    ->UseRealTime()
    ->Unit(benchmark::kMillisecond);

BENCHMARK_MAIN();
