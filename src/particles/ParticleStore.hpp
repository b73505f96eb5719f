#pragma once
// Structure-of-arrays particle store: the standard fields of DESIGN §3 plus named optional
// fields that a model allocates only when it is switched on.
#include <cstddef>
#include <cstdint>
#include <map>
#include <string>
#include <vector>

#include "core/Types.hpp"

namespace sph {

class ParticleStore {
 public:
  // Standard fields (DESIGN §3). Positions are always float64.
  std::vector<double> x, y, z;
  std::vector<real> vx, vy, vz;
  std::vector<real> rho, p, mass;
  std::vector<std::uint64_t> id;
  std::vector<std::uint8_t> type;
  std::vector<std::uint16_t> group;

  // Case-level metadata written as root attributes of particles.h5.
  std::vector<std::string> groupNames;
  int dimension = 3;
  double dx = 0, h = 0;
  double time = 0;
  std::int64_t timeIndex = 0;

  // Halo copies of other processes' particles (MPI runs, DESIGN §6) are the last `ghosts`
  // entries: read as neighbours, never advanced, checked or written.
  std::size_t ghosts = 0;

  std::size_t size() const { return x.size(); }
  std::size_t owned() const { return x.size() - ghosts; }
  void dropGhosts() {
    resize(owned());
    ghosts = 0;
  }
  void resize(std::size_t n);
  void reserve(std::size_t n);
  void clear() { resize(0); }

  // Appends one particle; optional fields get zero.
  void push_back(double px, double py, double pz, real ux, real uy, real uz, real density, real pressure,
                 real m, std::uint64_t pid, ParticleType t, std::uint16_t g);

  // Named optional fields (eddy viscosity, ...): one real per particle, kept the same length
  // as the standard fields and carried by permute/erase/append.
  std::vector<real>& addField(const std::string& name);
  bool hasField(const std::string& name) const { return fields_.count(name) != 0; }
  std::vector<real>& field(const std::string& name);
  const std::vector<real>& field(const std::string& name) const;
  void removeField(const std::string& name) { fields_.erase(name); }
  const std::map<std::string, std::vector<real>>& fields() const { return fields_; }

  // New order: element i of the result is old element order[i] (for sorting by cell).
  void permute(const std::vector<std::uint32_t>& order);
  // Removes the particles whose flag is non-zero; keeps the order of the others.
  std::size_t eraseFlagged(const std::vector<std::uint8_t>& flag);
  // Appends particles [begin, end) of another store (fields must match).
  void append(const ParticleStore& other, std::size_t begin, std::size_t end);
  void append(const ParticleStore& other) { append(other, 0, other.size()); }

  // Applies f to every per-particle array, standard then optional (for packing and sorting).
  template <class F>
  void forEachArray(F&& f) {
    f(x), f(y), f(z), f(vx), f(vy), f(vz), f(rho), f(p), f(mass), f(id), f(type), f(group);
    for (auto& [name, v] : fields_) f(v);
  }
  template <class F>
  void forEachArray(F&& f) const {
    f(x), f(y), f(z), f(vx), f(vy), f(vz), f(rho), f(p), f(mass), f(id), f(type), f(group);
    for (const auto& [name, v] : fields_) f(v);
  }

  std::uint16_t groupIndex(const std::string& name);  // adds the name if new
  std::uint64_t maxId() const;                        // 0 when empty
  std::size_t count(ParticleType t) const;

 private:
  std::map<std::string, std::vector<real>> fields_;
};

}  // namespace sph
