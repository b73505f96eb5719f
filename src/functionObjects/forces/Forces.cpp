#include "functionObjects/forces/Forces.hpp"

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>

#include "sph/kernels/WendlandC2.hpp"

namespace sph {

SPH_REGISTER(FunctionObject, Forces, "forces");

Forces::Forces(const std::string& name, const Dictionary& dict, const FunctionObjectContext& ctx)
    : FunctionObject(name, dict, ctx), h_(ctx.h), nu_(ctx.nu), dimension_(ctx.dimension) {
  if (!(h_ > 0)) dict.error("type", "forces needs the smoothing length h of the run");
  patches_ = dict.getWordList("patches");
  patchesFile_ = dict.file();
  patchesLine_ = dict.lineOf("patches");
  if (patches_.empty()) dict.error("patches", "expected the names of boundary groups, e.g. (obstacle)");
  cofr_ = dict.getVectorOr("CofR", cofr_);
  if (const Dictionary* r = dict.isDict("region") ? dict.subDictPtr("region") : nullptr) {
    hasRegion_ = true;
    regionMin_ = r->getVector("min");
    regionMax_ = r->getVector("max");
  }
  if (!writes()) return;
  const char* header =
      "# Time total_x total_y total_z pressure_x pressure_y pressure_z viscous_x viscous_y viscous_z\n";
  force_.open(outputDir() / "force.dat");
  moment_.open(outputDir() / "moment.dat");
  force_ << "# Force [N" << (dimension_ == 2 ? "/m" : "") << "] of the fluid on (";
  moment_ << "# Moment [N m" << (dimension_ == 2 ? "/m" : "") << "] about CofR (" << cofr_.x() << ' '
          << cofr_.y() << ' ' << cofr_.z() << ") on (";
  for (std::size_t i = 0; i < patches_.size(); ++i) {
    force_ << (i ? " " : "") << patches_[i];
    moment_ << (i ? " " : "") << patches_[i];
  }
  force_ << ")\n" << header;
  moment_ << ")\n" << header;
}

template <int Dim>
void Forces::computeDim(const ParticleStore& ps) {
  // The selected boundary particles and their box grown by the support.
  std::vector<int> wanted(ps.groupNames.size(), 0);
  for (const auto& p : patches_) {
    const auto it = std::find(ps.groupNames.begin(), ps.groupNames.end(), p);
    if (it == ps.groupNames.end())
      throw FatalIOError(
          patchesFile_, patchesLine_, "patches",
          "forces '" + name() + "': no particle group '" + p + "'; valid: " + joinNames(ps.groupNames));
    wanted[std::size_t(it - ps.groupNames.begin())] = 1;
  }
  const double sup = 2 * h_;
  Vec3 lo = Vec3::Constant(1e300), hi = Vec3::Constant(-1e300);
  selected_.clear();
  for (std::size_t i = 0; i < ps.owned(); ++i) {  // ghosts: only as neighbours
    if (ps.type[i] == 0 || !wanted[ps.group[i]]) continue;
    const Vec3 r(ps.x[i], ps.y[i], ps.z[i]);
    if (hasRegion_ && ((r - regionMin_).minCoeff() < 0 || (regionMax_ - r).minCoeff() < 0)) {
      if (Dim == 3 || (r.x() < regionMin_.x() || r.x() > regionMax_.x() || r.z() < regionMin_.z() ||
                       r.z() > regionMax_.z()))
        continue;
    }
    selected_.push_back(i);
    lo = lo.cwiseMin(r), hi = hi.cwiseMax(r);
  }
  nearby_.clear();
  for (std::size_t j = 0; j < ps.size(); ++j) {
    if (ps.type[j] != 0) continue;
    if (ps.x[j] < lo.x() - sup || ps.x[j] > hi.x() + sup || ps.z[j] < lo.z() - sup || ps.z[j] > hi.z() + sup)
      continue;
    if (Dim == 3 && (ps.y[j] < lo.y() - sup || ps.y[j] > hi.y() + sup)) continue;
    nearby_.push_back(j);
  }
  const WendlandC2<Dim> kernel(h_);
  const double sup2 = sup * sup, psi2 = 0.01 * h_ * h_;
  Fp_ = Fv_ = Mp_ = Mv_ = Vec3::Zero();
  for (const std::size_t k : selected_) {
    const Vec3 rk(ps.x[k], ps.y[k], ps.z[k]);
    const Vec3 uk(ps.vx[k], ps.vy[k], ps.vz[k]);
    const double rhok = ps.rho[k], Pk = ps.p[k] / (rhok * rhok);
    Vec3 fp = Vec3::Zero(), fv = Vec3::Zero();
    for (const std::size_t j : nearby_) {
      const Vec3 rkj = rk - Vec3(ps.x[j], ps.y[j], ps.z[j]);
      const double r2 = rkj.squaredNorm();
      if (r2 >= sup2) continue;
      const Vec3 gradW = kernel.gradFactor(std::sqrt(r2)) * rkj;  // grad_k W_kj
      const double rhoj = ps.rho[j];
      fp -= ps.mass[j] * (Pk + ps.p[j] / (rhoj * rhoj)) * gradW;  // Eq. 12
      const Vec3 ukj = uk - Vec3(ps.vx[j], ps.vy[j], ps.vz[j]);
      fv += (4 * nu_ * ps.mass[j] * rkj.dot(gradW) / ((rhok + rhoj) * (r2 + psi2))) * ukj;  // Eq. 12
    }
    fp *= double(ps.mass[k]);
    fv *= double(ps.mass[k]);
    Fp_ += fp;
    Fv_ += fv;
    const Vec3 arm = rk - cofr_;
    Mp_ += arm.cross(fp);
    Mv_ += arm.cross(fv);
  }
}

void Forces::compute(const ParticleStore& ps) {
  if (dimension_ == 2)
    computeDim<2>(ps);
  else
    computeDim<3>(ps);
}

void Forces::writeRow(std::ofstream& os, double time, const Vec3& p, const Vec3& v) {
  const Vec3 t = p + v;
  os.precision(8);
  os << time;
  for (const Vec3* a : {&t, &p, &v}) os << ' ' << a->x() << ' ' << a->y() << ' ' << a->z();
  os << '\n';
  os.flush();
}

void Forces::sample(const ParticleStore& ps, double time) {
  compute(ps);
  double sums[12];
  for (int d = 0; d < 3; ++d)
    sums[d] = Fp_[d], sums[3 + d] = Fv_[d], sums[6 + d] = Mp_[d], sums[9 + d] = Mv_[d];
  sumAll(sums, 12);  // over processes
  for (int d = 0; d < 3; ++d)
    Fp_[d] = sums[d], Fv_[d] = sums[3 + d], Mp_[d] = sums[6 + d], Mv_[d] = sums[9 + d];
  if (!writes()) return;
  writeRow(force_, time, Fp_, Fv_);
  writeRow(moment_, time, Mp_, Mv_);
}

void Forces::finish() {
  force_.flush();
  moment_.flush();
}

}  // namespace sph
