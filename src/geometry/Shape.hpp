#pragma once
// Geometry entries of system/setupDict (run-time selected by `type`): a shape knows its
// inside, its bounding box, and how to lay fluid and boundary particles.
#include <array>
#include <filesystem>
#include <limits>
#include <memory>
#include <string>
#include <utility>
#include <vector>

#include "core/Dictionary.hpp"
#include "core/Registry.hpp"
#include "geometry/Lattice.hpp"

namespace sph {

struct LatticeContext {
  double dx = 0;
  int dimension = 3;
  WallLayout wallLayout;                // defaults from setupDict's wallLayout, overridable per entry
  std::filesystem::path caseDir = ".";  // surfaces are read from caseDir/constant/geometry
};

// How a fluid entry's lattice is fitted: below its `level` (the free surface; NaN: none), and to
// the faces of the solid boxes inside it (per axis, the planes' coordinates).
struct FluidFit {
  double level = std::numeric_limits<double>::quiet_NaN();
  std::array<std::vector<double>, 3> planes;
};

class Shape {
 public:
  using Selector = Registry<Shape, const Dictionary&, const LatticeContext&>;
  virtual ~Shape() = default;
  virtual bool inside(const Vec3& p) const = 0;
  // Fluid lattice points inside the shape and below fit.level, with their cells. A box fits its
  // lattice to the level and to fit.planes (Lattice.hpp: fillBoxLattice); other shapes cut
  // at the level, on the plain lattice (cells of dx^dim).
  virtual FittedPoints fluidPoints(const FluidFit& fit) const = 0;
  // Walls around the shape with fluid inside it (a tank): layers outside its faces.
  virtual std::vector<Vec3> containerWallPoints() const = 0;
  // A solid body with fluid outside (a structure): layers inside its surface.
  virtual std::vector<Vec3> solidBodyPoints() const = 0;
  // Fluid fitted to a solid body: `layers` layers at (k + 1/2) dx outside its surface, as its
  // own layers lie inside, with their cells (in dx^dim); and the distance from the surface that
  // says which lattice fluid they replace (those closer than layers·dx). Empty for shapes whose
  // faces the lattice already follows (a box).
  virtual FittedPoints fluidLayerPoints(int /*layers*/) const { return {}; }
  virtual double fluidLayerDistance(const Vec3& /*p*/) const { return 0; }
  // Volume of one boundary particle in units of dx^dim: the layers' normal spacing (in dx),
  // so that layers closer than dx carry proportionally less mass (V = m / rho stays the
  // volume each particle stands for).
  virtual double boundaryVolumeFactor() const { return 1.0; }
  // Bounding box (min, max) of the shape's inside.
  virtual std::pair<Vec3, Vec3> bounds() const = 0;
  // Vectors from a boundary particle at p to its wall's surface, nearest first: the mirror of
  // p across the surface is p + 2 v (the ghost node of English et al. 2022's boundary,
  // docs/boundaries.md). The builder keeps the first whose mirror lies where fluid may be.
  virtual std::vector<Vec3> toWallCandidates(const Vec3& p) const = 0;

  static std::unique_ptr<Shape> create(const Dictionary& d, const LatticeContext& ctx);
};

}  // namespace sph
