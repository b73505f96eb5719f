#pragma once
// The per-pair loop, written once over policies (DESIGN §9 tier 2):
//   Dim (2, 3) x Kernel x Viscosity x DensityDiffusion x T (float or double arithmetic)
//   x KernelCorrection (none, CSPM) x Turbulence (none, SPS).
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
// fluid neighbours (Eq. 11) and, for the modified DBC, Shepard pressure (Eq. 13-15; near a
// moving body the density then follows the pressure);
// (2b) only with CSPM or SPS, fluid particles: the correction matrix L_i (Eq. 4) and the
// velocity gradient, eddy viscosity and SPS stress (Eq. 8-9), then the ghosts' stresses from
// their owners; (3) fluid particles: continuity (Eq. 11), momentum (Eq. 12, with the tau term
// under SPS), density diffusion; (4) only with shifting, on the integrator's last evaluation of
// a step, fluid particles: the shift (sph/shifting/FickianShifting.hpp). Under CSPM every
// grad_i W_ij of Eq. 11-12 (and of the strain rate) is L_i^{-1} grad_i W_ij; density diffusion,
// the boundary pass and the time-step reductions keep the plain gradient.
//
// GCC on AVX-512 prefers 256-bit vectors; BuiltSchemes.cpp, the one file that instantiates
// this, asks for 512-bit ones (pragma at its top).
#include <omp.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>

#include "boundary/DynamicBoundary.hpp"
#include "boundary/GhostNodeBoundary.hpp"
#include "boundary/ModifiedDynamicBoundary.hpp"
#include "sph/AlignedAllocator.hpp"
#include "sph/CellList.hpp"
#include "sph/CorrectionMatrix.hpp"
#include "sph/ForceModel.hpp"
#include "sph/GhostExchange.hpp"
#include "sph/SimdMath.hpp"
#include "sph/kernelCorrection/NoKernelCorrection.hpp"
#include "sph/shifting/FickianShifting.hpp"
#include "sph/turbulence/NoTurbulence.hpp"

namespace sph {

namespace detail {
// Neighbour candidates of one cell, staged contiguously.
template <class T>
struct Stage {
  AlignedVector<T> x, y, z, vx, vy, vz, rho, P, m, V, fl, p;
  AlignedVector<T> tau[6];  // SPS only: neighbours' tau/rho^2, packed
  AlignedVector<T> gr[3];   // Antuono only: neighbours' renormalised density gradients
  AlignedVector<T> li[6];   // symmetricCSPM only: neighbours' L^{-1}, packed
  std::size_t capacity = 0;
  void reserve(std::size_t n, int nTau, int nGrad, int nLinv) {
    if (n <= capacity) return;
    capacity = n + n / 2;
    for (auto* v : {&x, &y, &z, &vx, &vy, &vz, &rho, &P, &m, &V, &fl, &p}) v->resize(capacity);
    for (int k = 0; k < nTau; ++k) tau[k].resize(capacity);
    for (int k = 0; k < nGrad; ++k) gr[k].resize(capacity);
    for (int k = 0; k < nLinv; ++k) li[k].resize(capacity);
  }
};
}  // namespace detail

template <int Dim, template <int, class> class Kernel, template <class> class Visc,
          template <class> class Diff, class T, class Corr = NoKernelCorrection, class Turb = NoTurbulence>
class Interactions final : public ForceModel {
 public:
  static constexpr int kLanes = int(64 / sizeof(T));  // one AVX-512 register
  static constexpr int kSym = Dim == 2 ? 3 : 6;       // packed symmetric tensor
  static constexpr bool kGrad = Diff<T>::gradient;    // Antuono: renormalised density gradient
  static constexpr bool kSymCorr = Corr::symmetric;   // (L_i^{-1} + L_j^{-1})/2 per pair
  static constexpr bool kPrePass = Corr::active || Turb::active || kGrad;
  static constexpr bool kFluidFlag = Diff<T>::active || Turb::active;
  static_assert(!kSymCorr || kFluidFlag,
                "symmetricCSPM reads the fluid flag: build it with diffusion or SPS");

  explicit Interactions(const PairParams& prm)
      : prm_(prm), ker_(prm.h), visc_(prm), diff_(prm), dbc_(prm), mdbc_(prm), corr_(prm), turb_(prm) {}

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
    if (prm_.ghostNodeDBC) ghostNodePass(ps, cells, rates, halo);
    if constexpr (kPrePass) {
      prePass(ps, cells, st);
      if constexpr (Turb::active || kGrad || kSymCorr)
        if (halo) {
          std::vector<std::vector<real>*> f;
          for (auto& v : tau_) f.push_back(&v);
          for (auto& v : gradRho_) f.push_back(&v);
          if constexpr (kSymCorr)
            for (auto& v : Linv_) f.push_back(&v);
          halo->updateFields(ps, f);  // ghosts' tau/rho^2, density gradients, L^{-1} from their owners
        }
    }
    fluidPass(ps, cells, rates, st);
    if (prm_.shifting && rates.wantShift) shiftingPass(ps, cells, rates);
    return st;
  }

