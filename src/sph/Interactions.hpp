#pragma once
// The per-pair loop, written once over policies (DESIGN §9 tier 2):
//   Dim (2, 3) x Kernel x Viscosity x DensityDiffusion x T (float or double arithmetic).
// Gather form: each particle i accumulates only its own rates, so there are no races and the
// result does not depend on the number of threads (bitwise: every sum has a fixed order).
//
// Per cell, the candidates of its ranges are staged into contiguous SoA buffers (positions
// relative to the cell centre, in T), keeping only those that can be within 2h of some particle
// of the cell, and padded with far-away dummies to whole SIMD vectors: the inner loop is one
// branch-free `omp simd` loop with no remainder. Model choices are compile-time; fluid and
// boundary neighbours differ only through arithmetic (a 0/1 fluid flag), not branches.
//
// Passes per evaluation: (1) EOS pressure, volumes; (2) boundary particles: continuity from
// fluid neighbours (Eq. 11) and, for the modified DBC, Shepard pressure (Eq. 13-15);
// (3) fluid particles: continuity (Eq. 11), momentum (Eq. 12), density diffusion.
//
// GCC on AVX-512 prefers 256-bit vectors; BuiltSchemes.cpp, the one file that instantiates
// this, asks for 512-bit ones (pragma at its top).
#include <omp.h>

#include <algorithm>
#include <cmath>
#include <cstdint>

#include "boundary/DynamicBoundary.hpp"
#include "boundary/ModifiedDynamicBoundary.hpp"
#include "sph/AlignedAllocator.hpp"
#include "sph/CellList.hpp"
#include "sph/ForceModel.hpp"
#include "sph/GhostExchange.hpp"
#include "sph/SimdMath.hpp"

namespace sph {

namespace detail {
// Neighbour candidates of one cell, staged contiguously.
template <class T>
struct Stage {
  AlignedVector<T> x, y, z, vx, vy, vz, rho, P, m, V, fl, p;
  std::size_t capacity = 0;
  void reserve(std::size_t n) {
    if (n <= capacity) return;
    capacity = n + n / 2;
    for (auto* v : {&x, &y, &z, &vx, &vy, &vz, &rho, &P, &m, &V, &fl, &p}) v->resize(capacity);
  }
};
}  // namespace detail

template <int Dim, template <int, class> class Kernel, template <class> class Visc,
          template <class> class Diff, class T>
class Interactions final : public ForceModel {
 public:
  static constexpr int kLanes = int(64 / sizeof(T));  // one AVX-512 register

  explicit Interactions(const PairParams& prm)
      : prm_(prm), ker_(prm.h), visc_(prm), diff_(prm), dbc_(prm), mdbc_(prm) {}

  ForceStats compute(ParticleStore& ps, const CellList& cells, Rates& rates, GhostExchange* halo) override {
    const std::size_t n = ps.size();
    rates.resize(n);
    V_.resize(n);
    P_.resize(n);
    const int nt = omp_get_max_threads();
    if (int(stages_.size()) < nt) stages_.resize(std::size_t(nt));
    const TaitEOS eos = prm_.eos;
    real* p = ps.p.data();
    const real* rho = ps.rho.data();
    const real* m = ps.mass.data();
    real* V = V_.data();
    real* P = P_.data();
#pragma omp parallel for schedule(static)
    for (std::size_t i = 0; i < n; ++i) {
      p[i] = real(eos.pressure(rho[i]));
      V[i] = m[i] / rho[i];
      P[i] = p[i] / (rho[i] * rho[i]);
    }
    ForceStats st;
    if (prm_.modifiedDBC)
      boundaryPass(ps, cells, rates, mdbc_, st, halo);
    else
      boundaryPass(ps, cells, rates, dbc_, st, halo);
    fluidPass(ps, cells, rates, st);
    return st;
  }

