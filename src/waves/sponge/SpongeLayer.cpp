#include "waves/sponge/SpongeLayer.hpp"

#include <cmath>

#include "sph/kernels/WendlandC2.hpp"

namespace sph {

SpongeLayer::SpongeLayer(const Dictionary& d, double h, double c0, int dimension)
    : h_(h), c0_(c0), dimension_(dimension) {
  x0_ = d.getScalar("x0");
  length_ = d.getScalar("length");
  if (!(length_ > 0)) d.error("length", "expected the sponge length Ls > 0 [m]");
  alpha_ = d.getScalarOr("alpha", 0.6);
  if (!(alpha_ >= 0)) d.error("alpha", "expected alpha >= 0 (the paper's 0.6)");
}

void SpongeLayer::add(const ParticleStore& ps, const CellList& cells, Rates& rates, double /*t*/) {
  if (dimension_ == 2)
    addDim<2>(ps, cells, rates);
  else
    addDim<3>(ps, cells, rates);
}

template <int Dim>
void SpongeLayer::addDim(const ParticleStore& ps, const CellList& cells, Rates& rates) const {
  const WendlandC2<Dim> kernel(h_);
  const auto& occ = cells.occupiedCells();
  const double sup2 = 4 * h_ * h_, eta2 = 0.01 * h_ * h_, reach = 0.5 * cells.cellSize();
  const double *x = ps.x.data(), *y = ps.y.data(), *z = ps.z.data();
  const real *vx = ps.vx.data(), *vy = ps.vy.data(), *vz = ps.vz.data(), *rho = ps.rho.data(),
             *m = ps.mass.data();
  const std::uint8_t* type = ps.type.data();
  real *ax = rates.ax.data(), *ay = rates.ay.data(), *az = rates.az.data();
#pragma omp parallel for schedule(dynamic, 8)
  for (std::size_t ci = 0; ci < occ.size(); ++ci) {
    const std::uint32_t cell = occ[ci];
    if (cells.centre(cell)[0] + reach < x0_) continue;  // the whole cell before the sponge
    for (std::uint32_t i = cells.begin(cell); i < cells.end(cell); ++i) {
      if (type[i] != 0 || x[i] <= x0_) continue;
      const double s = alpha_ * std::min(1.0, (x[i] - x0_) / length_) * h_ * c0_;
      double a[3] = {0, 0, 0};
      cells.forEachRange(cell, [&](std::uint32_t b, std::uint32_t e) {
        for (std::uint32_t j = b; j < e; ++j) {
          const double r[3] = {x[i] - x[j], Dim == 3 ? y[i] - y[j] : 0.0, z[i] - z[j]};
          const double r2 = r[0] * r[0] + r[1] * r[1] + r[2] * r[2];
          if (r2 >= sup2 || j == i) continue;
          const double u[3] = {double(vx[i]) - vx[j], Dim == 3 ? double(vy[i]) - vy[j] : 0.0,
                               double(vz[i]) - vz[j]};
          const double ur = u[0] * r[0] + u[1] * r[1] + u[2] * r[2];
          if (ur >= 0) continue;  // receding pairs: no damping (Eq. 18)
          const double Pi = -s * (ur / (r2 + eta2)) / (0.5 * (double(rho[i]) + rho[j]));
          const double F = kernel.gradFactor(std::sqrt(r2));  // grad_i W = F r_ij
          for (int d = 0; d < 3; ++d) a[d] -= double(m[j]) * Pi * F * r[d];
        }
      });
      ax[i] += real(a[0]);
      if (Dim == 3) ay[i] += real(a[1]);
      az[i] += real(a[2]);
    }
  }
}

}  // namespace sph
