#include "geometry/Hydrostatics.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

namespace sph {

double hydrostaticDensity(const TaitParameters& t, double depth) {
  if (!(depth > 0)) return t.rho0;
  return t.rho0 * std::pow(1 + t.rho0 * t.g * depth / t.B(), 1 / t.gamma);
}

ColumnTops::ColumnTops(const std::vector<Vec3>& fluid, double dx, int dimension)
    : dx_(dx), dimension_(dimension) {
  if (fluid.empty()) return;
  long imin = std::numeric_limits<long>::max(), imax = std::numeric_limits<long>::min();
  long jmin = imin, jmax = imax;
  for (const auto& p : fluid) {
    const long i = std::lround(std::floor(p.x() / dx)),
               j = dimension == 3 ? std::lround(std::floor(p.y() / dx)) : 0;
    imin = std::min(imin, i), imax = std::max(imax, i), jmin = std::min(jmin, j), jmax = std::max(jmax, j);
  }
  i0_ = imin, j0_ = jmin, ni_ = imax - imin + 1, nj_ = jmax - jmin + 1;
  const double nan = std::numeric_limits<double>::quiet_NaN();
  top_.assign(static_cast<std::size_t>(ni_ * nj_), nan);
  bottom_.assign(top_.size(), nan);
  for (const auto& p : fluid) {
    const long i = std::lround(std::floor(p.x() / dx)) - i0_;
    const long j = (dimension == 3 ? std::lround(std::floor(p.y() / dx)) : 0) - j0_;
    auto& t = top_[static_cast<std::size_t>(j * ni_ + i)];
    auto& b = bottom_[static_cast<std::size_t>(j * ni_ + i)];
    t = std::isnan(t) ? p.z() + dx / 2 : std::max(t, p.z() + dx / 2);
    b = std::isnan(b) ? p.z() - dx / 2 : std::min(b, p.z() - dx / 2);
  }
  for (std::size_t c = 0; c < top_.size(); ++c)
    if (!std::isnan(top_[c])) maxHeight_ = std::max(maxHeight_, top_[c] - bottom_[c]);
}

double ColumnTops::levelAbove(const Vec3& p, double radius) const {
  double level = std::numeric_limits<double>::quiet_NaN();
  if (top_.empty()) return level;
  const long r = static_cast<long>(std::ceil(radius / dx_));
  const long ic = std::lround(std::floor(p.x() / dx_)) - i0_;
  const long jc = (dimension_ == 3 ? std::lround(std::floor(p.y() / dx_)) : 0) - j0_;
  for (long j = std::max(0L, jc - (dimension_ == 3 ? r : 0));
       j <= std::min(nj_ - 1, jc + (dimension_ == 3 ? r : 0)); ++j)
    for (long i = std::max(0L, ic - r); i <= std::min(ni_ - 1, ic + r); ++i) {
      const double t = top_[static_cast<std::size_t>(j * ni_ + i)];
      if (!std::isnan(t) && t > p.z()) level = std::isnan(level) ? t : std::max(level, t);
    }
  return level;
}

}  // namespace sph
