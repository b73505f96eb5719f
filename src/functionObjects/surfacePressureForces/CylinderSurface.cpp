#include "functionObjects/surfacePressureForces/CylinderSurface.hpp"

#include <Eigen/Geometry>
#include <cmath>
#include <numbers>

namespace sph {

SurfaceSamples cylinderSurface(const Dictionary& d, int dimension, double spacing) {
  const std::string type = d.getWord("type");
  if (type != "cylinder") d.error("type", "Unknown surface type '" + type + "'; valid: cylinder");
  const Vec3 p1 = d.getVector("point1"), p2 = d.getVector("point2");
  const double r = d.getScalar("radius");
  if (!(r > 0)) d.error("radius", "expected a radius > 0, got " + std::to_string(r));
  const double length = (p2 - p1).norm();
  if (!(length > 0)) d.error("point2", "expected point2 apart from point1 (the axis' two ends)");
  const Vec3 axis = (p2 - p1) / length;
  if (dimension == 2 && std::abs(axis.y()) < 1 - 1e-9)
    d.error("point2", "in 2D the cylinder's axis must be along y (point1 and point2 differing in y only)");
  // Two unit vectors normal to the axis: e1, e2 = axis x e1.
  const Vec3 trial = std::abs(axis.x()) < 0.9 ? Vec3(1, 0, 0) : Vec3(0, 1, 0);
  const Vec3 e1 = (trial - trial.dot(axis) * axis).normalized(), e2 = axis.cross(e1);
  const int nTheta = std::max(8, int(std::ceil(2 * std::numbers::pi * r / spacing)));
  const int nAxis = dimension == 2 ? 1 : std::max(1, int(std::ceil(length / spacing)));
  const double dTheta = 2 * std::numbers::pi / nTheta, dAxis = length / nAxis;
  SurfaceSamples s;
  for (int k = 0; k < nAxis; ++k) {
    const Vec3 c = dimension == 2 ? Vec3(p1.x(), 0, p1.z()) : Vec3(p1 + (k + 0.5) * dAxis * axis);
    for (int i = 0; i < nTheta; ++i) {
      const double th = (i + 0.5) * dTheta;
      // In 2D, e1 and e2 span the x-z plane (the axis is along y).
      const Vec3 n = std::cos(th) * e1 + std::sin(th) * e2;
      s.points.push_back(c + r * n);
      s.normals.push_back(n);
      s.areas.push_back(r * dTheta * (dimension == 2 ? 1.0 : dAxis));
    }
  }
  return s;
}

}  // namespace sph
