#include "functionObjects/surfaceElevation/SurfaceElevation.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include "sph/kernels/WendlandC2.hpp"

namespace sph {

SPH_REGISTER(FunctionObject, SurfaceElevation, "surfaceElevation");

namespace {

constexpr int bisections = 12;
constexpr std::size_t parallelFrom = 2000000;  // particles x gauges: below, threads cost more

bool isPunct(const Token& t, char c) {
  return t.kind == Token::Kind::punct && t.text.size() == 1 && t.text[0] == c;
}

}  // namespace

// ((x y) (x y) ...) or N((x y) ...): horizontal points.
std::vector<Vec3> readGauges(const Dictionary& dict, const std::string& key) {
  const std::vector<Token>& t = dict.getTokens(key);
  const std::string what = "expected a list of horizontal points ((x y) (x y) ...)";
  std::size_t i = 0;
  if (i < t.size() && t[i].kind == Token::Kind::number) ++i;  // optional count
  if (i >= t.size() || !isPunct(t[i], '(')) dict.error(key, what);
  ++i;
  std::vector<Vec3> out;
  while (i < t.size() && !isPunct(t[i], ')')) {
    if (i + 3 >= t.size() || !isPunct(t[i], '(') || t[i + 1].kind != Token::Kind::number ||
        t[i + 2].kind != Token::Kind::number || !isPunct(t[i + 3], ')'))
      dict.error(key, what + "; gauge " + std::to_string(out.size()) + " is not (x y)");
    out.emplace_back(t[i + 1].number, t[i + 2].number, 0.0);
    i += 4;
  }
  if (i + 1 != t.size()) dict.error(key, what);
  if (out.empty()) dict.error(key, "expected at least one gauge ((x y) ...)");
  return out;
}

SurfaceElevation::SurfaceElevation(const std::string& name, const Dictionary& dict,
                                   const FunctionObjectContext& ctx)
    : FunctionObject(name, dict, ctx), h_(ctx.h), dimension_(ctx.dimension) {
  if (!(h_ > 0))
    dict.error("type",
               "surfaceElevation needs the smoothing length h of the run (got " + std::to_string(h_) + ")");
  gauges_ = readGauges(dict, "gauges");
  if (dict.found("stillWaterLevel")) stillWaterLevel_ = dict.getScalar("stillWaterLevel");
  bedLevel_ = dict.getScalarOr("bedLevel", 0.0);
  highest_ = dict.getChoiceOr("surface", {"bedConnected", "highest"}, "bedConnected") == "highest";
  level_.assign(gauges_.size(), bedLevel_);
  column_.resize(gauges_.size());
  file_ = std::make_unique<ProbeFile>(outputDir() / "surfaceElevation.dat", "Gauge", gauges_, 2);
}

namespace {

// The surface on the vertical through (xg, yg) (the method in the header); `col` is scratch.
template <int Dim>
double surfaceLevel(const ParticleStore& ps, double xg, double yg, double h, double bedLevel, bool highest,
                    std::vector<std::uint32_t>& col) {
  const WendlandC2<Dim> kernel(h);
  const double r2max = 4 * h * h;
  col.clear();
  double zTop = -std::numeric_limits<double>::infinity(), zLow = -zTop;
  for (std::size_t i = 0; i < ps.size(); ++i) {
    if (ps.type[i] != 0) continue;
    const double ex = ps.x[i] - xg, ey = Dim == 2 ? 0.0 : ps.y[i] - yg;
    if (ex * ex + ey * ey >= r2max) continue;
    col.push_back(std::uint32_t(i));
    zTop = std::max(zTop, ps.z[i]);
    zLow = std::min(zLow, ps.z[i]);
  }
  if (col.empty()) return bedLevel;
  const auto phi = [&](double zq) {
    double s = 0;
    for (const std::uint32_t j : col) {
      const double ex = ps.x[j] - xg, ey = Dim == 2 ? 0.0 : ps.y[j] - yg, ez = ps.z[j] - zq;
      const double r2 = ex * ex + ey * ey + ez * ez;
      if (r2 < r2max) s += double(ps.mass[j]) / double(ps.rho[j]) * kernel.W(std::sqrt(r2));
    }
    return s;
  };
  const double dx = ps.dx > 0 ? ps.dx : h / 1.5;
  const auto refine = [&](double lo, double hi) {  // phi(lo) >= 0.5 > phi(hi)
    for (int b = 0; b < bisections; ++b) {
      const double mid = 0.5 * (lo + hi);
      (phi(mid) >= 0.5 ? lo : hi) = mid;
    }
    return 0.5 * (lo + hi);
  };
  if (!highest) {
    // Up from the lowest fluid: the first downward crossing after phi has reached 0.5.
    const double step = dx / 4;
    bool wet = false;
    for (double z = zLow; z <= zTop + 2 * h; z += step) {
      const bool in = phi(z) >= 0.5;
      if (in) wet = true;
      if (wet && !in) return refine(z - step, z);
    }
    return bedLevel;  // no water column reaches phi = 0.5
  }
  const double step = dx / 4, zStart = zTop + 2 * h;  // phi(zStart) = 0
  const long nSteps = long(std::ceil((zStart - (zLow - 2 * h)) / step));
  for (long k = 1; k <= nSteps; ++k) {
    double lo = zStart - double(k) * step;
    if (phi(lo) < 0.5) continue;
    double hi = lo + step;  // phi(hi) < 0.5 <= phi(lo)
    for (int b = 0; b < bisections; ++b) {
      const double mid = 0.5 * (lo + hi);
      (phi(mid) >= 0.5 ? lo : hi) = mid;
    }
    return 0.5 * (lo + hi);
  }
  return bedLevel;  // dry: no fluid column reaches phi = 0.5
}

}  // namespace

double surfaceLevel(const ParticleStore& ps, double x, double y, const SurfaceSettings& settings,
                    std::vector<std::uint32_t>& column) {
  return settings.dimension == 2
             ? surfaceLevel<2>(ps, x, y, settings.h, settings.bedLevel, settings.highest, column)
             : surfaceLevel<3>(ps, x, y, settings.h, settings.bedLevel, settings.highest, column);
}

void SurfaceElevation::measure(const ParticleStore& ps) {
  const long n = long(gauges_.size());
#pragma omp parallel for schedule(dynamic) if (ps.size() * gauges_.size() >= parallelFrom)
  for (long g = 0; g < n; ++g)
    level_[std::size_t(g)] = surfaceLevel(ps, gauges_[std::size_t(g)].x(), gauges_[std::size_t(g)].y(),
                                          {h_, bedLevel_, highest_, dimension_}, column_[std::size_t(g)]);
}

void SurfaceElevation::sample(const ParticleStore& ps, double time) {
  measure(ps);
  file_->beginRow(time);
  for (std::size_t g = 0; g < gauges_.size(); ++g) file_->value(eta(g));
  file_->endRow();
}

void SurfaceElevation::finish() { file_->flush(); }

}  // namespace sph
