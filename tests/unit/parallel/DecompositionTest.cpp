// Subdomain boxes, decomposition methods (one process: the same code a parallel run uses with
// global reductions), particle packing, and the cell list's ghost block.
#include <gtest/gtest.h>

#include <numeric>
#include <random>

#include "../core/TempCase.hpp"
#include "core/Dictionary.hpp"
#include "parallel/DecompositionMethod.hpp"
#include "parallel/DecompositionReport.hpp"
#include "parallel/ParticlePacking.hpp"
#include "parallel/Subdomains.hpp"
#include "sph/CellList.hpp"
#include "sph/Scheme.hpp"

namespace sph {
namespace {

// A 3D block of nx x ny x nz particles, spacing dx, fluid below z = zFluid.
ParticleStore block(int nx, int ny, int nz, double dx, double zFluid = 1e9) {
  ParticleStore ps;
  ps.dimension = 3;
  ps.dx = dx;
  std::uint64_t id = 0;
  for (int k = 0; k < nz; ++k)
    for (int j = 0; j < ny; ++j)
      for (int i = 0; i < nx; ++i) {
        const double z = (k + 0.5) * dx;
        ps.push_back((i + 0.5) * dx, (j + 0.5) * dx, z, 0, 0, 0, 1000, 0, 1, id++,
                     z < zFluid ? ParticleType::fluid : ParticleType::wall, 0);
      }
  return ps;
}

std::vector<std::size_t> counts(const ParticleStore& ps, const Subdomains& sub) {
  std::vector<std::size_t> n(std::size_t(sub.size()), 0);
  for (int r : ownersOf(ps, sub)) ++n[std::size_t(r)];
  return n;
}

Dictionary dict(const std::string& text) { return Dictionary::parse(text, "decomposeParDict"); }

TEST(Subdomains, OwnerAndDistance) {
  Box a, b;
  a.upper[0] = 1.0;
  b.lower[0] = 1.0;
  const Subdomains s{"slab", 3, {a, b}};
  EXPECT_EQ(s.owner(0.999, 5, -3), 0);
  EXPECT_EQ(s.owner(1.0, 5, -3), 1);  // a point on a cut belongs to the upper box
  EXPECT_DOUBLE_EQ(b.distance2(0.7, 0, 0, 3), 0.09);
  EXPECT_DOUBLE_EQ(a.distance2(0.7, 0, 0, 3), 0.0);
}

TEST(Subdomains, TextRoundTripIsExact) {
  test::TempCase tc;
  Box a, b;
  a.upper[0] = 0.1 + 0.2;  // not a short decimal
  b.lower[0] = a.upper[0];
  const Subdomains s{"slab", 2, {a, b}};
  tc.write("uniform/decomposition", s.text());
  const Subdomains r = Subdomains::read(tc.dir());
  ASSERT_EQ(r.size(), 2);
  EXPECT_EQ(r.method, "slab");
  EXPECT_EQ(r.dimension, 2);
  EXPECT_EQ(r.boxes[0].upper[0], a.upper[0]);
  EXPECT_EQ(r.boxes[1].lower[0], a.upper[0]);
  EXPECT_EQ(r.boxes[1].upper[2], unboundedCoordinate);
}

TEST(Decomposition, SlabsBalanceParticleCount) {
  const ParticleStore ps = block(40, 4, 10, 0.01);  // 40 planes of 40 particles
  for (int n : {2, 3, 4, 5}) {
    const Subdomains s =
        decompose(dict("numberOfSubdomains " + std::to_string(n) + "; method slab;"), ps, 3, Communicator{});
    const auto c = counts(ps, s);
    const double mean = double(ps.size()) / n;
    for (auto k : c) EXPECT_LE(std::abs(double(k) - mean), 40.0 + 1e-9) << n << " slabs";  // one plane
    EXPECT_EQ(std::accumulate(c.begin(), c.end(), std::size_t(0)), ps.size());
  }
}

TEST(Decomposition, WorkBalanceWeighsFluidMore) {
  // Fluid (weight 1) in the lower half, walls (0.4) above: z is the long axis for rcb.
  const ParticleStore ps = block(4, 4, 100, 0.01, 0.5);
  const Subdomains s =
      decompose(dict("numberOfSubdomains 2; method rcb; balance work;"), ps, 3, Communicator{});
  const auto w = balanceWeights(ps, true);
  double w0 = 0, w1 = 0;
  const auto owner = ownersOf(ps, s);
  for (std::size_t i = 0; i < ps.size(); ++i) (owner[i] == 0 ? w0 : w1) += w[i];
  EXPECT_NEAR(w0 / (w0 + w1), 0.5, 16 * 1.0 / (w0 + w1));  // within one plane of fluid
  EXPECT_GT(s.boxes[0].upper[2], 0.35);                    // the cut sits in the fluid, above its middle
}

TEST(Decomposition, RcbAnyCountCutsLongestAxisAndTiles) {
  const ParticleStore ps = block(30, 20, 10, 0.01);
  const Subdomains s = decompose(dict("numberOfSubdomains 6; method rcb;"), ps, 3, Communicator{});
  ASSERT_EQ(s.size(), 6);
  const auto c = counts(ps, s);
  // Within one lattice plane of each sub-box (13 x 10 particles of 1000).
  for (auto k : c) EXPECT_NEAR(double(k), ps.size() / 6.0, 0.1 * ps.size() / 6.0);
  EXPECT_LT(s.boxes[0].upper[0], 1.0);  // first cut across x, the longest extent
}

TEST(Decomposition, SlabDirectionCutsAcrossTheChosenAxis) {
  const ParticleStore ps = block(10, 30, 4, 0.01);  // 30 planes of 40 particles along y
  const Subdomains s =
      decompose(dict("numberOfSubdomains 3; method slab; direction y;"), ps, 3, Communicator{});
  ASSERT_EQ(s.size(), 3);
  for (auto k : counts(ps, s)) EXPECT_EQ(k, ps.size() / 3);  // 10 planes each
  EXPECT_NEAR(s.boxes[0].upper[1], 0.1, 0.01);
  EXPECT_EQ(s.boxes[0].upper[0], unboundedCoordinate);  // no cut across x
  try {
    decompose(dict("numberOfSubdomains 2; method slab; direction w;"), ps, 3, Communicator{});
    FAIL() << "no error";
  } catch (const FatalError& e) {
    const std::string m = e.what();
    EXPECT_NE(m.find("direction"), std::string::npos) << m;
    EXPECT_NE(m.find("x y z"), std::string::npos) << m;
  }
  ParticleStore flat = block(10, 1, 10, 0.01);
  flat.dimension = 2;
  EXPECT_THROW(decompose(dict("numberOfSubdomains 2; method slab; direction y;"), flat, 2, Communicator{}),
               FatalError);
}

// decomposeCase reports the halo the solver will use: sphProperties' hCoef and neighbourSkin,
// else the scheme's defaults, whatever h the particle file carries.
TEST(DecompositionReport, HaloWidthIsTheSolvers) {
  test::TempCase tc;
  const CaseDirectory cd(tc.dir());
  ParticleStore ps = block(2, 2, 2, 0.01);
  ps.h = 0.015;
  SchemeSettings s;
  s.dimension = 3;
  s.dx = 0.01;
  s.c0 = 10;
  EXPECT_DOUBLE_EQ(haloWidthEstimate(cd, ps), Scheme::create(s)->haloWidth());  // no sphProperties
  tc.write("constant/sphProperties", "hCoef 2;\nneighbourSkin 0.2;\n");
  s.hCoef = 2;
  s.neighbourSkin = 0.2;
  EXPECT_DOUBLE_EQ(haloWidthEstimate(cd, ps), Scheme::create(s)->haloWidth());
}

TEST(Decomposition, UnknownMethodListsValid) {
  const ParticleStore ps = block(4, 4, 4, 0.01);
  try {
    decompose(dict("numberOfSubdomains 2; method scotch;"), ps, 3, Communicator{});
    FAIL() << "no error";
  } catch (const FatalError& e) {
    const std::string m = e.what();
    EXPECT_NE(m.find("scotch"), std::string::npos) << m;
    EXPECT_NE(m.find("valid: rcb slab"), std::string::npos) << m;
    EXPECT_NE(m.find("method"), std::string::npos) << m;
  }
}

TEST(ParticlePacking, RecordsRoundTripWithOptionalFields) {
  ParticleStore a = block(3, 2, 2, 0.1);
  auto& nu = a.addField("nuT");
  for (std::size_t i = 0; i < nu.size(); ++i) nu[i] = real(0.5 * double(i));
  a.groupNames = {"fluid"};
  std::vector<char> bytes;
  packRecords(a, {5, 1, 7}, bytes);
  EXPECT_EQ(bytes.size(), 3 * recordBytes(a));
  ParticleStore b;
  b.addField("nuT");
  EXPECT_EQ(unpackRecords(b, bytes), 3u);
  ASSERT_EQ(b.size(), 3u);
  const std::uint32_t src[3] = {5, 1, 7};
  for (std::size_t k = 0; k < 3; ++k) {
    EXPECT_EQ(b.id[k], a.id[src[k]]);
    EXPECT_EQ(b.x[k], a.x[src[k]]);
    EXPECT_EQ(b.z[k], a.z[src[k]]);
    EXPECT_EQ(b.field("nuT")[k], a.field("nuT")[src[k]]);
  }
}

TEST(CellList, GhostsStayAfterOwnedAndAreCandidates) {
  std::mt19937 gen(3);
  std::uniform_real_distribution<double> u(0, 0.2);
  ParticleStore ps;
  ps.dimension = 3;
  for (std::uint64_t i = 0; i < 400; ++i)
    ps.push_back(u(gen), u(gen), u(gen), 0, 0, 0, 1000, 0, 1, i, ParticleType::fluid, 0);
  ps.ghosts = 150;  // the last 150 play ghosts
  CellList cl;
  cl.build(ps, 3, 0.05);
  cl.reorder(ps);
  for (std::size_t i = 0; i < ps.size(); ++i)
    EXPECT_EQ(ps.id[i] >= 250, i >= 250) << "ghosts left their block";
  // Every particle within a cell of each owned particle is among its candidates (brute force).
  std::size_t owned = 0;
  for (std::uint32_t cell : cl.occupiedCells()) {
    for (std::uint32_t i = cl.begin(cell); i < cl.end(cell); ++i) {
      ++owned;
      std::vector<char> seen(ps.size(), 0);
      cl.forEachRange(cell, [&](std::uint32_t b, std::uint32_t e) {
        for (std::uint32_t j = b; j < e; ++j) seen[j] = 1;
      });
      for (std::size_t j = 0; j < ps.size(); ++j) {
        const double d2 =
            std::pow(ps.x[i] - ps.x[j], 2) + std::pow(ps.y[i] - ps.y[j], 2) + std::pow(ps.z[i] - ps.z[j], 2);
        if (d2 < 0.05 * 0.05) {
          EXPECT_TRUE(seen[j]) << "missed neighbour " << ps.id[j] << " of " << ps.id[i];
        }
      }
    }
  }
  EXPECT_EQ(owned, 250u);  // occupied cells cover the owned particles only
}

}  // namespace
}  // namespace sph
