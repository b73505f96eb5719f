#include "functionObjects/probes/Probes.hpp"

#include <omp.h>

#include <algorithm>
#include <cmath>

#include "sph/kernels/WendlandC2.hpp"

namespace sph {

SPH_REGISTER(FunctionObject, Probes, "probes");

namespace {
constexpr std::size_t nAcc = 5;  // sum VW, sum VW p, sum VW u (x y z)
constexpr std::size_t parallelFrom = 1000000;
}  // namespace

Probes::Probes(const std::string& name, const Dictionary& dict, const FunctionObjectContext& ctx)
    : FunctionObject(name, dict, ctx), h_(ctx.h), dimension_(ctx.dimension) {
  if (!(h_ > 0))
    dict.error("type", "probes needs the smoothing length h of the run (got " + std::to_string(h_) + ")");
  const std::vector<std::string> valid = {"p", "U"};
  for (const std::string& f : dict.getWordList("fields")) {
    if (f == "p")
      writeP_ = true;
    else if (f == "U")
      writeU_ = true;
    else
      dict.error("fields", "Unknown field '" + f + "'; valid: " + joinNames(valid));
  }
  if (!writeP_ && !writeU_) dict.error("fields", "expected at least one field; valid: " + joinNames(valid));
  locations_ = dict.getVectorList("probeLocations");
  if (locations_.empty()) dict.error("probeLocations", "expected at least one location ((x y z) ...)");

  const std::size_t n = locations_.size();
  boxMin_ = Vec3::Constant(1e300), boxMax_ = Vec3::Constant(-1e300);
  for (Vec3 r : locations_) {
    if (dimension_ == 2) r.y() = 0;
    boxMin_ = boxMin_.cwiseMin(r - Vec3::Constant(2 * h_));
    boxMax_ = boxMax_.cwiseMax(r + Vec3::Constant(2 * h_));
  }
  p_.assign(n, 0.0);
  shepard_.assign(n, 0.0);
  U_.assign(n, Vec3::Zero());
  threads_ = std::max(1, omp_get_max_threads());
  stride_ = (n * nAcc + 7) / 8 * 8 + 8;  // whole cache lines and one spare between threads
  acc_.assign(stride_ * std::size_t(threads_), 0.0);

  if (!writes()) return;
  const auto dir = outputDir();
  if (writeP_) pFile_ = std::make_unique<ProbeFile>(dir / "p.dat", "Probe", locations_);
  if (writeU_) UFile_ = std::make_unique<ProbeFile>(dir / "U.dat", "Probe", locations_);
}

template <int Dim>
void Probes::accumulate(const ParticleStore& ps) {
  const WendlandC2<Dim> kernel(h_);
  const double r2max = 4 * h_ * h_;
  const std::size_t n = ps.owned(), np = locations_.size();
  const double *x = ps.x.data(), *y = ps.y.data(), *z = ps.z.data();
  const real *m = ps.mass.data(), *rho = ps.rho.data(), *p = ps.p.data();
  const real *vx = ps.vx.data(), *vy = ps.vy.data(), *vz = ps.vz.data();
  const std::uint8_t* type = ps.type.data();
  Vec3 lo = boxMin_, hi = boxMax_;
  const Vec3 period = context().period;
  for (int d = 0; d < 3; ++d)
    if (period[d] > 0) lo[d] = -1e300, hi[d] = 1e300;  // images: no box test across a periodic face
  const Vec3* loc = locations_.data();
  std::fill(acc_.begin(), acc_.end(), 0.0);
  // Threads only for large stores: below, one pass costs less than waking them (~1 ns/particle).
#pragma omp parallel num_threads(threads_) if (n >= parallelFrom)
  {
    double* a = acc_.data() + stride_ * std::size_t(omp_get_thread_num());
#pragma omp for schedule(static)
    for (std::size_t i = 0; i < n; ++i) {
      if (type[i] != 0) continue;
      const double xi = x[i], yi = Dim == 2 ? 0.0 : y[i], zi = z[i];
      if (xi < lo.x() || xi > hi.x() || zi < lo.z() || zi > hi.z() || yi < lo.y() || yi > hi.y()) continue;
      for (std::size_t k = 0; k < np; ++k) {
        const double ex = periodicOffset(xi, loc[k].x(), period.x());
        const double ey = Dim == 2 ? 0.0 : periodicOffset(yi, loc[k].y(), period.y());
        const double ez = zi - loc[k].z();
        const double r2 = ex * ex + ey * ey + ez * ez;
        if (r2 >= r2max) continue;
        const double w = double(m[i]) / double(rho[i]) * kernel.W(std::sqrt(r2));
        double* ak = a + k * nAcc;
        ak[0] += w;
        ak[1] += w * double(p[i]);
        ak[2] += w * double(vx[i]);
        ak[3] += w * double(vy[i]);
        ak[4] += w * double(vz[i]);
      }
    }
  }
  std::vector<double> sums(np * nAcc, 0.0);
  for (std::size_t k = 0; k < np; ++k)
    for (int t = 0; t < threads_; ++t)
      for (std::size_t c = 0; c < nAcc; ++c)
        sums[k * nAcc + c] += acc_[stride_ * std::size_t(t) + k * nAcc + c];
  sumAll(sums.data(), int(sums.size()));  // over processes
  for (std::size_t k = 0; k < np; ++k) {
    const double* s = sums.data() + k * nAcc;
    shepard_[k] = s[0];
    if (s[0] > 0) {
      p_[k] = s[1] / s[0];
      U_[k] = Vec3(s[2], s[3], s[4]) / s[0];
    } else {  // no fluid within 2h
      p_[k] = 0;
      U_[k].setZero();
    }
  }
}

void Probes::interpolate(const ParticleStore& ps) {
  if (dimension_ == 2)
    accumulate<2>(ps);
  else
    accumulate<3>(ps);
}

void Probes::sample(const ParticleStore& ps, double time) {
  interpolate(ps);
  if (!writes()) return;
  if (pFile_) {
    pFile_->beginRow(time);
    for (double v : p_) pFile_->value(v);
    pFile_->endRow();
  }
  if (UFile_) {
    UFile_->beginRow(time);
    for (const Vec3& v : U_) UFile_->value(v);
    UFile_->endRow();
  }
}

void Probes::finish() {
  if (pFile_) pFile_->flush();
  if (UFile_) UFile_->flush();
}

}  // namespace sph
