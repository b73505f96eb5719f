#pragma once
// forces (DESIGN §7): force and moment of the fluid on boundary particles, summed over the
// particles: each boundary particle k takes the momentum equation's pair terms (Eq. 12) from
// its fluid neighbours j (surfacePressureForces integrates the pressure over the face instead,
// as the paper's §6 does),
//   F_k^p = -m_k sum_j m_j (p_k/rho_k^2 + p_j/rho_j^2) grad_k W_kj,
//   F_k^v =  m_k sum_j 4 nu m_j (r_kj . grad_k W_kj) u_kj / ((rho_k + rho_j)(r_kj^2 + psi^2)),
// Wendland C2 with the run's h, psi = 0.1 h; F = sum_k F_k, M = sum_k (r_k - CofR) x F_k.
// Which particles: the boundary groups named in `patches` (setupDict entry names), optionally
// only those inside `region { min (..); max (..); }` (a side of a tank).
//
//   NAME { type forces; patches (obstacle); CofR (0 0 0); writeInterval 0.001; }
//
// Writes postProcessing/NAME/<startTime>/force.dat and moment.dat: Time total_x total_y
// total_z pressure_x pressure_y pressure_z viscous_x viscous_y viscous_z. In 2D the values
// are per metre of width (the particle masses are).
#include <array>
#include <fstream>
#include <memory>
#include <vector>

#include "functionObjects/FunctionObject.hpp"

namespace sph {

class Forces : public FunctionObject {
 public:
  Forces(const std::string& name, const Dictionary& dict, const FunctionObjectContext& ctx);
  void finish() override;

  // Computes the loads from `ps` (what sample() writes): pressure and viscous parts.
  void compute(const ParticleStore& ps);
  const Vec3& pressureForce() const { return Fp_; }
  const Vec3& viscousForce() const { return Fv_; }
  const Vec3& pressureMoment() const { return Mp_; }
  const Vec3& viscousMoment() const { return Mv_; }

 protected:
  void sample(const ParticleStore& ps, double time) override;

 private:
  template <int Dim>
  void computeDim(const ParticleStore& ps);
  void writeRow(std::ofstream& os, double time, const Vec3& p, const Vec3& v);

  std::vector<std::string> patches_;
  std::string patchesFile_;  // where `patches` was given, for the message of an unknown group
  int patchesLine_ = 0;
  bool hasRegion_ = false;
  Vec3 regionMin_, regionMax_, cofr_{0, 0, 0};
  double h_ = 0, nu_ = 1e-6;
  int dimension_ = 3;
  Vec3 Fp_{0, 0, 0}, Fv_{0, 0, 0}, Mp_{0, 0, 0}, Mv_{0, 0, 0};
  std::ofstream force_, moment_;
  std::vector<std::size_t> selected_, nearby_;
};

}  // namespace sph
