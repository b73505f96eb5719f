#include "parallel/ParticlePacking.hpp"

#include "core/Error.hpp"

namespace sph {

std::size_t recordBytes(const ParticleStore& ps) {
  std::size_t b = 0;
  ps.forEachArray([&](const auto& v) { b += sizeof(typename std::decay_t<decltype(v)>::value_type); });
  return b;
}

void packRecords(const ParticleStore& ps, const std::vector<std::uint32_t>& idx, std::vector<char>& out) {
  const std::size_t rb = recordBytes(ps), base = out.size();
  out.resize(base + idx.size() * rb);
  std::size_t off = 0;
  ps.forEachArray([&](const auto& v) {
    using T = typename std::decay_t<decltype(v)>::value_type;
    for (std::size_t k = 0; k < idx.size(); ++k)
      std::memcpy(out.data() + base + k * rb + off, &v[idx[k]], sizeof(T));
    off += sizeof(T);
  });
}

std::size_t unpackRecords(ParticleStore& ps, const std::vector<char>& in) {
  const std::size_t rb = recordBytes(ps);
  if (in.size() % rb) throw FatalError("unpackRecords: a message that is not whole particle records");
  const std::size_t count = in.size() / rb, old = ps.size();
  const std::size_t ghosts = ps.ghosts;
  ps.resize(old + count);
  ps.ghosts = ghosts;
  std::size_t off = 0;
  ps.forEachArray([&](auto& v) {
    using T = typename std::decay_t<decltype(v)>::value_type;
    for (std::size_t k = 0; k < count; ++k) std::memcpy(&v[old + k], in.data() + k * rb + off, sizeof(T));
    off += sizeof(T);
  });
  return count;
}

}  // namespace sph