 private:
  // Stages the candidates of `cell` that may lie within 2h of one of its particles: the cell's
  // particles are within s/2 of the cell box (skin bookkeeping), so a candidate is kept when
  // it is within 2h of the box grown by s/2. Returns the padded count.
  template <bool FluidOnly>
  int stage(const ParticleStore& ps, const CellList& cells, std::uint32_t cell, detail::Stage<T>& s,
            const std::array<double, 3>& c) const {
    std::size_t total = 0;
    cells.forEachRange(cell, [&](std::uint32_t b, std::uint32_t e) { total += e - b; });
    s.reserve(total + std::size_t(kLanes) + 1);
    const double hb = 0.5 * cells.cellSize() + 0.5 * prm_.skin;
    const double sup2 = 4.0 * prm_.h * prm_.h;
    const double *px = ps.x.data(), *py = ps.y.data(), *pz = ps.z.data();
    const real *vx = ps.vx.data(), *vy = ps.vy.data(), *vz = ps.vz.data(), *rho = ps.rho.data();
    const real *m = ps.mass.data(), *p = ps.p.data();
    const std::uint8_t* type = ps.type.data();
    int n = 0;
    if constexpr (!FluidOnly) {
      // Fluid pass: every candidate of the ranges, unfiltered, so the copy vectorises (the
      // pair terms of those beyond 2h vanish: the kernel is clamped to 0 there).
      cells.forEachRange(cell, [&](std::uint32_t b, std::uint32_t e) {
        const int len = int(e - b);
        T* __restrict sx = s.x.data() + n, * __restrict sy = s.y.data() + n, * __restrict sz = s.z.data() + n;
        T* __restrict svx = s.vx.data() + n, * __restrict svy = s.vy.data() + n, * __restrict svz = s.vz.data() + n;
        T* __restrict srho = s.rho.data() + n, * __restrict sm = s.m.data() + n, * __restrict sV = s.V.data() + n;
        T* __restrict sP = s.P.data() + n, * __restrict sfl = s.fl.data() + n;
        const real* __restrict V = V_.data() + b, * __restrict P = P_.data() + b;
        const double* __restrict qx = px + b, * __restrict qy = py + b, * __restrict qz = pz + b;
        const real* __restrict ux = vx + b, * __restrict uy = vy + b, * __restrict uz = vz + b;
        const real* __restrict qrho = rho + b, * __restrict qm = m + b;
        const std::uint8_t* __restrict qt = type + b;
#pragma omp simd
        for (int k = 0; k < len; ++k) {
          sx[k] = T(qx[k] - c[0]);
          sz[k] = T(qz[k] - c[2]);
          svx[k] = T(ux[k]);
          svz[k] = T(uz[k]);
          if constexpr (Dim == 3) {
            sy[k] = T(qy[k] - c[1]);
            svy[k] = T(uy[k]);
          }
          srho[k] = T(qrho[k]);
          sm[k] = T(qm[k]);
          sV[k] = T(V[k]);
          sP[k] = T(P[k]);
          if constexpr (Diff<T>::active) sfl[k] = qt[k] == 0 ? T(1) : T(0);
        }
        n += len;
      });
    } else {
      cells.forEachRange(cell, [&](std::uint32_t b, std::uint32_t e) {
        for (std::uint32_t j = b; j < e; ++j) {
          const double dx = px[j] - c[0], dz = pz[j] - c[2];
          const double ex = std::max(0.0, std::abs(dx) - hb), ez = std::max(0.0, std::abs(dz) - hb);
          double d2 = ex * ex + ez * ez;
          double dy = 0;
          if constexpr (Dim == 3) {
            dy = py[j] - c[1];
            const double ey = std::max(0.0, std::abs(dy) - hb);
            d2 += ey * ey;
          }
          const bool fluid = type[j] == 0;
          const bool keep = d2 <= sup2 && (!FluidOnly || fluid);
          s.x[n] = T(dx);
          s.z[n] = T(dz);
          s.vx[n] = T(vx[j]);
          s.vz[n] = T(vz[j]);
          if constexpr (Dim == 3) {
            s.y[n] = T(dy);
            s.vy[n] = T(vy[j]);
          }
          s.rho[n] = T(rho[j]);
          s.m[n] = T(m[j]);
          s.V[n] = T(V_[j]);
          s.P[n] = T(P_[j]);
          s.p[n] = T(p[j]);
          s.fl[n] = fluid ? T(1) : T(0);
          n += keep ? 1 : 0;
        }
      });
    }
    // Pad to whole vectors with dummies beyond the support (all their terms vanish).
    const T far = T(1e6 * prm_.h);
    const int nPad = (n + kLanes - 1) / kLanes * kLanes;
    for (int k = n; k < nPad; ++k) {
      s.x[k] = far;
      s.y[k] = far;
      s.z[k] = far;
      s.vx[k] = s.vy[k] = s.vz[k] = T(0);
      s.rho[k] = T(prm_.eos.rho0);
      s.m[k] = s.V[k] = s.P[k] = s.p[k] = s.fl[k] = T(0);
    }
    return nPad;
  }

