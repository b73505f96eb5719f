#pragma once
// The points of the geometry entries while a case is built, hashed by cell of size dx: a later
// entry replaces earlier points it overlaps (closer than dx/2), `cut` removes what lies inside
// its shape, and fluid too close to a boundary particle is found quickly.
#include <cmath>
#include <cstdint>
#include <unordered_map>
#include <vector>

#include "core/Types.hpp"

namespace sph {

class PointSet {
 public:
  explicit PointSet(double dx) : dx_(dx) {}
  struct Item {
    Vec3 p;
    int entry;
    int group;
    bool alive;
    double volume;  // its cell in dx^dim: the particle's mass factor
  };
  std::vector<Item> items;

  // Adds a point, removing those closer than dx/2 (of earlier entries, or of this one where
  // two faces' layers meet); those that `spare` selects only if closer than dx/4.
  template <class Spare>
  void add(const Vec3& p, int entry, int group, double volume, const Spare& spare) {
    forNear(p, [&](Item& it) {
      const double r = (spare(it) ? 0.25 : 0.5) * dx_ * (1 - 1e-9);
      if ((it.p - p).norm() < r) it.alive = false;
    });
    cells_[key(cell(p.x()), cell(p.y()), cell(p.z()))].push_back(items.size());
    items.push_back({p, entry, group, true, volume});
  }
  void add(const Vec3& p, int entry, int group, double volume) {
    add(p, entry, group, volume, [](const Item&) { return false; });
  }
  // Whether a live point that `sel` selects lies closer than r (<= dx) to p.
  template <class Sel>
  bool hasNear(const Vec3& p, double r, const Sel& sel) {
    bool found = false;
    forNear(p, [&](Item& it) { found = found || (sel(it) && (it.p - p).norm() < r); });
    return found;
  }
  // Calls f on every live point closer than r (<= dx) to p.
  template <class F>
  void forEachNear(const Vec3& p, double r, const F& f) {
    forNear(p, [&](Item& it) {
      if ((it.p - p).norm() < r) f(it);
    });
  }
  // Kills the points that `victim` selects lying closer than r (<= dx) to a point `near`
  // selects; returns how many.
  template <class Victim, class Near>
  std::size_t removeCloseTo(const Victim& victim, const Near& near, double r) {
    std::size_t n = 0;
    for (auto& it : items) {
      if (!it.alive || !victim(it)) continue;
      if (hasNear(it.p, r, near)) {
        it.alive = false;
        ++n;
      }
    }
    return n;
  }
  template <class Inside>
  void removeInside(const Inside& inside) {
    for (auto& it : items)
      if (it.alive && inside(it)) it.alive = false;
  }

 private:
  long long cell(double v) const { return std::llround(std::floor(v / dx_)); }
  static long long key(long long i, long long j, long long k) { return (i * 1000003LL + j) * 1000033LL + k; }
  template <class F>
  void forNear(const Vec3& p, const F& f) {
    const long long i = cell(p.x()), j = cell(p.y()), k = cell(p.z());
    for (long long a = i - 1; a <= i + 1; ++a)
      for (long long b = j - 1; b <= j + 1; ++b)
        for (long long c = k - 1; c <= k + 1; ++c) {
          auto it = cells_.find(key(a, b, c));
          if (it == cells_.end()) continue;
          for (std::size_t idx : it->second)
            if (items[idx].alive) f(items[idx]);
        }
  }
  double dx_;
  std::unordered_map<long long, std::vector<std::size_t>> cells_;
};

}  // namespace sph
