#include "motion/TankMotion.hpp"

namespace sph {

void TankMotion::add(const ParticleStore& ps, const CellList&, Rates& rates, double t) {
  const Vec3 a = acceleration(t);
  const real fx = real(-a.x()), fy = real(dimension_ == 2 ? 0.0 : -a.y()), fz = real(-a.z());
  const std::uint8_t* type = ps.type.data();
  real *ax = rates.ax.data(), *ay = rates.ay.data(), *az = rates.az.data();
  const std::size_t n = ps.owned();
#pragma omp parallel for schedule(static)
  for (std::size_t i = 0; i < n; ++i)
    if (type[i] == 0) {
      ax[i] += fx;
      ay[i] += fy;
      az[i] += fz;
    }
}

std::unique_ptr<TankMotion> TankMotion::read(const Dictionary& d, int dimension) {
  const Dictionary& m = d.subDict("tankMotion");
  const std::string type = m.getWord("type");
  if (!Selector::instance().has(type))
    m.error("type", "Unknown tank motion '" + type + "'; valid: " + joinNames(Selector::instance().names()));
  return Selector::instance().create(type, "tank motion", m, dimension);
}

}  // namespace sph
