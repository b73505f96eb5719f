#include "sph/integrators/Symplectic.hpp"

#include <algorithm>
#include <cmath>

#include "sph/CellList.hpp"
#include "sph/integrators/ScratchArrays.hpp"

namespace sph {

void Symplectic::step(ParticleStore& ps, Rates& rates, double dt, const Evaluate& evaluate) {
  x0_.clear();  // scratch not live during the first evaluation
  rates.wantShift = false;
  evaluate(0.0);  // a^n, D^n
  const std::size_t n = ps.size();
  x0_.resize(n);
  y0_.resize(n);
  z0_.resize(n);
  vx0_.resize(n);
  vy0_.resize(n);
  vz0_.resize(n);
  rho0n_.resize(n);
  const double half = 0.5 * dt, rhoMin = rho0_;
  const std::size_t nOwned = ps.owned();  // ghosts are refreshed by their owners, not advanced
  {
    double* x = ps.x.data();
    double* y = ps.y.data();
    double* z = ps.z.data();
    real *vx = ps.vx.data(), *vy = ps.vy.data(), *vz = ps.vz.data(), *rho = ps.rho.data();
    const real *ax = rates.ax.data(), *ay = rates.ay.data(), *az = rates.az.data(), *D = rates.drho.data();
    const std::uint8_t* type = ps.type.data();
    double *x0 = x0_.data(), *y0 = y0_.data(), *z0 = z0_.data();
    real *vx0 = vx0_.data(), *vy0 = vy0_.data(), *vz0 = vz0_.data(), *r0 = rho0n_.data();
    double maxV2 = 0;
#pragma omp parallel for schedule(static) reduction(max : maxV2)
    for (std::size_t i = 0; i < nOwned; ++i) {
      x0[i] = x[i];
      y0[i] = y[i];
      z0[i] = z[i];
      vx0[i] = vx[i];
      vy0[i] = vy[i];
      vz0[i] = vz[i];
      r0[i] = rho[i];
      x[i] += half * vx[i];
      y[i] += half * vy[i];
      z[i] += half * vz[i];
      maxV2 = std::max(maxV2, double(vx[i]) * vx[i] + double(vy[i]) * vy[i] + double(vz[i]) * vz[i]);
      const double rn = rho[i] + half * D[i];
      if (type[i] == 0) {
        rho[i] = real(rn);
        vx[i] += real(half * ax[i]);
        vy[i] += real(half * ay[i]);
        vz[i] += real(half * az[i]);
      } else {
        rho[i] = real(std::max(rn, rhoMin));
      }
    }
    rates.wantShift = true;             // shifting (if on) from the mid-step positions
    evaluate(half * std::sqrt(maxV2));  // a^{n+1/2}, D^{n+1/2}; may re-sort (reorder() below)
  }
  double maxD2 = 0;
  {
    const std::size_t m = ps.owned();
    double* x = ps.x.data();
    double* y = ps.y.data();
    double* z = ps.z.data();
    real *vx = ps.vx.data(), *vy = ps.vy.data(), *vz = ps.vz.data(), *rho = ps.rho.data();
    const real *ax = rates.ax.data(), *ay = rates.ay.data(), *az = rates.az.data(), *D = rates.drho.data();
    const std::uint8_t* type = ps.type.data();
    const double *x0 = x0_.data(), *y0 = y0_.data(), *z0 = z0_.data();
    const real *vx0 = vx0_.data(), *vy0 = vy0_.data(), *vz0 = vz0_.data(), *r0 = rho0n_.data();
    const bool doShift = rates.sx.size() >= m;
    const double limit = shiftLimit_;
#pragma omp parallel for schedule(static) reduction(max : maxD2)
    for (std::size_t i = 0; i < m; ++i) {
      const double eps = -(double(D[i]) / rho[i]) * dt;
      const double rn = r0[i] * (2.0 - eps) / (2.0 + eps);
      if (type[i] == 0) {
        const double ux = vx0[i] + dt * ax[i], uy = vy0[i] + dt * ay[i], uz = vz0[i] + dt * az[i];
        x[i] = x0[i] + half * (vx0[i] + ux);
        y[i] = y0[i] + half * (vy0[i] + uy);
        z[i] = z0[i] + half * (vz0[i] + uz);
        if (doShift) shift(rates, i, dt, limit, x[i], y[i], z[i]);
        vx[i] = real(ux);
        vy[i] = real(uy);
        vz[i] = real(uz);
        rho[i] = real(rn);
      } else {
        x[i] = x0[i] + dt * vx[i];
        y[i] = y0[i] + dt * vy[i];
        z[i] = z0[i] + dt * vz[i];
        rho[i] = real(std::max(rn, rhoMin));
      }
      const double dx = x[i] - x0[i], dy = y[i] - y0[i], dz = z[i] - z0[i];
      maxD2 = std::max(maxD2, dx * dx + dy * dy + dz * dz);
    }
  }
  stepDisplacement_ = std::sqrt(maxD2);
}

void Symplectic::restore(ParticleStore& ps) const {
  restoreState(ps, x0_, y0_, z0_, vx0_, vy0_, vz0_, rho0n_);
}

void Symplectic::reorder(const CellList& cells) {
  if (x0_.size() != cells.order().size()) return;  // scratch not live
  cells.reorder(x0_, bufD_);
  cells.reorder(y0_, bufD_);
  cells.reorder(z0_, bufD_);
  cells.reorder(vx0_, bufR_);
  cells.reorder(vy0_, bufR_);
  cells.reorder(vz0_, bufR_);
  cells.reorder(rho0n_, bufR_);
}

void Symplectic::erase(const std::vector<std::uint8_t>&) { x0_.clear(); }

}  // namespace sph
