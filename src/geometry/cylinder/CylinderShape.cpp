#include "geometry/cylinder/CylinderShape.hpp"

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>

namespace sph {

SPH_REGISTER(Shape, CylinderShape, "cylinder");

CylinderShape::CylinderShape(const Dictionary& d, const LatticeContext& ctx) : ImplicitShape(d, ctx) {
  p1_ = d.getVector("point1");
  const Vec3 p2 = d.getVector("point2");
  radius_ = d.getScalar("radius");
  if (!(radius_ > 0)) d.error("radius", "expected a positive radius");
  length_ = (p2 - p1_).norm();
  if (!(length_ > 0)) d.error("point2", "expected point2 different from point1 (the axis' end points)");
  axis_ = (p2 - p1_) / length_;
  // Extent of the end discs along each axis: r·sqrt(1 − a_i²).
  Vec3 ext;
  for (int a = 0; a < 3; ++a) ext[a] = radius_ * std::sqrt(std::max(0.0, 1 - axis_[a] * axis_[a]));
  setBounds(p1_.cwiseMin(p2) - ext, p1_.cwiseMax(p2) + ext);
}

double CylinderShape::signedDistance(const Vec3& p) const {
  // Exact distance to a capped cylinder: radial and axial excesses combined.
  const Vec3 r = p - p1_;
  const double t = r.dot(axis_);
  const double dr = (r - t * axis_).norm() - radius_;
  const double da = std::abs(t - length_ / 2) - length_ / 2;
  return std::min(std::max(dr, da), 0.0) + std::hypot(std::max(dr, 0.0), std::max(da, 0.0));
}

bool CylinderShape::ringsFit() const {
  return ctx_.dimension == 3 || std::abs(std::abs(axis_.y()) - 1) < 1e-12;
}

double CylinderShape::fluidLayerDistance(const Vec3& p) const {
  if (!ringsFit()) return signedDistance(p);
  const Vec3 r = p - p1_;
  const double t = r.dot(axis_);
  if (t < 0 || t > length_) return std::numeric_limits<double>::infinity();  // beyond a cap
  return (r - t * axis_).norm() - radius_;
}

FittedPoints CylinderShape::fluidLayerPoints(int layers) const {
  if (!ringsFit()) return ImplicitShape::fluidLayerPoints(layers);
  const double dx = ctx_.dx;
  // A frame about the axis: e1 along the coordinate axis least aligned with it.
  Eigen::Index least = 0;
  axis_.cwiseAbs().minCoeff(&least);
  const Vec3 u = Vec3::Unit(least);
  const Vec3 e1 = (u - u.dot(axis_) * axis_).normalized(), e2 = axis_.cross(e1);
  // Levels along the axis: the lattice's planes (i + 1/2) dx of the coordinate s = x . axis.
  const double s0 = p1_.dot(axis_);
  long j0 = 0, j1 = 0;
  if (ctx_.dimension == 3) {
    j0 = static_cast<long>(std::ceil(s0 / dx - 0.5)),
    j1 = static_cast<long>(std::floor((s0 + length_) / dx - 0.5));
  }
  FittedPoints f;
  for (int k = 0; k < layers; ++k) {
    const double R = radius_ + (k + 0.5) * dx;
    const long n = std::max(1L, std::lround(2 * std::numbers::pi * R / dx));
    const double cell = 2 * std::numbers::pi * R / (n * dx);  // the ring's cells, in dx^dim
    for (long j = j0; j <= j1; ++j) {
      const Vec3 c =
          ctx_.dimension == 3 ? Vec3(p1_ + ((j + 0.5) * dx - s0) * axis_) : Vec3(p1_.x(), 0, p1_.z());
      const double turn = ((k + j) % 2 != 0) ? 0.5 : 0.0;
      for (long i = 0; i < n; ++i) {
        const double th = 2 * std::numbers::pi * (i + turn) / n;
        f.points.push_back(c + R * (std::cos(th) * e1 + std::sin(th) * e2));
        f.volume.push_back(cell);
      }
    }
  }
  return f;
}

}  // namespace sph