  template <class Bnd>
  void boundaryPass(ParticleStore& ps, const CellList& cells, Rates& rates, const Bnd& bnd, ForceStats& st,
                    GhostExchange* halo) {
    const auto& occ = cells.occupiedCells();
    const std::uint8_t* type = ps.type.data();
    const double *px = ps.x.data(), *py = ps.y.data(), *pz = ps.z.data();
    const real *vx = ps.vx.data(), *vy = ps.vy.data(), *vz = ps.vz.data(), *rho = ps.rho.data();
    const real* p = ps.p.data();
    pNew_.resize(ps.size());
    real* pNew = pNew_.data();  // boundary pressures, copied to p after the pass (no race)
    real* drho = rates.drho.data();
    real *ax = rates.ax.data(), *ay = rates.ay.data(), *az = rates.az.data();
    const T gx = T(prm_.g[0]), gy = T(prm_.g[1]), gz = T(prm_.g[2]);
    const T eta2 = T(0.01 * prm_.h * prm_.h), sup2 = T(4 * prm_.h * prm_.h);
    const auto ker = ker_;
    double maxMu = 0;
#pragma omp parallel reduction(max : maxMu)
    {
      detail::Stage<T>& s = stages_[std::size_t(omp_get_thread_num())];
#pragma omp for schedule(dynamic, 8)
      for (std::size_t ci = 0; ci < occ.size(); ++ci) {
        const std::uint32_t cell = occ[ci];
        const std::uint32_t b = cells.begin(cell), e = cells.end(cell);
        bool any = false;
        for (std::uint32_t i = b; i < e; ++i) any |= type[i] != 0;
        if (!any) continue;
        const auto c = cells.centre(cell);
        const int n = stage<true>(ps, cells, cell, s, c);
        const T* __restrict sx = s.x.data(), * __restrict sy = s.y.data(), * __restrict sz = s.z.data();
        const T* __restrict svx = s.vx.data(), * __restrict svy = s.vy.data(), * __restrict svz = s.vz.data();
        const T* __restrict srho = s.rho.data(), * __restrict sV = s.V.data(), * __restrict sp = s.p.data();
        for (std::uint32_t i = b; i < e; ++i) {
          if (type[i] == 0) continue;
          const T xi = T(px[i] - c[0]), yi = T(py[i] - c[1]), zi = T(pz[i] - c[2]);
          const T vxi = T(vx[i]), vyi = T(vy[i]), vzi = T(vz[i]);
          T sdr = 0, sw = 0, spw = 0, smu = 0;
#pragma omp simd reduction(+ : sdr, sw, spw) reduction(max : smu)
          for (int k = 0; k < n; ++k) {
            const T drx = xi - sx[k], drz = zi - sz[k];
            const T dvx = vxi - svx[k], dvz = vzi - svz[k];
            T r2 = drx * drx + drz * drz;
            T udotr = dvx * drx + dvz * drz;
            T gdotr = gx * drx + gz * drz;
            if constexpr (Dim == 3) {
              const T dry = yi - sy[k], dvy = vyi - svy[k];
              r2 += dry * dry;
              udotr += dvy * dry;
              gdotr += gy * dry;
            }
            const T r = simdSqrt(r2);
            const T F = ker.gradFactor(r);
            sdr += sV[k] * udotr * F;  // Eq. 11 (fluid j only)
            if constexpr (Bnd::shepard) {
              const T w = ker.W(r) * sV[k];  // Eq. 14-15
              sw += w;
              spw += w * bnd.pressureTerm(sp[k], srho[k], gdotr);
            }
            const T mu = r2 < sup2 ? std::abs(udotr) / (r2 + eta2) : T(0);
            smu = smu > mu ? smu : mu;
          }
          drho[i] = real(rho[i] * double(sdr));
          ax[i] = ay[i] = az[i] = 0;
          pNew[i] = real(bnd.pressure(p[i], double(spw), double(sw)));
          maxMu = std::max(maxMu, double(smu));
        }
      }
    }
    st.maxMu = std::max(st.maxMu, maxMu);
    if constexpr (Bnd::shepard) {
      real* pw = ps.p.data();
      real* P = P_.data();
      real* V = V_.data();
      real* rhoW = ps.rho.data();
      const real* m = ps.mass.data();
      const std::size_t nOwned = ps.owned(), np = ps.size();
      const bool resetDensity = prm_.wallDensityFromPressure;
      const TaitEOS eos = prm_.eos;
#pragma omp parallel for schedule(static)
      for (std::size_t i = 0; i < nOwned; ++i)
        if (type[i] != 0) {
          pw[i] = pNew[i];
          // The wall's density follows its pressure (Eq. 10 inverted, not below rho0), so
          // p'_k of Eq. 13 is the previous p_k plus this step's compression, not a sum of
          // every earlier impact.
          if (resetDensity) rhoW[i] = real(std::max(eos.rho0, eos.density(std::max(double(pw[i]), 0.0))));
        }
      if (halo) halo->updatePressure(ps);  // ghosts' wall pressures from their owners
#pragma omp parallel for schedule(static)
      for (std::size_t i = 0; i < np; ++i)
        if (type[i] != 0) {
          if (resetDensity) V[i] = m[i] / rhoW[i];
          P[i] = pw[i] / (rhoW[i] * rhoW[i]);
        }
    }
  }

