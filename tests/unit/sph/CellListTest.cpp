// Cell list: after build() + reorder(), each particle's candidate ranges (forEachRange of its
// cell) hold every particle within the cell size L, checked against brute force O(N^2)
// (DESIGN §9: every optimised loop has a slow, obvious twin). And reorder() permutes every field.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <random>
#include <vector>

#include "sph/CellList.hpp"

using namespace sph;

namespace {

ParticleStore fromPositions(const std::vector<std::array<double, 3>>& r) {
  ParticleStore ps;
  for (std::size_t i = 0; i < r.size(); ++i)
    ps.push_back(r[i][0], r[i][1], r[i][2], 0, 0, 0, 1000, 0, 1, i, ParticleType::fluid, 0);
  return ps;
}

// Checks the cell structure and that every pair with |r_ij| <= L (strict: < L) is a candidate.
// Returns the number of pairs checked.
std::size_t checkNoPairMissed(ParticleStore ps, int dim, double L, bool inclusive) {
  CellList cells;
  cells.build(ps, dim, L);
  cells.reorder(ps);
  const std::size_t n = ps.size();
  EXPECT_EQ(cells.numParticles(), n);

  // Occupied cells partition [0, n) in ascending order; each particle lies in its cell's box.
  std::uint32_t next = 0;
  for (std::uint32_t c : cells.occupiedCells()) {
    EXPECT_EQ(cells.begin(c), next);
    EXPECT_LT(cells.begin(c), cells.end(c));
    next = cells.end(c);
    const auto ctr = cells.centre(c);
    for (std::uint32_t i = cells.begin(c); i < cells.end(c); ++i) {
      const double r[3] = {ps.x[i], ps.y[i], ps.z[i]};
      for (int d = 0; d < 3; ++d) {
        if (dim == 2 && d == 1) continue;
        EXPECT_LE(std::abs(r[d] - ctr[d]), 0.5 * L * (1 + 1e-12)) << "particle " << i << " not in its cell";
      }
    }
  }
  EXPECT_EQ(next, n);

  std::size_t pairs = 0;
  std::vector<std::uint8_t> cand(n);
  for (std::uint32_t c : cells.occupiedCells()) {
    std::fill(cand.begin(), cand.end(), 0);
    int ranges = 0;
    cells.forEachRange(c, [&](std::uint32_t b, std::uint32_t e) {
      ++ranges;
      EXPECT_LT(b, e);
      EXPECT_LE(e, n);
      for (std::uint32_t j = b; j < e; ++j) ++cand[j];
    });
    EXPECT_EQ(*std::max_element(cand.begin(), cand.end()), 1) << "ranges overlap";
    EXPECT_LE(ranges, dim == 2 ? 3 : 9);
    for (std::uint32_t i = cells.begin(c); i < cells.end(c); ++i)
      for (std::size_t j = 0; j < n; ++j) {
        const double dx = ps.x[i] - ps.x[j], dy = dim == 3 ? ps.y[i] - ps.y[j] : 0, dz = ps.z[i] - ps.z[j];
        const double d2 = dx * dx + dy * dy + dz * dz;
        if (inclusive ? d2 <= L * L : d2 < L * L) {
          ++pairs;
          EXPECT_TRUE(cand[j]) << "pair (id " << ps.id[i] << ", id " << ps.id[j] << ") at distance "
                               << std::sqrt(d2) << " missed; L = " << L;
        }
      }
  }
  return pairs;
}

std::vector<std::array<double, 3>> randomSet(int dim, std::size_t n, double lo, double hi, unsigned seed) {
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> u(lo, hi);
  std::vector<std::array<double, 3>> r(n);
  for (auto& p : r) p = {u(rng), dim == 3 ? u(rng) : 0.0, u(rng)};
  return r;
}

}  // namespace

TEST(CellList, RandomSets2D) {
  for (unsigned seed : {1u, 2u, 3u}) {
    auto r = randomSet(2, 1500, -0.3, 0.7, seed);
    // A far cluster: many empty cells and rows in between.
    auto far = randomSet(2, 100, 3.0, 3.2, seed + 10);
    r.insert(r.end(), far.begin(), far.end());
    const double L = 0.0312;
    EXPECT_GT(checkNoPairMissed(fromPositions(r), 2, L, false), 3000u);
  }
}

TEST(CellList, RandomSets3D) {
  for (unsigned seed : {4u, 5u}) {
    auto r = randomSet(3, 2000, 0.1, 0.5, seed);
    auto far = randomSet(3, 100, -1.2, -1.0, seed + 10);
    r.insert(r.end(), far.begin(), far.end());
    const double L = 0.061;
    EXPECT_GT(checkNoPairMissed(fromPositions(r), 3, L, false), 4000u);
  }
}

