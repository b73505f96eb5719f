#pragma once
// Helpers for integrator scratch arrays that must follow the store (erase with its flags).
#include <cstdint>
#include <vector>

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

}  // namespace sph
