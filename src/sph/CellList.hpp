#pragma once
// Cell-linked list over particles kept sorted by cell (DESIGN §4, neighbour search).
//
// Cells are cubes of side L >= 2h (the caller adds a skin, see SchemeSettings). Cells are
// numbered x fastest, then z (2D; the x-z plane) or x, y, z (3D). build() counting-sorts the
// particles by cell (stable, so the order is deterministic); after the store has been put in
// that order (reorder()), the cells x-1..x+1 of one row are one contiguous index range: a
// particle's candidates are 3 ranges in 2D, 9 in 3D.
//
// Why no pair is missed: if |r_i - r_j| < L at build time, their cells differ by at most one
// in each direction, so j lies in one of i's ranges. With cells of 2h + s this holds until
// some particle has moved s/2 since the build (the scheme tracks that bound and re-sorts).
//
// Ghosts (the store's last ps.ghosts entries, MPI halo copies) are sorted as a block of their
// own after the owned particles: occupiedCells() and begin()/end() cover owned particles
// only (the ones whose rates are computed), and forEachRange() also emits each row's ghosts.
//
// Periodic boundaries (later): forEachRange is the one place to wrap a row at the grid edge;
// it would emit the wrapped part as a further range with its image shift.
#include <array>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <vector>

#include "particles/ParticleStore.hpp"

namespace sph {

class CellList {
 public:
  // Sorts by cell: computes order() (element i of the new order is old particle order()[i])
  // and the cell ranges for that new order. Throws FatalError on a non-finite position or a
  // grid of more than 2^31 cells.
  void build(const ParticleStore& ps, int dim, double cellSize);

  // Permutes every array of the store (standard and optional fields) into order().
  void reorder(ParticleStore& ps);
  // Permutes any further per-particle array the same way (integrator scratch).
  template <class T>
  void reorder(std::vector<T>& v, std::vector<T>& buffer) const;

  const std::vector<std::uint32_t>& order() const { return order_; }
  int dimension() const { return dim_; }
  double cellSize() const { return L_; }
  const std::array<double, 3>& origin() const { return origin_; }
  const std::array<int, 3>& gridSize() const { return n_; }  // cells in x, y, z (2D: y = 1)
  std::size_t numParticles() const { return numParticles_; }

  // Cells holding owned particles, ascending.
  const std::vector<std::uint32_t>& occupiedCells() const { return occupied_; }
  std::uint32_t begin(std::uint32_t cell) const { return cellStart_[cell]; }
  std::uint32_t end(std::uint32_t cell) const { return cellStart_[cell + 1]; }
  // Integer coordinates (x, y, z) of a cell; 2D: y = 0.
  std::array<int, 3> coords(std::uint32_t cell) const;
  // Centre of a cell (2D: y = 0).
  std::array<double, 3> centre(std::uint32_t cell) const;
  // The cell holding a point (clamped into the grid; 2D: y ignored): a particle's own cell, or
  // the one whose ranges hold a point's neighbours within L (a wall's mirror, a probe).
  std::uint32_t cellAt(double x, double y, double z) const {
    const auto index = [&](int d, double q) {
      const double c = std::floor((q - origin_[std::size_t(d)]) * invL_);
      return c <= 0 ? 0 : c >= n_[std::size_t(d)] - 1 ? n_[std::size_t(d)] - 1 : int(c);
    };
    const int cx = index(0, x), cz = index(2, z), cy = dim_ == 3 ? index(1, y) : 0;
    return std::uint32_t((std::size_t(cz) * std::size_t(n_[1]) + std::size_t(cy)) * std::size_t(n_[0]) +
                         std::size_t(cx));
  }

  // Calls f(begin, end) for each of the contiguous candidate ranges of a cell: rows
  // (x-1..x+1) at each (z) or (y, z) offset, clipped at the grid; empty rows are skipped.
  template <class F>
  void forEachRange(std::uint32_t cell, F&& f) const;

 private:
  int dim_ = 3;
  double L_ = 1, invL_ = 1;
  std::array<double, 3> origin_{0, 0, 0};
  std::array<int, 3> n_{1, 1, 1};
  std::vector<std::uint32_t> cellStart_;   // size cells + 1 (owned particles)
  std::vector<std::uint32_t> ghostStart_;  // the same for ghosts, offset by the owned count
  std::size_t numParticles_ = 0;
  bool hasGhosts_ = false;
  std::vector<std::uint32_t> key_, order_, occupied_;
  // Reorder buffers, kept to avoid reallocation.
  std::vector<double> bufD_;
  std::vector<real> bufR_;
  std::vector<std::uint64_t> bufU64_;
  std::vector<std::uint16_t> bufU16_;
  std::vector<std::uint8_t> bufU8_;
};

template <class T>
void CellList::reorder(std::vector<T>& v, std::vector<T>& buffer) const {
  const std::size_t n = order_.size();
  buffer.resize(n);
  const std::uint32_t* o = order_.data();
  const T* src = v.data();
  T* dst = buffer.data();
#pragma omp parallel for schedule(static)
  for (std::size_t i = 0; i < n; ++i) dst[i] = src[o[i]];
  v.swap(buffer);
}

template <class F>
void CellList::forEachRange(std::uint32_t cell, F&& f) const {
  const auto c = coords(cell);
  const int x0 = c[0] > 0 ? c[0] - 1 : 0;
  const int x1 = c[0] + 1 < n_[0] ? c[0] + 1 : n_[0] - 1;
  const int y0 = dim_ == 3 && c[1] > 0 ? c[1] - 1 : c[1];
  const int y1 = dim_ == 3 && c[1] + 1 < n_[1] ? c[1] + 1 : c[1];
  const int z0 = c[2] > 0 ? c[2] - 1 : 0;
  const int z1 = c[2] + 1 < n_[2] ? c[2] + 1 : n_[2] - 1;
  for (int z = z0; z <= z1; ++z)
    for (int y = y0; y <= y1; ++y) {
      const std::size_t row = (std::size_t(z) * std::size_t(n_[1]) + std::size_t(y)) * std::size_t(n_[0]);
      const std::uint32_t b = cellStart_[row + std::size_t(x0)], e = cellStart_[row + std::size_t(x1) + 1];
      if (b < e) f(b, e);
      if (hasGhosts_) {
        const std::uint32_t gb = ghostStart_[row + std::size_t(x0)],
                            ge = ghostStart_[row + std::size_t(x1) + 1];
        if (gb < ge) f(gb, ge);
      }
    }
}

}  // namespace sph
