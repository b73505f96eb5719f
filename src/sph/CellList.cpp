#include "sph/CellList.hpp"

#include <algorithm>
#include <cmath>
#include <sstream>

#include "core/Error.hpp"

namespace sph {

std::array<int, 3> CellList::coords(std::uint32_t cell) const {
  const int cx = int(cell % std::uint32_t(n_[0]));
  const std::uint32_t rest = cell / std::uint32_t(n_[0]);
  return {cx, int(rest % std::uint32_t(n_[1])), int(rest / std::uint32_t(n_[1]))};
}

std::array<double, 3> CellList::centre(std::uint32_t cell) const {
  const auto c = coords(cell);
  std::array<double, 3> r;
  for (int d = 0; d < 3; ++d) r[d] = origin_[d] + (c[d] + 0.5) * L_;
  if (dim_ == 2) r[1] = 0;
  return r;
}

void CellList::build(const ParticleStore& ps, int dim, double cellSize) {
  if (!(cellSize > 0)) throw FatalError("CellList: cell size must be > 0");
  dim_ = dim;
  L_ = cellSize;
  invL_ = 1.0 / cellSize;
  const std::size_t np = ps.size();
  const std::vector<double>* pos[3] = {&ps.x, &ps.y, &ps.z};

  // Bounding box (finite positions only; a NaN is an error here).
  std::array<double, 3> lo{0, 0, 0}, hi{0, 0, 0};
  for (int d = 0; d < 3; ++d) {
    if (dim == 2 && d == 1) continue;
    double mn = np ? (*pos[d])[0] : 0, mx = mn;
    const double* v = pos[d]->data();
#pragma omp parallel for reduction(min : mn) reduction(max : mx) schedule(static)
    for (std::size_t i = 0; i < np; ++i) {
      mn = std::min(mn, v[i]);
      mx = std::max(mx, v[i]);
    }
    if (!std::isfinite(mn) || !std::isfinite(mx)) {
      for (std::size_t i = 0; i < np; ++i)
        if (!std::isfinite(v[i])) {
          std::ostringstream os;
          os << "CellList: particle id " << ps.id[i] << " has a non-finite position";
          throw FatalError(os.str());
        }
    }
    lo[d] = mn;
    hi[d] = mx;
  }
  std::size_t cells = 1;
  for (int d = 0; d < 3; ++d) {
    if (dim == 2 && d == 1) {
      origin_[d] = 0;
      n_[d] = 1;
      continue;
    }
    origin_[d] = lo[d];
    const double span = (hi[d] - lo[d]) * invL_;
    if (span > 2e9) throw FatalError("CellList: particles spread over too many cells");
    n_[d] = int(span) + 1;
    cells *= std::size_t(n_[d]);
  }
  if (cells > (std::size_t(1) << 31)) {
    std::ostringstream os;
    os << "CellList: " << cells << " cells (grid " << n_[0] << " x " << n_[1] << " x " << n_[2]
       << ") is too many; particles far outside the domain?";
    throw FatalError(os.str());
  }

  // Cell key of each particle.
  key_.resize(np);
  const double* px = ps.x.data();
  const double* py = ps.y.data();
  const double* pz = ps.z.data();
  std::uint32_t* key = key_.data();
#pragma omp parallel for schedule(static)
  for (std::size_t i = 0; i < np; ++i) key[i] = cellAt(px[i], py[i], pz[i]);

  // Stable counting sort, owned particles and ghosts (the store's last ps.ghosts) apart, so
  // that ghosts stay the last block of the store.
  const std::size_t nOwned = ps.owned();
  cellStart_.assign(cells + 1, 0);
  for (std::size_t i = 0; i < nOwned; ++i) ++cellStart_[key[i] + 1];
  occupied_.clear();
  for (std::size_t c = 0; c < cells; ++c) {
    if (cellStart_[c + 1]) occupied_.push_back(std::uint32_t(c));
    cellStart_[c + 1] += cellStart_[c];
  }
  order_.resize(np);
  {
    std::vector<std::uint32_t> next(cellStart_.begin(), cellStart_.end() - 1);
    for (std::size_t i = 0; i < nOwned; ++i) order_[next[key[i]]++] = std::uint32_t(i);
  }
  numParticles_ = np;
  hasGhosts_ = np > nOwned;
  ghostStart_.clear();
  if (!hasGhosts_) return;
  ghostStart_.assign(cells + 1, 0);
  ghostStart_[0] = std::uint32_t(nOwned);
  for (std::size_t i = nOwned; i < np; ++i) ++ghostStart_[key[i] + 1];
  for (std::size_t c = 0; c < cells; ++c) ghostStart_[c + 1] += ghostStart_[c];
  std::vector<std::uint32_t> next(ghostStart_.begin(), ghostStart_.end() - 1);
  for (std::size_t i = nOwned; i < np; ++i) order_[next[key[i]]++] = std::uint32_t(i);
}

void CellList::reorder(ParticleStore& ps) {
  reorder(ps.x, bufD_);
  reorder(ps.y, bufD_);
  reorder(ps.z, bufD_);
  reorder(ps.vx, bufR_);
  reorder(ps.vy, bufR_);
  reorder(ps.vz, bufR_);
  reorder(ps.rho, bufR_);
  reorder(ps.p, bufR_);
  reorder(ps.mass, bufR_);
  reorder(ps.id, bufU64_);
  reorder(ps.type, bufU8_);
  reorder(ps.group, bufU16_);
  std::vector<std::string> names;
  for (const auto& [name, v] : ps.fields()) names.push_back(name);
  for (const auto& name : names) reorder(ps.field(name), bufR_);
}

}  // namespace sph
