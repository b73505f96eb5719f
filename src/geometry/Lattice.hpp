#pragma once
// Particle lattices: fluid points of spacing dx inside a box, and layered wall points on a
// box's faces (the paper's staggered layers, §2.3.1).
#include <array>
#include <vector>

#include "core/Types.hpp"

namespace sph {

// Points with the volume of each one's cell, in dx^dimension (the particles' mass factor).
struct FittedPoints {
  std::vector<Vec3> points;
  std::vector<double> volume;
};
// A fluid box's points (2D: the x–z plane, y = 0), fitted to the box as fitBoxLattice (per
// axis n = max(1, round(side / dx)) points at the spacing side / n, half a spacing inside every
// face), all of them. So the box holds its volume exactly and its particles are about dx from
// the walls laid on its faces whatever its size. Laid at dx from the lower corner, a 0.585 m
// side at dx 0.03125 put the last column 0.72 dx from the side wall, and fluid went through the
// wall beside the paddle within 1 s; a 0.5 m depth at dx 0.04 was 0.48 m.
// The box is also cut, per axis, at `planes` (the faces of solid boxes inside it): each piece
// is fitted as a whole box is, and one under dx/2 long holds no points. So the fluid stands
// about dx from those bodies' outer points as it does from the walls; fitted to the basin
// alone, the breakwater's faces were 0.86-1.46 dx from the fluid. Planes outside (min, max)
// are ignored.
FittedPoints fillBoxLattice(const Vec3& min, const Vec3& max, double dx, int dimension,
                            const std::array<std::vector<double>, 3>& planes = {});

// A solid box's own lattice: per axis n = max(1, round(side / dx)) points at the spacing
// side / n, half a spacing inside both faces, so whatever the box's size the fluid lattice
// laid against either face (dx/2 off it) is about dx from the body's outer points, never 1.5 dx
// (a 0.03 m plate at dx 0.02 made one column 1.5 dx off the fluid: still water climbed it by
// dx within 0.6 s). Only points within `layers` of a face are kept.
std::vector<Vec3> fitBoxLattice(const Vec3& min, const Vec3& max, double dx, int dimension, int layers);
// fitBoxLattice's points per axis (2D: 1 along y).
std::array<long, 3> fitBoxCounts(const Vec3& min, const Vec3& max, double dx, int dimension);

struct WallLayout {
  int layers = 2;             // number of boundary layers
  double layerSpacing = 1.0;  // normal distance between layers, in units of dx
  bool stagger = true;        // odd layers shifted by dx/2 along the face
  // Faces without wall, index 0..5 = xMin xMax yMin yMax zMin zMax (2D ignores y faces).
  std::array<bool, 6> open{};
};

// Wall points outside the faces of [min, max]: layer k lies at the normal distance
// (1/2 + k·layerSpacing)·dx outside each closed face, so the fluid lattice (dx/2 inside)
// and the first layer are dx apart. Edges and corners are filled, without duplicates.
std::vector<Vec3> boxWallLattice(const Vec3& min, const Vec3& max, double dx, int dimension,
                                 const WallLayout& layout);

}  // namespace sph
