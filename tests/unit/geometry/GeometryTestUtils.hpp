#pragma once
// Helpers of the geometry tests: triangle meshes (torus, cube) written as STL (ascii,
// binary), OBJ and PLY; a case built from setupDict text; distances and kernel sums.
#include <array>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <map>
#include <numbers>
#include <string>
#include <unordered_map>
#include <vector>

#include "geometry/CaseBuilder.hpp"

namespace sph::test {

using Tri = std::array<std::array<float, 3>, 3>;  // float: what STL stores

// A torus about the z axis through `c`: major radius R, tube radius r; outward triangles.
inline std::vector<Tri> torus(double R, double r, int nu, int nv, std::array<double, 3> c = {0, 0, 0}) {
  auto v = [&](int i, int j) {
    const double u = 2 * std::numbers::pi * (i % nu) / nu, w = 2 * std::numbers::pi * (j % nv) / nv;
    return std::array<float, 3>{static_cast<float>(c[0] + (R + r * std::cos(w)) * std::cos(u)),
                                static_cast<float>(c[1] + (R + r * std::cos(w)) * std::sin(u)),
                                static_cast<float>(c[2] + r * std::sin(w))};
  };
  std::vector<Tri> t;
  for (int i = 0; i < nu; ++i)
    for (int j = 0; j < nv; ++j) {
      t.push_back({v(i, j), v(i + 1, j), v(i + 1, j + 1)});
      t.push_back({v(i, j), v(i + 1, j + 1), v(i, j + 1)});
    }
  return t;
}

// An axis-aligned box [lo, hi], outward triangles.
inline std::vector<Tri> cube(std::array<float, 3> lo, std::array<float, 3> hi) {
  auto P = [&](int a, int b, int c) {
    return std::array<float, 3>{a ? hi[0] : lo[0], b ? hi[1] : lo[1], c ? hi[2] : lo[2]};
  };
  const int q[6][4][3] = {
      {{0, 0, 0}, {0, 1, 0}, {1, 1, 0}, {1, 0, 0}}, {{0, 0, 1}, {1, 0, 1}, {1, 1, 1}, {0, 1, 1}},
      {{0, 0, 0}, {1, 0, 0}, {1, 0, 1}, {0, 0, 1}}, {{0, 1, 0}, {0, 1, 1}, {1, 1, 1}, {1, 1, 0}},
      {{0, 0, 0}, {0, 0, 1}, {0, 1, 1}, {0, 1, 0}}, {{1, 0, 0}, {1, 1, 0}, {1, 1, 1}, {1, 0, 1}}};
  std::vector<Tri> t;
  for (const auto& f : q) {
    auto a = P(f[0][0], f[0][1], f[0][2]), b = P(f[1][0], f[1][1], f[1][2]), c = P(f[2][0], f[2][1], f[2][2]),
         d = P(f[3][0], f[3][1], f[3][2]);
    t.push_back({a, b, c});
    t.push_back({a, c, d});
  }
  return t;
}

inline std::vector<Tri> flipped(std::vector<Tri> t) {
  for (auto& x : t) std::swap(x[1], x[2]);
  return t;
}

inline std::array<float, 3> normalOf(const Tri& t) {
  const float ux = t[1][0] - t[0][0], uy = t[1][1] - t[0][1], uz = t[1][2] - t[0][2];
  const float vx = t[2][0] - t[0][0], vy = t[2][1] - t[0][1], vz = t[2][2] - t[0][2];
  std::array<float, 3> n{uy * vz - uz * vy, uz * vx - ux * vz, ux * vy - uy * vx};
  const float l = std::sqrt(n[0] * n[0] + n[1] * n[1] + n[2] * n[2]);
  for (auto& c : n) c = l > 0 ? c / l : 0;
  return n;
}

inline void writeStlAscii(const std::filesystem::path& f, const std::vector<Tri>& tris) {
  std::FILE* o = std::fopen(f.string().c_str(), "w");
  std::fprintf(o, "solid test\n");
  for (const auto& t : tris) {
    const auto n = normalOf(t);
    std::fprintf(o, " facet normal %.9g %.9g %.9g\n  outer loop\n", n[0], n[1], n[2]);
    for (const auto& v : t) std::fprintf(o, "   vertex %.9g %.9g %.9g\n", v[0], v[1], v[2]);
    std::fprintf(o, "  endloop\n endfacet\n");
  }
  std::fprintf(o, "endsolid test\n");
  std::fclose(o);
}

inline void writeStlBinary(const std::filesystem::path& f, const std::vector<Tri>& tris) {
  std::ofstream o(f, std::ios::binary);
  char header[80] = "binary STL written by the sphbasin geometry tests";
  o.write(header, 80);
  const std::uint32_t n = static_cast<std::uint32_t>(tris.size());
  o.write(reinterpret_cast<const char*>(&n), 4);
  for (const auto& t : tris) {
    const auto nn = normalOf(t);
    o.write(reinterpret_cast<const char*>(nn.data()), 12);
    for (const auto& v : t) o.write(reinterpret_cast<const char*>(v.data()), 12);
    const std::uint16_t attr = 0;
    o.write(reinterpret_cast<const char*>(&attr), 2);
  }
}

// Shared vertices (OBJ and PLY index them).
inline void indexed(const std::vector<Tri>& tris, std::vector<std::array<float, 3>>& pts,
                    std::vector<std::array<int, 3>>& faces) {
  std::map<std::array<float, 3>, int> id;
  for (const auto& t : tris) {
    std::array<int, 3> f{};
    for (int k = 0; k < 3; ++k) {
      auto [it, fresh] = id.try_emplace(t[k], static_cast<int>(pts.size()));
      if (fresh) pts.push_back(t[k]);
      f[k] = it->second;
    }
    faces.push_back(f);
  }
}

inline void writeObj(const std::filesystem::path& f, const std::vector<Tri>& tris) {
  std::vector<std::array<float, 3>> pts;
  std::vector<std::array<int, 3>> faces;
  indexed(tris, pts, faces);
  std::FILE* o = std::fopen(f.string().c_str(), "w");
  for (const auto& p : pts) std::fprintf(o, "v %.9g %.9g %.9g\n", p[0], p[1], p[2]);
  for (const auto& t : faces) std::fprintf(o, "f %d %d %d\n", t[0] + 1, t[1] + 1, t[2] + 1);
  std::fclose(o);
}

inline void writePly(const std::filesystem::path& f, const std::vector<Tri>& tris) {
  std::vector<std::array<float, 3>> pts;
  std::vector<std::array<int, 3>> faces;
  indexed(tris, pts, faces);
  std::FILE* o = std::fopen(f.string().c_str(), "w");
  std::fprintf(
      o, "ply\nformat ascii 1.0\nelement vertex %zu\nproperty float x\nproperty float y\nproperty float z\n",
      pts.size());
  std::fprintf(o, "element face %zu\nproperty list uchar int vertex_indices\nend_header\n", faces.size());
  for (const auto& p : pts) std::fprintf(o, "%.9g %.9g %.9g\n", p[0], p[1], p[2]);
  for (const auto& t : faces) std::fprintf(o, "3 %d %d %d\n", t[0], t[1], t[2]);
  std::fclose(o);
}

// A fresh case folder with constant/geometry/ for one test.
inline std::filesystem::path caseFolder(const std::string& name) {
  const auto dir = std::filesystem::temp_directory_path() / ("sphGeometryTest_" + name);
  std::filesystem::remove_all(dir);
  std::filesystem::create_directories(dir / "constant" / "geometry");
  return dir;
}

inline CaseBuildResult buildFrom(const std::string& setup, const std::filesystem::path& caseDir = ".") {
  return buildCase(
      Dictionary::parse(setup, "setupDict"), Dictionary::parse("coefSound 10; hCoef 1.5;", "sphProperties"),
      PhysicalProperties::read(Dictionary::parse("rho0 1000; nu 1e-6; g (0 0 -9.81);", "physicalProperties")),
      caseDir);
}

inline std::vector<Vec3> positions(const ParticleStore& ps, bool fluid) {
  std::vector<Vec3> v;
  for (std::size_t i = 0; i < ps.size(); ++i)
    if ((ps.type[i] == 0) == fluid) v.emplace_back(ps.x[i], ps.y[i], ps.z[i]);
  return v;
}

// Points hashed by cells of size `cellSize`, for neighbour queries.
class Grid {
 public:
  Grid(const std::vector<Vec3>& pts, double cellSize) : pts_(pts), s_(cellSize) {
    for (std::size_t i = 0; i < pts.size(); ++i) cells_[key(pts[i])].push_back(i);
  }
  template <class F>
  void forNear(const Vec3& p, F&& f) const {  // every point within cellSize of p (and some further)
    const long i = c(p.x()), j = c(p.y()), k = c(p.z());
    for (long a = i - 1; a <= i + 1; ++a)
      for (long b = j - 1; b <= j + 1; ++b)
        for (long d = k - 1; d <= k + 1; ++d) {
          auto it = cells_.find(k3(a, b, d));
          if (it != cells_.end())
            for (auto idx : it->second) f(idx, pts_[idx]);
        }
  }

 private:
  long c(double v) const { return static_cast<long>(std::floor(v / s_)); }
  static long long k3(long a, long b, long d) { return (a * 1000003LL + b) * 1000033LL + d; }
  long long key(const Vec3& p) const { return k3(c(p.x()), c(p.y()), c(p.z())); }
  std::vector<Vec3> pts_;
  double s_;
  std::unordered_map<long long, std::vector<std::size_t>> cells_;
};

// Smallest distance between a point of a and a point of b (searched up to `range`).
inline double minDistance(const std::vector<Vec3>& a, const std::vector<Vec3>& b, double range) {
  Grid g(b, range);
  double d = range;
  for (const auto& p : a) g.forNear(p, [&](std::size_t, const Vec3& q) { d = std::min(d, (p - q).norm()); });
  return d;
}

// Wendland C2 (formulas.md (f)), support 2h.
inline double wendland(double r, double h, int dim) {
  const double q = r / h;
  if (q >= 2) return 0;
  const double a = dim == 3 ? 21 / (16 * std::numbers::pi * h * h * h) : 7 / (4 * std::numbers::pi * h * h);
  return a * std::pow(1 - q / 2, 4) * (2 * q + 1);
}

}  // namespace sph::test
