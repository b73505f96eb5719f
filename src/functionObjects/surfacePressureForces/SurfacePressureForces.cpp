#include "functionObjects/surfacePressureForces/SurfacePressureForces.hpp"

#include <omp.h>

#include <Eigen/Geometry>
#include <algorithm>
#include <array>
#include <cmath>

#include "sph/kernels/WendlandC2.hpp"

namespace sph {

SPH_REGISTER(FunctionObject, SurfacePressureForces, "surfacePressureForces");

SurfacePressureForces::SurfacePressureForces(const std::string& name, const Dictionary& dict,
                                             const FunctionObjectContext& ctx)
    : FunctionObject(name, dict, ctx), h_(ctx.h), dimension_(ctx.dimension) {
  if (!(h_ > 0)) dict.error("type", "surfacePressureForces needs the smoothing length h of the run");
  const double spacing = dict.getScalarOr("spacing", h_ / 3);
  if (!(spacing > 0)) dict.error("spacing", "expected a spacing > 0 [m], got " + std::to_string(spacing));
  if (!dict.isDict("surface"))
    dict.error("surface",
               "expected a sub-dictionary: surface { type cylinder; point1 (..); point2 (..); radius r; }");
  s_ = cylinderSurface(dict.subDict("surface"), dimension_, spacing);
  cofr_ = dict.getVectorOr("CofR", cofr_);
  offset_ = dict.getScalarOr("offset", 0.0);
  if (!(offset_ >= 0 && offset_ < 2 * h_))
    dict.error("offset", "expected an offset in [0, 2h) = [0, " + std::to_string(2 * h_) + ") m, got " +
                             std::to_string(offset_));
  lo_ = Vec3::Constant(1e300), hi_ = Vec3::Constant(-1e300);
  for (std::size_t k = 0; k < s_.points.size(); ++k) {
    const Vec3 c = s_.points[k] + offset_ * s_.normals[k];
    lo_ = lo_.cwiseMin(c), hi_ = hi_.cwiseMax(c);
  }
  lo_ -= Vec3::Constant(2 * h_), hi_ += Vec3::Constant(2 * h_);
  p_.assign(s_.points.size(), 0.0);
  if (!writes()) return;
  force_.open(outputDir() / "force.dat");
  moment_.open(outputDir() / "moment.dat");
  force_ << "# Force [N" << (dimension_ == 2 ? "/m" : "") << "] of the pressure integrated over '" << name
         << "' (" << s_.points.size() << " points)\n# Time x y z\n";
  moment_ << "# Moment [N m" << (dimension_ == 2 ? "/m" : "") << "] about CofR (" << cofr_.x() << ' '
          << cofr_.y() << ' ' << cofr_.z() << ") of the pressure integrated over '" << name
          << "'\n# Time x y z\n";
}

template <int Dim>
void SurfacePressureForces::accumulate(const ParticleStore& ps, std::vector<double>& sums) const {
  // This process' fluid near the surface, binned in cells of 2h (counting sort).
  const double sup = 2 * h_, sup2 = sup * sup;
  std::vector<std::size_t> nearby;
  for (std::size_t i = 0; i < ps.owned(); ++i) {
    if (ps.type[i] != 0) continue;
    const double y = Dim == 2 ? 0.0 : ps.y[i];
    if (ps.x[i] < lo_.x() || ps.x[i] > hi_.x() || ps.z[i] < lo_.z() || ps.z[i] > hi_.z() || y < lo_.y() ||
        y > hi_.y())
      continue;
    nearby.push_back(i);
  }
  std::array<long, 3> nc{1, 1, 1};
  for (int d = 0; d < 3; ++d)
    if (Dim == 3 || d != 1) nc[d] = std::max(1L, long(std::ceil((hi_[d] - lo_[d]) / sup)));
  const auto cellOf = [&](double x, double y, double z) {
    const double c[3] = {x, y, z};
    long idx[3];
    for (int d = 0; d < 3; ++d)
      idx[d] = nc[d] == 1 ? 0 : std::clamp(long((c[d] - lo_[d]) / sup), 0L, nc[d] - 1);
    return (idx[2] * nc[1] + idx[1]) * nc[0] + idx[0];
  };
  std::vector<std::size_t> start(std::size_t(nc[0] * nc[1] * nc[2]) + 1, 0), sorted(nearby.size());
  std::vector<long> cell(nearby.size());
  for (std::size_t n = 0; n < nearby.size(); ++n) {
    const std::size_t i = nearby[n];
    cell[n] = cellOf(ps.x[i], Dim == 2 ? 0.0 : ps.y[i], ps.z[i]);
    ++start[std::size_t(cell[n]) + 1];
  }
  for (std::size_t c = 1; c < start.size(); ++c) start[c] += start[c - 1];
  {
    std::vector<std::size_t> fill(start.begin(), start.end() - 1);
    for (std::size_t n = 0; n < nearby.size(); ++n) sorted[fill[std::size_t(cell[n])]++] = nearby[n];
  }
  const WendlandC2<Dim> kernel(h_);
  const Vec3 g = context().g;
  const long npts = long(s_.points.size());
#pragma omp parallel for schedule(static)
  for (long k = 0; k < npts; ++k) {
    const Vec3& rs = s_.points[std::size_t(k)];
    const Vec3 rc = rs + offset_ * s_.normals[std::size_t(k)];  // the kernel's centre
    const long c0 = cellOf(rc.x(), rc.y(), rc.z());
    const long cx = c0 % nc[0], cy = (c0 / nc[0]) % nc[1], cz = c0 / (nc[0] * nc[1]);
    double sw = 0, swp = 0;
    for (long kz = std::max(0L, cz - 1); kz <= std::min(nc[2] - 1, cz + 1); ++kz)
      for (long ky = std::max(0L, cy - 1); ky <= std::min(nc[1] - 1, cy + 1); ++ky)
        for (long kx = std::max(0L, cx - 1); kx <= std::min(nc[0] - 1, cx + 1); ++kx) {
          const std::size_t c = std::size_t((kz * nc[1] + ky) * nc[0] + kx);
          for (std::size_t n = start[c]; n < start[c + 1]; ++n) {
            const std::size_t j = sorted[n];
            const Vec3 rj(ps.x[j], Dim == 2 ? 0.0 : ps.y[j], ps.z[j]);
            const double r2 = (rc - rj).squaredNorm();
            if (r2 >= sup2) continue;
            const double rho = ps.rho[j], w = double(ps.mass[j]) / rho * kernel.W(std::sqrt(r2));
            sw += w;
            swp += w * (double(ps.p[j]) + rho * g.dot(rs - rj));  // Eq. 15: r_kj = r_s - r_j
          }
        }
    sums[2 * std::size_t(k)] = sw;
    sums[2 * std::size_t(k) + 1] = swp;
  }
}

void SurfacePressureForces::compute(const ParticleStore& ps) {
  std::vector<double> sums(2 * s_.points.size(), 0.0);
  if (dimension_ == 2)
    accumulate<2>(ps, sums);
  else
    accumulate<3>(ps, sums);
  sumAll(sums.data(), int(sums.size()));  // over processes
  F_ = M_ = Vec3::Zero();
  for (std::size_t k = 0; k < s_.points.size(); ++k) {
    const double sw = sums[2 * k], swp = sums[2 * k + 1];
    p_[k] = sw > 0 ? std::max(0.0, swp / sw) : 0.0;  // Eq. 14; air (or tension) reads 0
    const Vec3 f = -p_[k] * s_.areas[k] * s_.normals[k];
    F_ += f;
    M_ += (s_.points[k] - cofr_).cross(f);
  }
}

namespace {
void writeRow(std::ofstream& os, double time, const Vec3& v) {
  os.precision(8);
  os << time << ' ' << v.x() << ' ' << v.y() << ' ' << v.z() << '\n';
  os.flush();
}
}  // namespace

void SurfacePressureForces::sample(const ParticleStore& ps, double time) {
  compute(ps);
  if (!writes()) return;
  writeRow(force_, time, F_);
  writeRow(moment_, time, M_);
}

void SurfacePressureForces::finish() {
  force_.flush();
  moment_.flush();
}

}  // namespace sph
