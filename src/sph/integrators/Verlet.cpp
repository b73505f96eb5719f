#include "sph/integrators/Verlet.hpp"

#include <algorithm>
#include <cmath>

#include "sph/CellList.hpp"
#include "sph/integrators/ScratchArrays.hpp"

namespace sph {

void Verlet::reset(const ParticleStore& ps) {
  vxm_ = ps.vx;
  vym_ = ps.vy;
  vzm_ = ps.vz;
  rhom_ = ps.rho;
  counter_ = 0;
}

void Verlet::step(ParticleStore& ps, Rates& rates, double dt, const Evaluate& evaluate) {
  if (vxm_.size() != ps.size()) reset(ps);
  rates.wantShift = true;
  evaluate(0.0);  // a^n, D^n
  const std::size_t n = ps.size();
  x0_.resize(n);
  y0_.resize(n);
  z0_.resize(n);
  const bool euler = counter_ == 0;
  counter_ = (counter_ + 1) % verletSteps_;
  const double dt2 = euler ? dt : 2 * dt, hdt2 = 0.5 * dt * dt, rhoMin = rho0_;
  double* x = ps.x.data();
  double* y = ps.y.data();
  double* z = ps.z.data();
  real *vx = ps.vx.data(), *vy = ps.vy.data(), *vz = ps.vz.data(), *rho = ps.rho.data();
  const real *ax = rates.ax.data(), *ay = rates.ay.data(), *az = rates.az.data(), *D = rates.drho.data();
  const std::uint8_t* type = ps.type.data();
  double *x0 = x0_.data(), *y0 = y0_.data(), *z0 = z0_.data();
  real *vxm = vxm_.data(), *vym = vym_.data(), *vzm = vzm_.data(), *rhom = rhom_.data();
  const bool doShift = rates.sx.size() >= ps.owned();
  const double limit = shiftLimit_;
  double maxD2 = 0;
#pragma omp parallel for schedule(static) reduction(max : maxD2)
  for (std::size_t i = 0; i < ps.owned(); ++i) {
    x0[i] = x[i];
    y0[i] = y[i];
    z0[i] = z[i];
    // Base of the velocity and density updates: level n (Euler) or n-1 (Verlet).
    const double rb = euler ? double(rho[i]) : double(rhom[i]);
    const double rn = rb + dt2 * D[i];
    rhom[i] = rho[i];
    if (type[i] == 0) {
      x[i] += dt * vx[i] + hdt2 * ax[i];
      y[i] += dt * vy[i] + hdt2 * ay[i];
      z[i] += dt * vz[i] + hdt2 * az[i];
      if (doShift) shift(rates, i, dt, limit, x[i], y[i], z[i]);
      const double ux = (euler ? double(vx[i]) : double(vxm[i])) + dt2 * ax[i];
      const double uy = (euler ? double(vy[i]) : double(vym[i])) + dt2 * ay[i];
      const double uz = (euler ? double(vz[i]) : double(vzm[i])) + dt2 * az[i];
      vxm[i] = vx[i];
      vym[i] = vy[i];
      vzm[i] = vz[i];
      vx[i] = real(ux);
      vy[i] = real(uy);
      vz[i] = real(uz);
      rho[i] = real(rn);
    } else {
      x[i] += dt * vx[i];
      y[i] += dt * vy[i];
      z[i] += dt * vz[i];
      vxm[i] = vx[i];
      vym[i] = vy[i];
      vzm[i] = vz[i];
      rho[i] = real(std::max(rn, rhoMin));
    }
    const double dx = x[i] - x0[i], dy = y[i] - y0[i], dz = z[i] - z0[i];
    maxD2 = std::max(maxD2, dx * dx + dy * dy + dz * dz);
  }
  stepDisplacement_ = std::sqrt(maxD2);
}

void Verlet::restore(ParticleStore& ps) const { restoreState(ps, x0_, y0_, z0_, vxm_, vym_, vzm_, rhom_); }

void Verlet::reorder(const CellList& cells) {
  const std::size_t n = cells.order().size();
  if (vxm_.size() == n) {
    cells.reorder(vxm_, bufR_);
    cells.reorder(vym_, bufR_);
    cells.reorder(vzm_, bufR_);
    cells.reorder(rhom_, bufR_);
  }
  if (x0_.size() == n) {
    cells.reorder(x0_, bufD_);
    cells.reorder(y0_, bufD_);
    cells.reorder(z0_, bufD_);
  }
}

void Verlet::erase(const std::vector<std::uint8_t>& flags) {
  eraseFlaggedEntries(vxm_, flags);
  eraseFlaggedEntries(vym_, flags);
  eraseFlaggedEntries(vzm_, flags);
  eraseFlaggedEntries(rhom_, flags);
  x0_.clear();
  y0_.clear();
  z0_.clear();
}

}  // namespace sph
