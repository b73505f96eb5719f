#pragma once
// The boxes that split space between processes (DESIGN §6): box r is owned by process r.
// The boxes tile all of space (outer faces at +-1e300), so every point has one owner: a point
// belongs to the box with lower <= p < upper in each direction (2D: y is ignored).
// Written in each processor time folder as uniform/decomposition, so that a restart and
// reconstructCase see the cuts in force when the folder was written.
#include <filesystem>
#include <string>
#include <vector>

#include "core/Types.hpp"

namespace sph {

inline constexpr double unboundedCoordinate = 1e300;
inline constexpr const char* decompositionFile = "uniform/decomposition";

struct Box {
  Vec3 lower{-unboundedCoordinate, -unboundedCoordinate, -unboundedCoordinate};
  Vec3 upper{unboundedCoordinate, unboundedCoordinate, unboundedCoordinate};
  bool contains(double x, double y, double z, int dim) const {
    return x >= lower[0] && x < upper[0] && z >= lower[2] && z < upper[2] &&
           (dim == 2 || (y >= lower[1] && y < upper[1]));
  }
  // Squared distance from a point to the box (0 inside).
  double distance2(double x, double y, double z, int dim) const;
};

struct Subdomains {
  std::string method;
  int dimension = 3;
  std::vector<Box> boxes;

  int size() const { return int(boxes.size()); }
  // The process that owns point p (-1 if none: cannot happen for a tiling).
  int owner(double x, double y, double z) const;
  // The dictionary text of uniform/decomposition.
  std::string text() const;
  static Subdomains read(const std::filesystem::path& timeDir);
};

}  // namespace sph