 private:
  // Whether particles [b, e) of a cell include a fluid one (the fluid passes skip the others).
  static bool holdsFluid(const std::uint8_t* type, std::uint32_t b, std::uint32_t e) {
    bool any = false;
    for (std::uint32_t i = b; i < e; ++i) any |= type[i] == 0;
    return any;
  }

  // Stages the candidates of `cell` that may lie within 2h of one of its particles: the cell's
  // particles are within s/2 of the cell box (skin bookkeeping), so a candidate is kept when
  // it is within 2h of the box grown by s/2. Returns the padded count.
  // Pre: for pass 2b and the shifting pass, which read positions, volumes, velocities (SPS),
  // densities (Antuono) and the fluid flag only. ForWalls: the boundary pass's neighbours, the
  // fluid and, WithBodies, the paddles' and structures' particles (whether one moves in reach).
  template <bool ForWalls, bool Pre = false, bool WithBodies = false>
  int stage(const ParticleStore& ps, const CellList& cells, std::uint32_t cell, detail::Stage<T>& s,
            const std::array<double, 3>& c) const {
    std::size_t total = 0;
    cells.forEachRange(cell, [&](std::uint32_t b, std::uint32_t e) { total += e - b; });
    s.reserve(total + std::size_t(kLanes) + 1, Turb::active ? kSym : 0, kGrad ? 3 : 0, kSymCorr ? kSym : 0);
    const double hb = 0.5 * cells.cellSize() + 0.5 * prm_.skin;
    const double sup2 = 4.0 * prm_.h * prm_.h;
    const double *px = ps.x.data(), *py = ps.y.data(), *pz = ps.z.data();
    const real *vx = ps.vx.data(), *vy = ps.vy.data(), *vz = ps.vz.data(), *rho = ps.rho.data();
    const real *m = ps.mass.data(), *p = ps.p.data();
    const std::uint8_t* type = ps.type.data();
    int n = 0;
    if constexpr (!ForWalls) {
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
        if constexpr (Turb::active && !Pre)
          for (int t = 0; t < kSym; ++t) {
            T* __restrict st = s.tau[t].data() + n;
            const real* __restrict q = tau_[std::size_t(t)].data() + b;
#pragma omp simd
            for (int k = 0; k < len; ++k) st[k] = T(q[k]);
          }
        if constexpr (kSymCorr && !Pre)
          for (int t = 0; t < kSym; ++t) {
            T* __restrict sl = s.li[t].data() + n;
            const real* __restrict q = Linv_[std::size_t(t)].data() + b;
#pragma omp simd
            for (int k = 0; k < len; ++k) sl[k] = T(q[k]);
          }
        if constexpr (kGrad && !Pre)
          for (int t = 0; t < Dim; ++t) {
            T* __restrict sg = s.gr[t].data() + n;
            const real* __restrict q = gradRho_[std::size_t(t)].data() + b;
#pragma omp simd
            for (int k = 0; k < len; ++k) sg[k] = T(q[k]);
          }
#pragma omp simd
        for (int k = 0; k < len; ++k) {
          sx[k] = T(qx[k] - c[0]);
          sz[k] = T(qz[k] - c[2]);
          if constexpr (Dim == 3) sy[k] = T(qy[k] - c[1]);
          if constexpr (!Pre || Turb::active) {
            svx[k] = T(ux[k]);
            svz[k] = T(uz[k]);
            if constexpr (Dim == 3) svy[k] = T(uy[k]);
          }
          if constexpr (!Pre || kGrad) srho[k] = T(qrho[k]);
          if constexpr (!Pre) {
            sm[k] = T(qm[k]);
            sP[k] = T(P[k]);
          }
          sV[k] = T(V[k]);
          if constexpr (kFluidFlag) sfl[k] = qt[k] == 0 ? T(1) : T(0);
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
          const bool keep = d2 <= sup2 && (!ForWalls || fluid ||
                                           (WithBodies && type[j] != std::uint8_t(ParticleType::wall)));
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
      if constexpr (Turb::active)
        for (int t = 0; t < kSym; ++t) s.tau[t][k] = T(0);
      if constexpr (kGrad)
        for (int t = 0; t < Dim; ++t) s.gr[t][k] = T(0);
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
    if constexpr (Bnd::shepard) sweptBy_.assign(ps.size(), 0);
    real* drho = rates.drho.data();
    real *ax = rates.ax.data(), *ay = rates.ay.data(), *az = rates.az.data();
    // Eq. 13's body force: g - a in a moving frame.
    const T gx = T(prm_.g[0] - frameAccel_[0]), gy = T(prm_.g[1] - frameAccel_[1]),
            gz = T(prm_.g[2] - frameAccel_[2]);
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
        const int n = stage<true, false, Bnd::shepard>(ps, cells, cell, s, c);
        const T* __restrict sx = s.x.data(), * __restrict sy = s.y.data(), * __restrict sz = s.z.data();
        const T* __restrict svx = s.vx.data(), * __restrict svy = s.vy.data(), * __restrict svz = s.vz.data();
        const T* __restrict srho = s.rho.data(), * __restrict sV = s.V.data(), * __restrict sp = s.p.data();
        const T* __restrict sfl = s.fl.data();
        for (std::uint32_t i = b; i < e; ++i) {
          if (type[i] == 0) continue;
          const T xi = T(px[i] - c[0]), yi = T(py[i] - c[1]), zi = T(pz[i] - c[2]);
          const T vxi = T(vx[i]), vyi = T(vy[i]), vzi = T(vz[i]);
          T sdr = 0, sw = 0, spw = 0, smu = 0, smove = 0;
#pragma omp simd reduction(+ : sdr, sw, spw, smove) reduction(max : smu)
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
            const T fl = sfl[k];
            sdr += sV[k] * udotr * F * fl;  // Eq. 11 (fluid j only)
            if constexpr (Bnd::shepard) {
              const T w = ker.W(r) * sV[k] * fl;  // Eq. 14-15
              T u2 = svx[k] * svx[k] + svz[k] * svz[k];
              if constexpr (Dim == 3) u2 += svy[k] * svy[k];
              smove += r2 < sup2 ? (T(1) - fl) * u2 : T(0);  // a paddle or structure moving in reach
              sw += w;
              spw += w * bnd.pressureTerm(sp[k], srho[k], gdotr);
            }
            const T mu = r2 < sup2 ? fl * std::abs(udotr) / (r2 + eta2) : T(0);
            smu = smu > mu ? smu : mu;
          }
          drho[i] = real(rho[i] * double(sdr));
          ax[i] = ay[i] = az[i] = 0;
          pNew[i] = real(bnd.pressure(p[i], double(spw), double(sw)));
          if constexpr (Bnd::shepard) {
            const bool moving = type[i] == std::uint8_t(ParticleType::paddle) &&
                                vxi * vxi + (Dim == 3 ? vyi * vyi : T(0)) + vzi * vzi > T(0);
            sweptBy_[i] = (type[i] == std::uint8_t(ParticleType::wall) && smove > T(0)) || moving;
          }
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
      const std::uint8_t* swept = sweptBy_.data();
#pragma omp parallel for schedule(static)
      for (std::size_t i = 0; i < nOwned; ++i)
        if (type[i] != 0) {
          pw[i] = pNew[i];
          // The wall's density follows its pressure (Eq. 10 inverted, not below rho0), so
          // p'_k of Eq. 13 is the previous p_k plus this step's compression, not a sum of
          // every earlier impact. Always so for a paddle's particles and for the walls a
          // paddle or structure moves past: the fluid that the body pushes out of their
          // support reads as expansion, held at rho0, and its return as compression, so
          // continuity alone ratchets them up (h = 2.5 dx: 1000 -> 1037 kg/m^3 in one stroke
          // in front of a paddle; docs/boundaries.md).
          if (resetDensity || swept[i])
            rhoW[i] = real(std::max(eos.rho0, eos.density(std::max(double(pw[i]), 0.0))));
        }
      if (halo) halo->updatePressure(ps);  // ghosts' wall pressures and densities from their owners
#pragma omp parallel for schedule(static)
      for (std::size_t i = 0; i < np; ++i)
        if (type[i] != 0) {
          V[i] = m[i] / rhoW[i];
          P[i] = pw[i] / (rhoW[i] * rhoW[i]);
        }
    }
  }

  // Ghost-node walls (boundary/GhostNodeBoundary.hpp), after the DBC pass: each owned boundary
  // particle with a wall vector takes its density from its mirror (rate 0), then its pressure
  // (Eq. 10); the others keep DBC's. Scalar double arithmetic over the mirror's candidate
  // cells (a branch-free SIMD version that summed every candidate ran 1.9x slower, session 19).
  void ghostNodePass(ParticleStore& ps, const CellList& cells, Rates& rates, GhostExchange* halo) {
    const std::size_t nOwned = ps.owned(), np = ps.size();
    const real *wx = ps.field("toWallX").data(), *wy = ps.field("toWallY").data(),
               *wz = ps.field("toWallZ").data();
    const std::uint8_t* type = ps.type.data();
    const double *px = ps.x.data(), *py = ps.y.data(), *pz = ps.z.data();
    const real *m = ps.mass.data(), *rho = ps.rho.data();
    real* drho = rates.drho.data();
    const double sup2 = 4 * prm_.h * prm_.h;
    const Kernel<Dim, double> ker(prm_.h);
    const TaitEOS eos = prm_.eos;
    const double minDet = prm_.ghostMinDeterminant;
    pNew_.resize(np);
    real* rhoNew = pNew_.data();
#pragma omp parallel for schedule(dynamic, 256)
    for (std::size_t i = 0; i < nOwned; ++i) {
      rhoNew[i] = rho[i];
      if (type[i] == 0 || (wx[i] == 0 && wy[i] == 0 && wz[i] == 0)) continue;
      const double g[3] = {px[i] + 2.0 * wx[i], py[i] + 2.0 * wy[i], pz[i] + 2.0 * wz[i]};
      GhostNodeMoments<Dim> mom;
      cells.forEachRange(cells.cellAt(g[0], g[1], g[2]), [&](std::uint32_t b, std::uint32_t e) {
        for (std::uint32_t j = b; j < e; ++j) {
          if (type[j] != 0) continue;
          const double d[3] = {g[0] - px[j], g[1] - py[j], g[2] - pz[j]};
          const double r2 = d[0] * d[0] + d[2] * d[2] + (Dim == 3 ? d[1] * d[1] : 0.0);
          if (r2 >= sup2) continue;
          const double r = std::sqrt(r2);
          const double dd[3] = {d[0], Dim == 3 ? d[1] : d[2], d[2]};  // Dim components: x, [y,] z
          mom.add(dd, ker.W(r), ker.gradFactor(r), double(m[j]), double(m[j]) / double(rho[j]));
        }
      });
      double back[3] = {-2.0 * wx[i], -2.0 * wy[i], -2.0 * wz[i]};  // r_k - g
      if constexpr (Dim == 2) back[1] = back[2];
      rhoNew[i] = real(std::max(eos.rho0, mom.density(back, eos.rho0, minDet)));
      drho[i] = 0;
    }
    real *rhoW = ps.rho.data(), *p = ps.p.data(), *V = V_.data(), *P = P_.data();
#pragma omp parallel for schedule(static)
    for (std::size_t i = 0; i < nOwned; ++i)
      if (type[i] != 0) {
        rhoW[i] = rhoNew[i];
        p[i] = real(eos.pressure(rhoW[i]));
      }
    if (halo) halo->updatePressure(ps);  // ghosts' wall densities and pressures from their owners
#pragma omp parallel for schedule(static)
    for (std::size_t i = 0; i < np; ++i)
      if (type[i] != 0) {
        V[i] = m[i] / rhoW[i];
        P[i] = p[i] / (rhoW[i] * rhoW[i]);
      }
  }

  // Pass 2b (CSPM and/or SPS), owned fluid particles: L_i = -sum_j V_j F r_ij r_ij^T (Eq. 4)
  // inverted with the fallback of CSPM.hpp, and the velocity gradient
  // G_i = sum_j V_j (u_j - u_i) (x) grad~_i W_ij = G_raw L_i^{-1} (L_i is symmetric), the wall
  // distance l_v, nu_t and tau/rho^2 (Eq. 8-9). Neighbours: fluid and boundary particles.
  // Antuono: the renormalised density gradient, L and the sum over fluid neighbours only.
  void prePass(ParticleStore& ps, const CellList& cells, ForceStats& st) {
    const std::size_t np = ps.size();
    if constexpr (kGrad)
      for (auto& v : gradRho_) v.assign(np, real(0));
    if constexpr (Corr::active)  // I where not computed (boundary particles: symmetricCSPM's L_j^{-1})
      for (int k = 0; k < kSym; ++k)
        Linv_[std::size_t(k)].assign(np, real(k == 0 || k == kSym - 1 || (Dim == 3 && k == 3) ? 1 : 0));
    real* nuT = nullptr;
    if constexpr (Turb::active) {
      for (auto& v : tau_) v.assign(np, real(0));  // boundary particles carry no SPS stress
      if (!ps.hasField("nuT")) ps.addField("nuT");
      nuT = ps.field("nuT").data();
      std::fill(nuT, nuT + ps.owned(), real(0));
    }
    const auto& occ = cells.occupiedCells();
    const std::uint8_t* type = ps.type.data();
    const double *px = ps.x.data(), *py = ps.y.data(), *pz = ps.z.data();
    const real *vx = ps.vx.data(), *vy = ps.vy.data(), *vz = ps.vz.data(), *rho = ps.rho.data();
    const auto ker = ker_;
    const T far2 = T(1e30), sup2 = T(4 * prm_.h * prm_.h);
    std::uint64_t fallbacks = 0;
    double maxNuT = 0;
#pragma omp parallel reduction(+ : fallbacks) reduction(max : maxNuT)
    {
      detail::Stage<T>& s = stages_[std::size_t(omp_get_thread_num())];
#pragma omp for schedule(dynamic, 8)
      for (std::size_t ci = 0; ci < occ.size(); ++ci) {
        const std::uint32_t cell = occ[ci];
        const std::uint32_t b = cells.begin(cell), e = cells.end(cell);
        // Only CSPM's region needs L (and then only inside it); SPS and Antuono need every particle.
        constexpr bool kAll = Turb::active || kGrad;
        bool any = false;
        for (std::uint32_t i = b; i < e; ++i) any |= type[i] == 0 && (kAll || inRegion(px[i], py[i], pz[i]));
        if (!any) continue;
        const auto c = cells.centre(cell);
        const int n = stage<false, true>(ps, cells, cell, s, c);
        const T* __restrict sx = s.x.data(), * __restrict sy = s.y.data(), * __restrict sz = s.z.data();
        const T* __restrict svx = s.vx.data(), * __restrict svy = s.vy.data(), * __restrict svz = s.vz.data();
        const T* __restrict sV = s.V.data(), * __restrict sfl = s.fl.data(), * __restrict srho = s.rho.data();
        for (std::uint32_t i = b; i < e; ++i) {
          if (type[i] != 0 || (!kAll && !inRegion(px[i], py[i], pz[i]))) continue;  // Linv_ stays I
          const T xi = T(px[i] - c[0]), yi = T(py[i] - c[1]), zi = T(pz[i] - c[2]);
          const T vxi = T(vx[i]), vyi = T(vy[i]), vzi = T(vz[i]), rhoi = T(rho[i]);
          // L packed (xx, xy, xz, yy, yz, zz); G row-major over (x, y, z) (2D: y terms unused).
          T lxx = 0, lxy = 0, lxz = 0, lyy = 0, lyz = 0, lzz = 0;
          T gxx = 0, gxy = 0, gxz = 0, gyx = 0, gyy = 0, gyz = 0, gzx = 0, gzy = 0, gzz = 0;
          T fxx = 0, fxy = 0, fxz = 0, fyy = 0, fyz = 0, fzz = 0, dgx = 0, dgy = 0, dgz = 0;  // Antuono
          T lv2 = far2;
#pragma omp simd reduction(+ : lxx, lxy, lxz, lyy, lyz, lzz, gxx, gxy, gxz, gyx, gyy, gyz, gzx, gzy, gzz) \
    reduction(+ : fxx, fxy, fxz, fyy, fyz, fzz, dgx, dgy, dgz) reduction(min : lv2)
          for (int k = 0; k < n; ++k) {
            const T drx = xi - sx[k], drz = zi - sz[k];
            T r2 = drx * drx + drz * drz, dry = 0;
            if constexpr (Dim == 3) {
              dry = yi - sy[k];
              r2 += dry * dry;
            }
            const T r = simdSqrt(r2);
            const T w = sV[k] * ker.gradFactor(r);  // V_j F
            if constexpr (Corr::active) {
              lxx -= w * drx * drx;
              lxz -= w * drx * drz;
              lzz -= w * drz * drz;
              if constexpr (Dim == 3) {
                lxy -= w * drx * dry;
                lyy -= w * dry * dry;
                lyz -= w * dry * drz;
              }
            }
            if constexpr (Turb::active) {
              // (u_j - u_i)_c V_j F r_ij,d
              const T ux = (svx[k] - vxi) * w, uz = (svz[k] - vzi) * w;
              gxx += ux * drx;
              gxz += ux * drz;
              gzx += uz * drx;
              gzz += uz * drz;
              if constexpr (Dim == 3) {
                const T uy = (svy[k] - vyi) * w;
                gxy += ux * dry;
                gyx += uy * drx;
                gyy += uy * dry;
                gyz += uy * drz;
                gzy += uz * dry;
              }
              const T d2 = sfl[k] > T(0) || r2 >= sup2 ? far2 : r2;  // l_v: boundary neighbours in 2h
              lv2 = lv2 < d2 ? lv2 : d2;
            }
            if constexpr (kGrad) {
              // Fluid neighbours: L (Eq. 4) and sum_j (rho_j - rho_i) V_j F r_ij.
              const T wf = w * sfl[k], dr = (srho[k] - rhoi) * wf;
              fxx -= wf * drx * drx;
              fxz -= wf * drx * drz;
              fzz -= wf * drz * drz;
              dgx += dr * drx;
              dgz += dr * drz;
              if constexpr (Dim == 3) {
                fxy -= wf * drx * dry;
                fyy -= wf * dry * dry;
                fyz -= wf * dry * drz;
                dgy += dr * dry;
              }
            }
          }
          if constexpr (kGrad) {
            double L[kSym], M[kSym];
            if constexpr (Dim == 2) {
              L[0] = double(fxx), L[1] = double(fxz), L[2] = double(fzz);
              invertCorrectionMatrix<2>(L, M, Diff<T>::minDeterminant, Diff<T>::maxCondition);
              gradRho_[0][i] = real(M[0] * double(dgx) + M[1] * double(dgz));
              gradRho_[1][i] = real(M[1] * double(dgx) + M[2] * double(dgz));
            } else {
              L[0] = double(fxx), L[1] = double(fxy), L[2] = double(fxz);
              L[3] = double(fyy), L[4] = double(fyz), L[5] = double(fzz);
              invertCorrectionMatrix<3>(L, M, Diff<T>::minDeterminant, Diff<T>::maxCondition);
              const double ga = double(dgx), gb = double(dgy), gc = double(dgz);
              gradRho_[0][i] = real(M[0] * ga + M[1] * gb + M[2] * gc);
              gradRho_[1][i] = real(M[1] * ga + M[3] * gb + M[4] * gc);
              gradRho_[2][i] = real(M[2] * ga + M[4] * gb + M[5] * gc);
            }
          }
          double inv[kSym];  // L_i^{-1} packed, I without CSPM or on fallback
          if constexpr (Corr::active) {
            double L[kSym];
            if constexpr (Dim == 2) {
              L[0] = double(lxx), L[1] = double(lxz), L[2] = double(lzz);
            } else {
              L[0] = double(lxx), L[1] = double(lxy), L[2] = double(lxz);
              L[3] = double(lyy), L[4] = double(lyz), L[5] = double(lzz);
            }
            if (inRegion(px[i], py[i], pz[i])) {
              fallbacks += corr_.template invert<Dim>(L, inv) ? 0 : 1;
              for (int k = 0; k < kSym; ++k) Linv_[std::size_t(k)][i] = real(inv[k]);
            } else {  // outside the region: the plain gradient (Linv_ stays I), not a fallback
              for (int k = 0; k < kSym; ++k) inv[k] = k == 0 || k == kSym - 1 || (Dim == 3 && k == 3) ? 1 : 0;
            }
          } else {
            for (int k = 0; k < kSym; ++k) inv[k] = k == 0 || k == kSym - 1 || (Dim == 3 && k == 3) ? 1 : 0;
          }
          if constexpr (Turb::active) {
            double G[Dim * Dim], tau[kSym];
            if constexpr (Dim == 2) {
              // G = G_raw L^{-1} over (x, z); inv = (xx, xz, zz).
              const double a = double(gxx), bb = double(gxz), cc = double(gzx), d = double(gzz);
              G[0] = a * inv[0] + bb * inv[1];
              G[1] = a * inv[1] + bb * inv[2];
              G[2] = cc * inv[0] + d * inv[1];
              G[3] = cc * inv[1] + d * inv[2];
            } else {
              const double R[3][3] = {{double(gxx), double(gxy), double(gxz)},
                                      {double(gyx), double(gyy), double(gyz)},
                                      {double(gzx), double(gzy), double(gzz)}};
              const double M[3][3] = {
                  {inv[0], inv[1], inv[2]}, {inv[1], inv[3], inv[4]}, {inv[2], inv[4], inv[5]}};
              for (int r = 0; r < 3; ++r)
                for (int q = 0; q < 3; ++q)
                  G[r * 3 + q] = R[r][0] * M[0][q] + R[r][1] * M[1][q] + R[r][2] * M[2][q];
            }
            const double lv = double(lv2) < 1e29 ? std::sqrt(double(lv2)) : 1e15;
            const double nu = turb_.template stress<Dim>(G, lv, double(rho[i]), tau);
            for (int k = 0; k < kSym; ++k) tau_[std::size_t(k)][i] = real(tau[k]);
            nuT[i] = real(nu);
            maxNuT = std::max(maxNuT, nu);
          }
        }
      }
    }
    st.correctionFallbacks += fallbacks;
    st.maxNuT = std::max(st.maxNuT, maxNuT);
  }

  // CSPM's region (SchemeSettings::cspmRegion): true everywhere when none is given.
  bool inRegion(double x, double y, double z) const {
    if (!prm_.cspmRegion) return true;
    const auto &lo = prm_.cspmRegionMin, &hi = prm_.cspmRegionMax;
    return x >= lo[0] && x <= hi[0] && z >= lo[2] && z <= hi[2] && (Dim == 2 || (y >= lo[1] && y <= hi[1]));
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
    // Hydrostatic density (Fourtakas): along the body force g - a in a moving frame.
    const T gx = T(g[0] - frameAccel_[0]), gy = T(g[1] - frameAccel_[1]), gz = T(g[2] - frameAccel_[2]);
    const T eta2 = T(0.01 * prm_.h * prm_.h), sup2 = T(4 * prm_.h * prm_.h);
    const auto ker = ker_;
    const auto visc = visc_;
    const auto diff = diff_;
    const double diffCoef = double(diff.coefficient());
    const T wallMean = prm_.cspmWallMean ? T(1) : T(0);  // symmetricCSPM, fluid-boundary pairs
    double maxMu = 0, maxA2 = 0;
#pragma omp parallel reduction(max : maxMu, maxA2)
    {
      detail::Stage<T>& s = stages_[std::size_t(omp_get_thread_num())];
#pragma omp for schedule(dynamic, 8)
      for (std::size_t ci = 0; ci < occ.size(); ++ci) {
        const std::uint32_t cell = occ[ci];
        const std::uint32_t b = cells.begin(cell), e = cells.end(cell);
        if (!holdsFluid(type, b, e)) continue;
        const auto c = cells.centre(cell);
        const int n = stage<false>(ps, cells, cell, s, c);
        const T* __restrict sx = s.x.data(), * __restrict sy = s.y.data(), * __restrict sz = s.z.data();
        const T* __restrict svx = s.vx.data(), * __restrict svy = s.vy.data(), * __restrict svz = s.vz.data();
        const T* __restrict srho = s.rho.data(), * __restrict sV = s.V.data(), * __restrict sP = s.P.data();
        const T* __restrict sm = s.m.data(), * __restrict sfl = s.fl.data();
        const T* __restrict sg0 = s.gr[0].data(), * __restrict sg1 = s.gr[1].data(),
                            * __restrict sg2 = s.gr[2].data();  // Antuono (2D: x, z)
        const T* __restrict sl0 = s.li[0].data(), * __restrict sl1 = s.li[1].data(),
                            * __restrict sl2 = s.li[2].data(), * __restrict sl3 = s.li[3].data(),
                            * __restrict sl4 = s.li[4].data(), * __restrict sl5 = s.li[5].data();  // symmetricCSPM
        const T* __restrict st0 = s.tau[0].data(), * __restrict st1 = s.tau[1].data(),
                            * __restrict st2 = s.tau[2].data(), * __restrict st3 = s.tau[3].data(),
                            * __restrict st4 = s.tau[4].data(), * __restrict st5 = s.tau[5].data();
        for (std::uint32_t i = b; i < e; ++i) {
          if (type[i] != 0) continue;
          // CSPM: L_i^{-1} packed; SPS: tau_i/rho_i^2 packed (unused entries of 2D: 0).
          T m0 = 1, m1 = 0, m2 = 0, m3 = 1, m4 = 0, m5 = 1;
          if constexpr (Corr::active) {
            m0 = T(Linv_[0][i]), m1 = T(Linv_[1][i]), m2 = T(Linv_[2][i]);
            if constexpr (Dim == 3) m3 = T(Linv_[3][i]), m4 = T(Linv_[4][i]), m5 = T(Linv_[5][i]);
          }
          T t0 = 0, t1 = 0, t2 = 0, t3 = 0, t4 = 0, t5 = 0;
          if constexpr (Turb::active) {
            t0 = T(tau_[0][i]), t1 = T(tau_[1][i]), t2 = T(tau_[2][i]);
            if constexpr (Dim == 3) t3 = T(tau_[3][i]), t4 = T(tau_[4][i]), t5 = T(tau_[5][i]);
          }
          const T xi = T(px[i] - c[0]), yi = T(py[i] - c[1]), zi = T(pz[i] - c[2]);
          const T vxi = T(vx[i]), vyi = T(vy[i]), vzi = T(vz[i]);
          const T rhoi = T(rho[i]), Pi = T(P[i]);
          const T Ki = diff.hydrostaticFactor(rho[i], p[i]);
          T gi0 = 0, gi1 = 0, gi2 = 0;  // Antuono: <grad rho>^L_i (2D: x, z)
          if constexpr (kGrad) {
            gi0 = T(gradRho_[0][i]), gi1 = T(gradRho_[1][i]);
            if constexpr (Dim == 3) gi2 = T(gradRho_[2][i]);
          }
          T sax = 0, say = 0, saz = 0, sdr = 0, sdrc = 0, sdd = 0, smu = 0;
#pragma omp simd reduction(+ : sax, say, saz, sdr, sdrc, sdd) reduction(max : smu)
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
            // grad~_i W_ij = F rt: rt = L_i^{-1} r_ij under CSPM (Eq. 4), else r_ij.
            T rtx = drx, rty = dry, rtz = drz, uDotG = udotr, rDotG = r2;
            if constexpr (Corr::active) {
              // symmetricCSPM: L_i^{-1} + q (L_j^{-1} - L_i^{-1}), q = 1/2 (the pair's mean) for a
              // fluid neighbour, and for a boundary one (L_j^{-1} = I) unless wallMean no (q = 0).
              T n0 = m0, n1 = m1, n2 = m2, n3 = m3, n4 = m4, n5 = m5;
              if constexpr (kSymCorr) {
                const T q = T(0.5) * (sfl[k] + (T(1) - sfl[k]) * wallMean);
                n0 = m0 + q * (sl0[k] - m0), n1 = m1 + q * (sl1[k] - m1), n2 = m2 + q * (sl2[k] - m2);
                if constexpr (Dim == 3)
                  n3 = m3 + q * (sl3[k] - m3), n4 = m4 + q * (sl4[k] - m4), n5 = m5 + q * (sl5[k] - m5);
              }
              if constexpr (Dim == 2) {
                rtx = n0 * drx + n1 * drz;
                rtz = n1 * drx + n2 * drz;
                uDotG = dvx * rtx + dvz * rtz;
                rDotG = drx * rtx + drz * rtz;
              } else {
                rtx = n0 * drx + n1 * dry + n2 * drz;
                rty = n1 * drx + n3 * dry + n4 * drz;
                rtz = n2 * drx + n4 * dry + n5 * drz;
                uDotG = dvx * rtx + dvy * rty + dvz * rtz;
                rDotG = drx * rtx + dry * rty + drz * rtz;
              }
            }
            const T rhoSum = rhoi + srho[k];
            const T invD = T(1) / ((r2 + eta2) * rhoSum);
            const T invR = invD * rhoSum;                           // 1/(r^2 + eta^2)
            sdr += sV[k] * udotr * F;                               // Eq. 11, plain gradient
            if constexpr (Corr::active) sdrc += sV[k] * uDotG * F;  // Eq. 11, corrected
            T cu = 0, cr = -(Pi + sP[k]) * sm[k] * F;               // Eq. 12, pressure
            visc.add(sm[k], F, rDotG, udotr, invD, cu, cr);
            sax += cr * rtx + cu * dvx;
            saz += cr * rtz + cu * dvz;
            if constexpr (Dim == 3) say += cr * rty + cu * dvy;
            if constexpr (Turb::active) {
              // Eq. 12, tau term: m_j (tau_i/rho_i^2 + tau_j/rho_j^2) . grad~_i W_ij.
              const T mF = sm[k] * F;
              if constexpr (Dim == 2) {
                const T xx = t0 + st0[k], xz = t1 + st1[k], zz = t2 + st2[k];
                sax += mF * (xx * rtx + xz * rtz);
                saz += mF * (xz * rtx + zz * rtz);
              } else {
                const T xx = t0 + st0[k], xy = t1 + st1[k], xz = t2 + st2[k];
                const T yy = t3 + st3[k], yz = t4 + st4[k], zz = t5 + st5[k];
                sax += mF * (xx * rtx + xy * rty + xz * rtz);
                say += mF * (xy * rtx + yy * rty + yz * rtz);
                saz += mF * (xz * rtx + yz * rty + zz * rtz);
              }
            }
            if constexpr (Diff<T>::active) {
              T lin = 0;  // the part of rho_j - rho_i not diffused
              if constexpr (Diff<T>::hydrostatic) {
                lin = gx * drx + gz * drz;
                if constexpr (Dim == 3) lin += gy * dry;
                lin *= Ki;
              }
              if constexpr (kGrad) {
                if constexpr (Dim == 2)
                  lin = T(0.5) * ((gi0 + sg0[k]) * drx + (gi1 + sg1[k]) * drz);
                else
                  lin = T(0.5) * ((gi0 + sg0[k]) * drx + (gi1 + sg1[k]) * dry + (gi2 + sg2[k]) * drz);
              }
              sdd += diff.term(rhoi, srho[k], sV[k], sfl[k], F, r2 * invR, lin);
            }
            const T mu = r2 < sup2 ? std::abs(udotr) * invR : T(0);
            smu = smu > mu ? smu : mu;
          }
          const double a[3] = {double(sax) + g[0], Dim == 3 ? double(say) + g[1] : 0.0, double(saz) + g[2]};
          ax[i] = real(a[0]);
          ay[i] = real(a[1]);
          az[i] = real(a[2]);
          if constexpr (Corr::active)
            if (prm_.cspmContinuity) sdr = sdrc;  // per particle, not per pair
          drho[i] = real(rho[i] * double(sdr) + diffCoef * double(sdd));
          maxA2 = std::max(maxA2, a[0] * a[0] + a[1] * a[1] + a[2] * a[2]);
          maxMu = std::max(maxMu, double(smu));
        }
      }
    }
    st.maxMu = std::max(st.maxMu, maxMu);
    st.maxAccel2 = std::max(st.maxAccel2, maxA2);
  }

