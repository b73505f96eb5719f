#pragma once
// Points that sample the lateral face of a cylinder for a pressure integral: rings spaced about
// `spacing` along the axis and round it, each point at the centre of its patch, with the patch's
// outward normal and area. In 2D the cylinder's axis must be along y: the points lie on its circle
// in the x-z plane and the "area" is the arc length (per metre of width).
//
//   surface { type cylinder; point1 (x y z); point2 (x y z); radius r; }
//
// (the same keys as setupDict's cylinder entry; its end discs are not sampled).
#include <vector>

#include "core/Dictionary.hpp"

namespace sph {

struct SurfaceSamples {
  std::vector<Vec3> points, normals;  // normals point out of the body, into the fluid
  std::vector<double> areas;
};

SurfaceSamples cylinderSurface(const Dictionary& surface, int dimension, double spacing);

}  // namespace sph
