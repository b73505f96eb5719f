#include "particles/ParticleStore.hpp"
#include "core/Error.hpp"

#include <gtest/gtest.h>

using namespace sph;

namespace {
ParticleStore threeParticles() {
  ParticleStore ps;
  ps.addField("nut");
  for (int i = 0; i < 3; ++i)
    ps.push_back(i, 0, 10 * i, 1, 2, 3, 1000 + i, i, 0.1, 100 + i, ParticleType::fluid, 0);
  ps.field("nut") = {0.5, 1.5, 2.5};
  return ps;
}
}  // namespace

TEST(ParticleStore, PermuteCarriesEveryField) {
  ParticleStore ps = threeParticles();
  ps.permute({2, 0, 1});
  EXPECT_EQ(ps.id[0], 102u);
  EXPECT_DOUBLE_EQ(ps.z[0], 20.0);
  EXPECT_DOUBLE_EQ(ps.rho[1], 1000.0);
  EXPECT_DOUBLE_EQ(ps.field("nut")[0], 2.5);
  EXPECT_DOUBLE_EQ(ps.field("nut")[2], 1.5);
}

TEST(ParticleStore, EraseFlaggedKeepsOrder) {
  ParticleStore ps = threeParticles();
  EXPECT_EQ(ps.eraseFlagged({0, 1, 0}), 1u);
  ASSERT_EQ(ps.size(), 2u);
  EXPECT_EQ(ps.id[0], 100u);
  EXPECT_EQ(ps.id[1], 102u);
  EXPECT_EQ(ps.field("nut").size(), 2u);
}

TEST(ParticleStore, AppendAndGroups) {
  ParticleStore a = threeParticles(), b = threeParticles();
  a.append(b, 1, 3);
  EXPECT_EQ(a.size(), 5u);
  EXPECT_EQ(a.field("nut").size(), 5u);
  EXPECT_EQ(a.maxId(), 102u);
  EXPECT_EQ(a.groupIndex("tank"), 0);
  EXPECT_EQ(a.groupIndex("column"), 1);
  EXPECT_EQ(a.groupIndex("tank"), 0);
  EXPECT_EQ(a.count(ParticleType::fluid), 5u);
  EXPECT_THROW(a.field("missing"), FatalError);
}