  // Particle shifting (sph/shifting/FickianShifting.hpp): rates.sx/sy/sz = dr_i/dt for the
  // fluid, over the neighbours as pass 2b stages them (positions and volumes).
  void shiftingPass(const ParticleStore& ps, const CellList& cells, Rates& rates) {
    const std::size_t np = ps.size();
    rates.sx.assign(np, real(0));
    rates.sy.assign(np, real(0));
    rates.sz.assign(np, real(0));
    const auto& occ = cells.occupiedCells();
    const std::uint8_t* type = ps.type.data();
    const double *px = ps.x.data(), *py = ps.y.data(), *pz = ps.z.data();
    const real *vx = ps.vx.data(), *vy = ps.vy.data(), *vz = ps.vz.data();
    const double coefH = prm_.shiftingCoefficient * prm_.h, surface = prm_.shiftingFreeSurface;
    const auto ker = ker_;
#pragma omp parallel
    {
      detail::Stage<T>& s = stages_[std::size_t(omp_get_thread_num())];
#pragma omp for schedule(dynamic, 8)
      for (std::size_t ci = 0; ci < occ.size(); ++ci) {
        const std::uint32_t cell = occ[ci];
        const std::uint32_t b = cells.begin(cell), e = cells.end(cell);
        if (!holdsFluid(type, b, e)) continue;
        const auto c = cells.centre(cell);
        const int n = stage<false, true>(ps, cells, cell, s, c);
        for (std::uint32_t i = b; i < e; ++i) {
          if (type[i] != 0) continue;
          double g[3], div;
          concentrationGradient<Dim>(ker, T(px[i] - c[0]), T(py[i] - c[1]), T(pz[i] - c[2]), s.x.data(),
                                     s.y.data(), s.z.data(), s.V.data(), n, g, div);
          const double u = std::sqrt(double(vx[i]) * vx[i] + double(vy[i]) * vy[i] + double(vz[i]) * vz[i]);
          const double k = shiftFactor(Dim, coefH, surface, div, u);
          if (k == 0) continue;
          rates.sx[i] = real(k * g[0]);
          rates.sz[i] = real(k * g[2]);
          if constexpr (Dim == 3) rates.sy[i] = real(k * g[1]);
        }
      }
    }
  }

  PairParams prm_;
  Kernel<Dim, T> ker_;
  Visc<T> visc_;
  Diff<T> diff_;
  DynamicBoundary<T> dbc_;
  ModifiedDynamicBoundary<T> mdbc_;
  Corr corr_;
  Turb turb_;
  std::vector<real> V_, P_, pNew_;
  std::vector<std::uint8_t> sweptBy_;  // the boundary pass: density to follow pressure
  std::array<std::vector<real>, Corr::active ? kSym : 0> Linv_;  // CSPM: L_i^{-1} packed, per particle
  std::array<std::vector<real>, Turb::active ? kSym : 0> tau_;  // SPS: tau_i/rho_i^2 packed (ghosts: owners')
  std::array<std::vector<real>, kGrad ? Dim : 0> gradRho_;      // Antuono: <grad rho>^L_i (2D: x, z)
  std::vector<detail::Stage<T>> stages_;
};

}  // namespace sph
