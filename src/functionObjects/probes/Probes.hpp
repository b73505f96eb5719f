#pragma once
// probes (DESIGN §7): pressure and velocity at fixed points, SPH-interpolated from the fluid
// particles with a Shepard-normalised kernel sum (Shepard 1968; Liu & Liu 2003 §4.3),
//   f(r) = sum_j V_j f_j W(r - r_j) / sum_j V_j W(r - r_j),   V_j = m_j / rho_j,
// Wendland C2 with the run's h (paper Eq. 5). Walls, paddles and structures do not
// contribute, so a probe on a wall face reads the fluid beside it. A probe with no fluid
// within 2h writes 0 (p) and (0 0 0) (U): gauge pressure of air, no NaN.
//
//   NAME { type probes; fields (p U); probeLocations ((x y z) ...); writeInterval 0.0005; }
//
// Writes postProcessing/NAME/<startTime>/p.dat and U.dat (OpenFOAM's probes layout). In 2D
// the y coordinate of a location is ignored.
#include <memory>
#include <vector>

#include "functionObjects/FunctionObject.hpp"
#include "functionObjects/probes/ProbeFile.hpp"

namespace sph {

class Probes : public FunctionObject {
 public:
  Probes(const std::string& name, const Dictionary& dict, const FunctionObjectContext& ctx);
  void finish() override;

  // Interpolates at every location from `ps` (what sample() writes); results below.
  void interpolate(const ParticleStore& ps);
  const std::vector<Vec3>& locations() const { return locations_; }
  double p(std::size_t probe) const { return p_[probe]; }
  const Vec3& U(std::size_t probe) const { return U_[probe]; }
  double shepardSum(std::size_t probe) const { return shepard_[probe]; }  // sum_j V_j W

 protected:
  void sample(const ParticleStore& ps, double time) override;

 private:
  template <int Dim>
  void accumulate(const ParticleStore& ps);

  std::vector<Vec3> locations_;
  Vec3 boxMin_, boxMax_;  // the probes' supports together, for an early cut
  double h_ = 0;
  int dimension_ = 3, threads_ = 1;
  bool writeP_ = false, writeU_ = false;
  std::unique_ptr<ProbeFile> pFile_, UFile_;
  std::vector<double> p_, shepard_;
  std::vector<Vec3> U_;
  std::size_t stride_ = 0;   // doubles per thread in acc_ (padded against false sharing)
  std::vector<double> acc_;  // per thread and probe: sum VW, sum VWp, sum VWu (3)
};

}  // namespace sph