  void fluidPass(ParticleStore& ps, const CellList& cells, Rates& rates, ForceStats& st) {
    const auto& occ = cells.occupiedCells();
    const std::uint8_t* type = ps.type.data();
    const double *px = ps.x.data(), *py = ps.y.data(), *pz = ps.z.data();
    const real *vx = ps.vx.data(), *vy = ps.vy.data(), *vz = ps.vz.data(), *rho = ps.rho.data();
    const real* p = ps.p.data();
    const real* P = P_.data();
    real* drho = rates.drho.data();
    real *ax = rates.ax.data(), *ay = rates.ay.data(), *az = rates.az.data();
    const double g[3] = {prm_.g[0], prm_.g[1], prm_.g[2]};
    const T gx = T(g[0]), gy = T(g[1]), gz = T(g[2]);
    const T eta2 = T(0.01 * prm_.h * prm_.h), sup2 = T(4 * prm_.h * prm_.h);
    const auto ker = ker_;
    const auto visc = visc_;
    const auto diff = diff_;
    const double diffCoef = double(diff.coefficient());
    double maxMu = 0, maxA2 = 0;
#pragma omp parallel reduction(max : maxMu, maxA2)
    {
      detail::Stage<T>& s = stages_[std::size_t(omp_get_thread_num())];
#pragma omp for schedule(dynamic, 8)
      for (std::size_t ci = 0; ci < occ.size(); ++ci) {
        const std::uint32_t cell = occ[ci];
        const std::uint32_t b = cells.begin(cell), e = cells.end(cell);
        bool any = false;
        for (std::uint32_t i = b; i < e; ++i) any |= type[i] == 0;
        if (!any) continue;
        const auto c = cells.centre(cell);
        const int n = stage<false>(ps, cells, cell, s, c);
        const T* __restrict sx = s.x.data(), * __restrict sy = s.y.data(), * __restrict sz = s.z.data();
        const T* __restrict svx = s.vx.data(), * __restrict svy = s.vy.data(), * __restrict svz = s.vz.data();
        const T* __restrict srho = s.rho.data(), * __restrict sV = s.V.data(), * __restrict sP = s.P.data();
        const T* __restrict sm = s.m.data(), * __restrict sfl = s.fl.data();
        for (std::uint32_t i = b; i < e; ++i) {
          if (type[i] != 0) continue;
          const T xi = T(px[i] - c[0]), yi = T(py[i] - c[1]), zi = T(pz[i] - c[2]);
          const T vxi = T(vx[i]), vyi = T(vy[i]), vzi = T(vz[i]);
          const T rhoi = T(rho[i]), Pi = T(P[i]);
          const T Ki = diff.hydrostaticFactor(rho[i], p[i]);
          T sax = 0, say = 0, saz = 0, sdr = 0, sdd = 0, smu = 0;
#pragma omp simd reduction(+ : sax, say, saz, sdr, sdd) reduction(max : smu)
          for (int k = 0; k < n; ++k) {
            const T drx = xi - sx[k], drz = zi - sz[k];
            const T dvx = vxi - svx[k], dvz = vzi - svz[k];
            T r2 = drx * drx + drz * drz;
            T udotr = dvx * drx + dvz * drz;
            T dry = 0, dvy = 0;
            if constexpr (Dim == 3) {
              dry = yi - sy[k];
              dvy = vyi - svy[k];
              r2 += dry * dry;
              udotr += dvy * dry;
            }
            const T r = simdSqrt(r2);
            const T F = ker.gradFactor(r);  // grad_i W_ij = F r_ij
            const T rhoSum = rhoi + srho[k];
            const T invD = T(1) / ((r2 + eta2) * rhoSum);
            const T invR = invD * rhoSum;              // 1/(r^2 + eta^2)
            sdr += sV[k] * udotr * F;                  // Eq. 11
            T cu = 0, cr = -(Pi + sP[k]) * sm[k] * F;  // Eq. 12, pressure
            visc.add(sm[k], F, r2, udotr, invD, cu, cr);
            sax += cr * drx + cu * dvx;
            saz += cr * drz + cu * dvz;
            if constexpr (Dim == 3) say += cr * dry + cu * dvy;
            if constexpr (Diff<T>::active) {
              T gdotr = gx * drx + gz * drz;
              if constexpr (Dim == 3) gdotr += gy * dry;
              sdd += diff.term(rhoi, srho[k], sV[k], sfl[k], F, r2 * invR, gdotr, Ki);
            }
            const T mu = r2 < sup2 ? std::abs(udotr) * invR : T(0);
            smu = smu > mu ? smu : mu;
          }
          const double a[3] = {double(sax) + g[0], Dim == 3 ? double(say) + g[1] : 0.0, double(saz) + g[2]};
          ax[i] = real(a[0]);
          ay[i] = real(a[1]);
          az[i] = real(a[2]);
          drho[i] = real(rho[i] * double(sdr) + diffCoef * double(sdd));
          maxA2 = std::max(maxA2, a[0] * a[0] + a[1] * a[1] + a[2] * a[2]);
          maxMu = std::max(maxMu, double(smu));
        }
      }
    }
    st.maxMu = std::max(st.maxMu, maxMu);
    st.maxAccel2 = std::max(st.maxAccel2, maxA2);
  }

  PairParams prm_;
  Kernel<Dim, T> ker_;
  Visc<T> visc_;
  Diff<T> diff_;
  DynamicBoundary<T> dbc_;
  ModifiedDynamicBoundary<T> mdbc_;
  std::vector<real> V_, P_, pNew_;
  std::vector<detail::Stage<T>> stages_;
};

}  // namespace sph