// A lattice of spacing dx with L = 2h (1 + skin), h = 1.5 dx, as the scheme uses it.
TEST(CellList, Lattice) {
  const double dx = 0.01, L = 2 * 1.5 * dx * 1.04;
  for (int dim : {2, 3}) {
    std::vector<std::array<double, 3>> r;
    const int ny = dim == 3 ? 12 : 1;
    for (int k = 0; k < 15; ++k)
      for (int j = 0; j < ny; ++j)
        for (int i = 0; i < 20; ++i) r.push_back({0.1 + i * dx, dim == 3 ? j * dx : 0.0, -0.05 + k * dx});
    EXPECT_GT(checkNoPairMissed(fromPositions(r), dim, L, false), r.size() * (dim == 2 ? 20u : 80u));
  }
}

// Particles exactly on cell faces (dyadic coordinates, so all arithmetic is exact), with
// pairs at exactly distance L: the guarantee holds including |r_ij| = L.
TEST(CellList, ParticlesOnCellFaces) {
  const double L = 0.25;
  for (int dim : {2, 3}) {
    std::vector<std::array<double, 3>> r;
    const int ny = dim == 3 ? 9 : 1;
    for (int k = 0; k < 9; ++k)
      for (int j = 0; j < ny; ++j)
        for (int i = 0; i < 9; ++i)
          r.push_back({-1.0 + i * 0.125, dim == 3 ? 0.5 + j * 0.125 : 0.0, k * 0.125});
    const std::size_t pairs = checkNoPairMissed(fromPositions(r), dim, L, true);
    EXPECT_GT(pairs, r.size() * (dim == 2 ? 10u : 25u));  // interior: 13 (2D), 33 (3D)
  }
}

// reorder() carries every field with its particle; the order is a stable sort by cell.
TEST(CellList, ReorderPermutesAllFields) {
  for (int dim : {2, 3}) {
    auto r = randomSet(dim, 500, 0, 0.4, 11u + unsigned(dim));
    ParticleStore ps;
    ps.addField("nut");
    auto f = [](std::uint64_t id, int k) { return real(1000 + 7 * double(id) + 0.125 * k); };
    for (std::size_t i = 0; i < r.size(); ++i) {
      const std::uint64_t id = 1000 + 3 * i;
      ps.push_back(r[i][0], r[i][1], r[i][2], f(id, 1), f(id, 2), f(id, 3), f(id, 4), f(id, 5), f(id, 6), id,
                   ParticleType(i % 4), std::uint16_t(i % 7));
      ps.field("nut").back() = f(id, 7);
    }
    const ParticleStore before = ps;
    CellList cells;
    cells.build(ps, dim, 0.05);
    std::vector<double> extra(ps.size()), buf;
    for (std::size_t i = 0; i < ps.size(); ++i) extra[i] = double(ps.id[i]) * 0.5;
    cells.reorder(ps);
    cells.reorder(extra, buf);

    const auto& order = cells.order();
    ASSERT_EQ(order.size(), ps.size());
    std::vector<std::uint8_t> seen(ps.size(), 0);
    for (std::size_t i = 0; i < ps.size(); ++i) {
      const std::uint32_t o = order[i];
      ASSERT_LT(o, ps.size());
      EXPECT_EQ(seen[o]++, 0) << "order is not a permutation";
      const std::uint64_t id = ps.id[i];
      EXPECT_EQ(id, before.id[o]);
      EXPECT_EQ(ps.x[i], before.x[o]);
      EXPECT_EQ(ps.y[i], before.y[o]);
      EXPECT_EQ(ps.z[i], before.z[o]);
      EXPECT_EQ(ps.vx[i], f(id, 1));
      EXPECT_EQ(ps.vy[i], f(id, 2));
      EXPECT_EQ(ps.vz[i], f(id, 3));
      EXPECT_EQ(ps.rho[i], f(id, 4));
      EXPECT_EQ(ps.p[i], f(id, 5));
      EXPECT_EQ(ps.mass[i], f(id, 6));
      EXPECT_EQ(ps.field("nut")[i], f(id, 7));
      EXPECT_EQ(ps.type[i], before.type[o]);
      EXPECT_EQ(ps.group[i], before.group[o]);
      EXPECT_EQ(extra[i], double(id) * 0.5);
    }
    // Sorted by cell, stable within a cell (original index ascending).
    for (std::uint32_t c : cells.occupiedCells())
      for (std::uint32_t i = cells.begin(c) + 1; i < cells.end(c); ++i) EXPECT_LT(order[i - 1], order[i]);
  }
}
