#pragma once
// surfacePressureForces: force and moment of the fluid's pressure on a body, integrated over
// its surface, as the paper takes the cylinder's load (§6: "integrating the pressure around the
// cylinder", the shear neglected):
//   F = -sum_s p_s n_s A_s,   M = sum_s (r_s - CofR) x (-p_s n_s A_s),
// over points s on the surface (CylinderSurface.hpp). p_s is the fluid's pressure at the
// point, Shepard-interpolated with the hydrostatic part carried to it as the modified DBC
// interpolates a wall's pressure (paper Eq. 14-15):
//   p_s = sum_j V_j (p_j + rho_j g . (r_s - r_j)) W_sj / sum_j V_j W_sj,
// over fluid particles only, and 0 where that is negative or no fluid is within 2h (air).
// At a fixed wall the dynamic pressure's normal gradient vanishes, so the half support's
// offset (0.42 h, docs of probes) errs at second order only. Gravity is the run's g; a
// moving tank's frame acceleration is not added. Periodic images are not taken.
//
//   NAME { type surfacePressureForces; surface { type cylinder; point1 (..); point2 (..);
//          radius r; } CofR (0 0 0); spacing 0.02; writeInterval 0.01; }
//
// `spacing` (default h/3) sets the points' spacing. `offset` (default 0, below 2h) centres each
// kernel sum that far out along the normal, in the fluid beyond the wall's disordered first
// layer, and still carries the hydrostatic part to the face: the dynamic part is then read
// there, which a fixed wall's zero normal gradient allows to second order in the offset. Writes
// postProcessing/NAME/<startTime>/ force.dat and moment.dat: Time x y z (the pressure's load; per metre of
// width in 2D).
#include <fstream>
#include <vector>

#include "functionObjects/FunctionObject.hpp"
#include "functionObjects/surfacePressureForces/CylinderSurface.hpp"

namespace sph {

class SurfacePressureForces : public FunctionObject {
 public:
  SurfacePressureForces(const std::string& name, const Dictionary& dict, const FunctionObjectContext& ctx);
  void finish() override;

  // Computes the pressures at the points and the loads from `ps` (what sample() writes).
  void compute(const ParticleStore& ps);
  const Vec3& force() const { return F_; }
  const Vec3& moment() const { return M_; }
  const SurfaceSamples& samples() const { return s_; }
  double pressure(std::size_t point) const { return p_[point]; }

 protected:
  void sample(const ParticleStore& ps, double time) override;

 private:
  template <int Dim>
  void accumulate(const ParticleStore& ps, std::vector<double>& sums) const;

  SurfaceSamples s_;
  Vec3 cofr_{0, 0, 0}, lo_, hi_, F_{0, 0, 0}, M_{0, 0, 0};
  double h_ = 0, offset_ = 0;
  int dimension_ = 3;
  std::vector<double> p_;
  std::ofstream force_, moment_;
};

}  // namespace sph
