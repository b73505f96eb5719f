#pragma once
// Helpers for the io tests: a temporary folder removed afterwards, known particle stores, and
// bitwise comparison of stores.
#include <gtest/gtest.h>
#include <unistd.h>

#include <cmath>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <limits>
#include <random>
#include <sstream>
#include <string>
#include <vector>

#include "particles/ParticleStore.hpp"

namespace sph::test {

class TempDir {
 public:
  TempDir() {
    std::string tmpl = (std::filesystem::temp_directory_path() / "sphbasin-io-XXXXXX").string();
    if (!::mkdtemp(tmpl.data())) throw std::runtime_error("mkdtemp failed");
    path_ = tmpl;
  }
  ~TempDir() {
    std::error_code ec;
    std::filesystem::remove_all(path_, ec);
  }
  TempDir(const TempDir&) = delete;
  TempDir& operator=(const TempDir&) = delete;
  const std::filesystem::path& path() const { return path_; }
  std::filesystem::path operator/(const std::string& s) const { return path_ / s; }

 private:
  std::filesystem::path path_;
};

// A store of n particles with random values, awkward ones (-0, subnormal, huge, infinity, NaN)
// at the front, the optional fields nut and vorticity, and three group names.
inline ParticleStore randomStore(std::size_t n, unsigned seed = 1) {
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> u(-10, 10);
  ParticleStore ps;
  ps.addField("nut");
  ps.addField("vorticity");
  ps.groupNames = {"fluid", "walls", "paddle 1 (äöü)"};
  ps.dimension = 2;
  ps.dx = 0.0123456789;
  ps.h = 1.5 * ps.dx;
  ps.time = 0.1 + 0.2;  // not a short decimal
  ps.timeIndex = 1234567890123LL;
  const double awkward[] = {-0.0, std::numeric_limits<double>::denorm_min(),
                            std::numeric_limits<double>::max(), -std::numeric_limits<double>::infinity(),
                            std::numeric_limits<double>::quiet_NaN()};
  for (std::size_t i = 0; i < n; ++i) {
    const auto r = [&](std::size_t k) { return i < 5 ? awkward[(i + k) % 5] : u(rng); };
    ps.push_back(r(0), r(1), r(2), real(r(3)), real(r(4)), real(u(rng)), real(1000 + u(rng)),
                 real(u(rng) * 1e4), real(0.001 * (11 + u(rng))),
                 (std::uint64_t{1} << 63) + rng() % 1000000007ULL, static_cast<ParticleType>(rng() % 4),
                 static_cast<std::uint16_t>(rng() % 3));
    ps.field("nut").back() = real(u(rng) * 1e-6);
    ps.field("vorticity").back() = real(r(2));
  }
  return ps;
}

// Deterministic store whose values follow from the index (cheap to make large and to check).
inline ParticleStore indexedStore(std::size_t n, std::uint64_t firstId) {
  ParticleStore ps;
  ps.resize(n);
  for (std::size_t i = 0; i < n; ++i) {
    ps.x[i] = 0.001 * i;
    ps.y[i] = 0;
    ps.z[i] = 1.0 / (i + 1);
    ps.vx[i] = real(i % 7);
    ps.rho[i] = real(1000 + 0.01 * i);
    ps.mass[i] = real(0.5);
    ps.id[i] = firstId + i;
    ps.type[i] = static_cast<std::uint8_t>(i % 4);
  }
  ps.groupNames = {"all"};
  ps.time = 1;
  return ps;
}

template <class T>
::testing::AssertionResult sameBits(const std::vector<T>& a, const std::vector<T>& b,
                                    const std::string& what) {
  if (a.size() != b.size())
    return ::testing::AssertionFailure() << what << ": size " << a.size() << " vs " << b.size();
  if (!a.empty() && std::memcmp(a.data(), b.data(), a.size() * sizeof(T)) != 0) {
    for (std::size_t i = 0; i < a.size(); ++i)
      if (std::memcmp(&a[i], &b[i], sizeof(T)) != 0)
        return ::testing::AssertionFailure()
               << what << ": first difference at " << i << ": " << +a[i] << " vs " << +b[i];
  }
  return ::testing::AssertionSuccess();
}

inline void expectSameBits(const ParticleStore& a, const ParticleStore& b) {
  EXPECT_TRUE(sameBits(a.x, b.x, "x"));
  EXPECT_TRUE(sameBits(a.y, b.y, "y"));
  EXPECT_TRUE(sameBits(a.z, b.z, "z"));
  EXPECT_TRUE(sameBits(a.vx, b.vx, "vx"));
  EXPECT_TRUE(sameBits(a.vy, b.vy, "vy"));
  EXPECT_TRUE(sameBits(a.vz, b.vz, "vz"));
  EXPECT_TRUE(sameBits(a.rho, b.rho, "density"));
  EXPECT_TRUE(sameBits(a.p, b.p, "pressure"));
  EXPECT_TRUE(sameBits(a.mass, b.mass, "mass"));
  EXPECT_TRUE(sameBits(a.id, b.id, "id"));
  EXPECT_TRUE(sameBits(a.type, b.type, "type"));
  EXPECT_TRUE(sameBits(a.group, b.group, "group"));
  ASSERT_EQ(a.fields().size(), b.fields().size());
  for (const auto& [name, v] : a.fields()) {
    ASSERT_TRUE(b.hasField(name)) << name;
    EXPECT_TRUE(sameBits(v, b.field(name), name));
  }
}

inline std::string readText(const std::filesystem::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

inline void touch(const std::filesystem::path& p, const std::string& content = "") {
  std::filesystem::create_directories(p.parent_path());
  std::ofstream(p, std::ios::binary) << content;
}

}  // namespace sph::test
