#pragma once
// Sponge layer (paper Eq. 17-18): an added artificial viscosity in a damping zone at the far
// end of the basin, growing linearly from x0 to x0 + Ls:
//   psi_i = -sum_j m_j Pi_ij grad_i W_ij,  Pi_ij = -alpha (x_i - x0)/Ls h cbar_ij mu_ij / rhobar_ij,
//   mu_ij = u_ij . r_ij / (r_ij^2 + eta^2), only for approaching pairs (u_ij . r_ij < 0).
// Sign: written, as Monaghan's viscosity, so that it always dissipates (the paper's Eq. 18
// prints |u.r| with +grad W; the dissipative sign is this one). cbar = c0 (the speed of
// sound of the run), rhobar = (rho_i + rho_j)/2. Off unless constant/waveProperties names it:
//
//   absorbingZones { end { type sponge; x0 9; length 3; alpha 0.6; } }
#include "core/Dictionary.hpp"
#include "sph/ForceTerm.hpp"

namespace sph {

class SpongeLayer final : public ForceTerm {
 public:
  SpongeLayer(const Dictionary& dict, double h, double c0, int dimension);
  void add(const ParticleStore& ps, const CellList& cells, Rates& rates, double t) override;
  double x0() const { return x0_; }
  double length() const { return length_; }
  double alpha() const { return alpha_; }

 private:
  template <int Dim>
  void addDim(const ParticleStore& ps, const CellList& cells, Rates& rates) const;
  double x0_ = 0, length_ = 0, alpha_ = 0.6, h_ = 0, c0_ = 0;
  int dimension_ = 3;
};

}  // namespace sph
