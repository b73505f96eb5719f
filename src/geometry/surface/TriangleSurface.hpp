#pragma once
// A closed triangle surface for particle generation: inside by ray parity along z (a
// crossing count, so the triangles' orientation, and thus flipped normals, do not matter);
// the nearest point within a radius from a uniform grid of triangles (cells of `cellSize`),
// and beyond it with a VTK cell locator.
#include <vtkCellLocator.h>
#include <vtkPolyData.h>
#include <vtkSmartPointer.h>

#include <array>
#include <cstdint>
#include <unordered_map>
#include <vector>

#include "core/Types.hpp"

namespace sph {

class TriangleSurface {
 public:
  TriangleSurface(vtkSmartPointer<vtkPolyData> surface, double cellSize);
  // Heights where the vertical line through (x, y) crosses the surface, ascending.
  std::vector<double> crossings(double x, double y) const;
  bool inside(const Vec3& p) const;
  // Nearest point of the surface within `radius` of p; false when there is none.
  bool closestWithin(const Vec3& p, double radius, Vec3& closest) const;
  Vec3 closest(const Vec3& p) const;
  const Vec3& min() const { return lo_; }
  const Vec3& max() const { return hi_; }
  std::size_t size() const { return tri_.size(); }

 private:
  vtkSmartPointer<vtkPolyData> surface_;
  vtkSmartPointer<vtkCellLocator> locator_;
  std::vector<std::array<Vec3, 3>> tri_;
  Vec3 lo_, hi_;
  double ex_ = 0, ey_ = 0;  // the rays' offset from the lattice lines (off edges and vertices)
  long nx_ = 1, ny_ = 1;
  double bx_ = 1, by_ = 1;                        // bin sizes
  std::vector<std::vector<std::uint32_t>> bins_;  // triangles overlapping each x–y bin
  double cell_;                                   // 3D grid for nearest-point queries
  std::unordered_map<long long, std::vector<std::uint32_t>> grid_;
  mutable std::vector<std::uint32_t> stamp_;  // de-duplication of triangles in one query
  mutable std::uint32_t query_ = 0;
};

}  // namespace sph
