#pragma once
// Helpers for integrator scratch arrays that must follow the store (erase with its flags).
#include <algorithm>
#include <cstdint>
#include <vector>

#include "particles/ParticleStore.hpp"

namespace sph {

// Removes the elements whose flag is non-zero, keeping the order (as ParticleStore::eraseFlagged).
template <class T>
void eraseFlaggedEntries(std::vector<T>& v, const std::vector<std::uint8_t>& flags) {
  if (v.size() != flags.size()) return;
  std::size_t k = 0;
  for (std::size_t i = 0; i < v.size(); ++i)
    if (!flags[i]) v[k++] = v[i];
  v.resize(k);
}

// Puts saved positions, velocities and densities back into the store (a failed step).
inline void restoreState(ParticleStore& ps, const std::vector<double>& x, const std::vector<double>& y,
                         const std::vector<double>& z, const std::vector<real>& vx,
                         const std::vector<real>& vy, const std::vector<real>& vz,
                         const std::vector<real>& rho) {
  const std::size_t n = std::min(ps.owned(), x.size());
  for (std::size_t i = 0; i < n; ++i) {
    ps.x[i] = x[i];
    ps.y[i] = y[i];
    ps.z[i] = z[i];
    ps.vx[i] = vx[i];
    ps.vy[i] = vy[i];
    ps.vz[i] = vz[i];
    ps.rho[i] = rho[i];
  }
}

}  // namespace sph
