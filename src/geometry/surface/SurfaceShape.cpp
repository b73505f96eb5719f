#include "geometry/surface/SurfaceShape.hpp"

#include <vtkPoints.h>

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>

#include "geometry/surface/SurfaceFile.hpp"

namespace sph {

SPH_REGISTER(Shape, SurfaceShape, "surface");

namespace {
// scale, then rotate about x, y, z (degrees), then translate.
Eigen::Matrix3d rotation(const Vec3& deg) {
  const Vec3 r = deg * std::numbers::pi / 180;
  return (Eigen::AngleAxisd(r.z(), Vec3::UnitZ()) * Eigen::AngleAxisd(r.y(), Vec3::UnitY()) *
          Eigen::AngleAxisd(r.x(), Vec3::UnitX()))
      .toRotationMatrix();
}
}  // namespace

SurfaceShape::SurfaceShape(const Dictionary& d, const LatticeContext& ctx) : ImplicitShape(d, ctx) {
  const std::filesystem::path name = d.getWord("file");
  const std::filesystem::path file = name.is_absolute() ? name : ctx.caseDir / "constant" / "geometry" / name;
  Vec3 scale = Vec3::Ones();
  if (d.found("scale")) {
    if (d.getTokens("scale").size() == 1)
      scale = Vec3::Constant(d.getScalar("scale"));
    else
      scale = d.getVector("scale");
    if (!(scale.minCoeff() > 0)) d.error("scale", "expected positive scale factors");
  }
  const Eigen::Matrix3d R = rotation(d.getVectorOr("rotate", Vec3::Zero()));
  const Vec3 t = d.getVectorOr("translate", Vec3::Zero());
  vtkSmartPointer<vtkPolyData> poly;
  try {
    poly = readClosedSurface(file);
  } catch (const FatalError& e) {
    d.error("file", e.what());
  }
  vtkPoints* pts = poly->GetPoints();
  for (vtkIdType i = 0; i < pts->GetNumberOfPoints(); ++i) {
    double q[3];
    pts->GetPoint(i, q);
    const Vec3 p = R * Vec3(q[0], q[1], q[2]).cwiseProduct(scale) + t;
    pts->SetPoint(i, p.data());
  }
  pts->Modified();  // the bounds (and the locator built on them) follow the moved points
  poly->Modified();
  surface_ = std::make_unique<TriangleSurface>(poly, ctx.dx);
  setBounds(surface_->min(), surface_->max());
  if (ctx.dimension == 2 && (surface_->min().y() > 0 || surface_->max().y() < 0))
    d.error("file", "in 2D the surface must cross the plane y = 0 (its section is the shape)");
}

double SurfaceShape::signedDistance(const Vec3& p) const {
  const double r = (p - surface_->closest(p)).norm();
  return surface_->inside(p) ? -r : r;
}

double SurfaceShape::signedDistanceNear(const Vec3& p, double band) const {
  Vec3 c;
  if (!surface_->closestWithin(p, band, c)) return std::numeric_limits<double>::quiet_NaN();
  const double r = (p - c).norm();
  return surface_->inside(p) ? -r : r;
}

Vec3 SurfaceShape::gradient(const Vec3& p) const {
  const Vec3 v = p - surface_->closest(p);
  const double r = v.norm();
  if (!(r > 1e-9 * ctx_.dx)) return ImplicitShape::gradient(p);
  return surface_->inside(p) ? Vec3(-v / r) : Vec3(v / r);
}

double SurfaceShape::distanceAndGradient(const Vec3& p, Vec3& g) const {
  Vec3 c;
  if (!surface_->closestWithin(p, (ctx_.wallLayout.layers * ctx_.wallLayout.layerSpacing + 1) * ctx_.dx, c))
    c = surface_->closest(p);
  const Vec3 v = p - c;
  const double r = v.norm();
  const bool in = surface_->inside(p);
  if (!(r > 1e-9 * ctx_.dx)) {
    g = ImplicitShape::gradient(p);
  } else {
    g = in ? Vec3(-v / r) : Vec3(v / r);
  }
  return in ? -r : r;
}

FittedPoints SurfaceShape::fluidPoints(const FluidFit& fit) const {
  // Column by column: the crossings of each lattice line along z give its inside intervals
  // (paired from the top, as inside() counts the crossings above a point).
  std::vector<Vec3> pts;
  const double dx = ctx_.dx;
  const Vec3 lo = surface_->min(), hi = surface_->max();
  const long i0 = static_cast<long>(std::ceil(lo.x() / dx - 0.5)),
             i1 = static_cast<long>(std::floor(hi.x() / dx - 0.5));
  long j0 = static_cast<long>(std::ceil(lo.y() / dx - 0.5)),
       j1 = static_cast<long>(std::floor(hi.y() / dx - 0.5));
  if (ctx_.dimension == 2) j0 = j1 = 0;
  for (long j = j0; j <= j1; ++j)
    for (long i = i0; i <= i1; ++i) {
      const double x = (i + 0.5) * dx, y = ctx_.dimension == 2 ? 0.0 : (j + 0.5) * dx;
      const auto zs = surface_->crossings(x, y);
      for (std::size_t n = zs.size(); n >= 2; n -= 2) {
        const double za = zs[n - 2], zb = zs[n - 1];
        const long k0 = static_cast<long>(std::ceil(za / dx - 0.5)),
                   k1 = static_cast<long>(std::floor(zb / dx - 0.5));
        for (long k = k0; k <= k1; ++k) {
          const double z = (k + 0.5) * dx;
          if (z > za && z < zb && !(z >= fit.level)) pts.emplace_back(x, y, z);  // NaN level: no cut
        }
      }
    }
  return {pts, std::vector<double>(pts.size(), 1.0)};
}

}  // namespace sph
