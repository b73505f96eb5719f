#include "particles/ParticleStore.hpp"

#include <algorithm>

#include "core/Error.hpp"

namespace sph {

namespace {
template <class T>
void permuteVector(std::vector<T>& v, const std::vector<std::uint32_t>& order) {
  std::vector<T> out(order.size());
  for (std::size_t i = 0; i < order.size(); ++i) out[i] = v[order[i]];
  v.swap(out);
}
}  // namespace

void ParticleStore::resize(std::size_t n) {
  forEachArray([n](auto& v) { v.resize(n); });
}

void ParticleStore::reserve(std::size_t n) {
  forEachArray([n](auto& v) { v.reserve(n); });
}

void ParticleStore::push_back(double px, double py, double pz, real ux, real uy, real uz,
                              real density, real pressure, real m, std::uint64_t pid,
                              ParticleType t, std::uint16_t g) {
  x.push_back(px); y.push_back(py); z.push_back(pz);
  vx.push_back(ux); vy.push_back(uy); vz.push_back(uz);
  rho.push_back(density); p.push_back(pressure); mass.push_back(m);
  id.push_back(pid); type.push_back(static_cast<std::uint8_t>(t)); group.push_back(g);
  for (auto& [name, v] : fields_) v.push_back(real(0));
}

std::vector<real>& ParticleStore::addField(const std::string& name) {
  auto& v = fields_[name];
  v.resize(size(), real(0));
  return v;
}

std::vector<real>& ParticleStore::field(const std::string& name) {
  auto it = fields_.find(name);
  if (it == fields_.end()) throw FatalError("No particle field '" + name + "'");
  return it->second;
}

const std::vector<real>& ParticleStore::field(const std::string& name) const {
  auto it = fields_.find(name);
  if (it == fields_.end()) throw FatalError("No particle field '" + name + "'");
  return it->second;
}

void ParticleStore::permute(const std::vector<std::uint32_t>& order) {
  forEachArray([&order](auto& v) { permuteVector(v, order); });
}

std::size_t ParticleStore::eraseFlagged(const std::vector<std::uint8_t>& flag) {
  std::vector<std::uint32_t> keep;
  keep.reserve(size());
  for (std::size_t i = 0; i < size(); ++i)
    if (!flag[i]) keep.push_back(static_cast<std::uint32_t>(i));
  const std::size_t removed = size() - keep.size();
  if (removed) permute(keep);
  return removed;
}

void ParticleStore::append(const ParticleStore& o, std::size_t b, std::size_t e) {
  auto cat = [b, e](auto& dst, const auto& src) { dst.insert(dst.end(), src.begin() + b, src.begin() + e); };
  cat(x, o.x); cat(y, o.y); cat(z, o.z);
  cat(vx, o.vx); cat(vy, o.vy); cat(vz, o.vz);
  cat(rho, o.rho); cat(p, o.p); cat(mass, o.mass);
  cat(id, o.id); cat(type, o.type); cat(group, o.group);
  for (auto& [name, v] : fields_) {
    auto it = o.fields_.find(name);
    if (it != o.fields_.end()) cat(v, it->second);
    else v.resize(size(), real(0));
  }
}

std::uint16_t ParticleStore::groupIndex(const std::string& name) {
  auto it = std::find(groupNames.begin(), groupNames.end(), name);
  if (it != groupNames.end()) return static_cast<std::uint16_t>(it - groupNames.begin());
  groupNames.push_back(name);
  return static_cast<std::uint16_t>(groupNames.size() - 1);
}

std::uint64_t ParticleStore::maxId() const {
  return id.empty() ? 0 : *std::max_element(id.begin(), id.end());
}

std::size_t ParticleStore::count(ParticleType t) const {
  return static_cast<std::size_t>(std::count(type.begin(), type.end(), static_cast<std::uint8_t>(t)));
}

}  // namespace sph
