#pragma once
// Particles to and from byte buffers for MPI messages: whole records (every standard and
// optional field, for migration and new ghosts) or a few fields (halo updates).
#include <cstddef>
#include <cstdint>
#include <cstring>
#include <type_traits>
#include <vector>

#include "particles/ParticleStore.hpp"

namespace sph {

// Bytes of one whole particle record of this store.
std::size_t recordBytes(const ParticleStore& ps);
// Appends the records of particles idx to `out`.
void packRecords(const ParticleStore& ps, const std::vector<std::uint32_t>& idx, std::vector<char>& out);
// Appends the records in `in` to the store; returns how many.
std::size_t unpackRecords(ParticleStore& ps, const std::vector<char>& in);

// Field subsets: elements idx of each array, array after array.
template <class... V>
void packFields(const std::vector<std::uint32_t>& idx, std::vector<char>& out, const V&... arrays) {
  std::size_t bytes = 0;
  ((bytes += sizeof(typename V::value_type)), ...);
  out.resize(idx.size() * bytes);
  char* dst = out.data();
  auto one = [&](const auto& a) {
    using T = typename std::decay_t<decltype(a)>::value_type;
    T* d = reinterpret_cast<T*>(dst);
    for (std::size_t k = 0; k < idx.size(); ++k) std::memcpy(d + k, &a[idx[k]], sizeof(T));
    dst += idx.size() * sizeof(T);
  };
  (one(arrays), ...);
}

// Writes what packFields wrote for idx.size() particles into elements idx of the arrays.
template <class... V>
void unpackFields(const std::vector<std::uint32_t>& idx, const char* src, V&... arrays) {
  auto one = [&](auto& a) {
    using T = typename std::decay_t<decltype(a)>::value_type;
    for (std::size_t k = 0; k < idx.size(); ++k) std::memcpy(&a[idx[k]], src + k * sizeof(T), sizeof(T));
    src += idx.size() * sizeof(T);
  };
  (one(arrays), ...);
}

}  // namespace sph
