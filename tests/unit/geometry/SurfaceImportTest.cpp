// Issue 4, must show "surfaces": ascii and binary STL of one shape give identical particles,
// flipped normals give the same inside, OBJ/PLY/VTP read as the STL does; an open STL, an
// empty file and a wrong path each give their own error naming the file.
#include <gtest/gtest.h>
#include <vtkCellArray.h>
#include <vtkPoints.h>
#include <vtkPolyData.h>
#include <vtkSmartPointer.h>
#include <vtkXMLPolyDataWriter.h>

#include <fstream>

#include "GeometryTestUtils.hpp"

using namespace sph;
using namespace sph::test;

namespace {

// A tank with water and the surface `file` as a structure (a non-convex ring).
CaseBuildResult ringCase(const std::filesystem::path& dir, const std::string& file,
                         const std::string& extra = "") {
  return buildFrom(
      "dimension 3; dx 0.02; geometry { tank { type box; role wall; min (-0.4 -0.4 0); max (0.4 0.4 0.5); "
      "open (zMax); }"
      " water { type box; role fluid; min (-0.4 -0.4 0); max (0.4 0.4 0.5); level 0.35; }"
      " ring { type surface; role structure; file \"" +
          file + "\"; translate (0 0 0.2); " + extra + " } }",
      dir);
}

// Same particles, in the same order; positions equal within `tol` (0: bitwise).
void expectIdentical(const ParticleStore& a, const ParticleStore& b, double tol = 0) {
  ASSERT_EQ(a.size(), b.size());
  for (std::size_t i = 0; i < a.size(); ++i) {
    ASSERT_NEAR(a.x[i], b.x[i], tol) << i;
    ASSERT_NEAR(a.y[i], b.y[i], tol) << i;
    ASSERT_NEAR(a.z[i], b.z[i], tol) << i;
    ASSERT_EQ(a.type[i], b.type[i]) << i;
  }
}

std::string errorOf(const std::filesystem::path& dir, const std::string& file) {
  try {
    ringCase(dir, file);
  } catch (const FatalIOError& e) {
    EXPECT_EQ(e.key(), "file");
    return e.what();
  }
  return "no error";
}

void writeVtp(const std::filesystem::path& f, const std::vector<Tri>& tris) {
  auto pts = vtkSmartPointer<vtkPoints>::New();
  auto cells = vtkSmartPointer<vtkCellArray>::New();
  for (const auto& t : tris) {
    vtkIdType ids[3];
    for (int k = 0; k < 3; ++k) ids[k] = pts->InsertNextPoint(t[k][0], t[k][1], t[k][2]);
    cells->InsertNextCell(3, ids);
  }
  auto poly = vtkSmartPointer<vtkPolyData>::New();
  poly->SetPoints(pts);
  poly->SetPolys(cells);
  auto w = vtkSmartPointer<vtkXMLPolyDataWriter>::New();
  w->SetFileName(f.string().c_str());
  w->SetInputData(poly);
  w->Write();
}

}  // namespace

TEST(SurfaceImport, AsciiAndBinaryStlGiveIdenticalParticles) {
  const auto dir = caseFolder("asciiBinary");
  const auto ring = torus(0.2, 0.08, 96, 48);
  writeStlAscii(dir / "constant/geometry/ascii.stl", ring);
  writeStlBinary(dir / "constant/geometry/binary.stl", ring);
  auto a = ringCase(dir, "ascii.stl"), b = ringCase(dir, "binary.stl");
  EXPECT_GT(a.particles.count(ParticleType::structure), 1000u);
  expectIdentical(a.particles, b.particles);
}

TEST(SurfaceImport, FlippedAndMixedNormalsGiveTheSameInside) {
  const auto dir = caseFolder("flipped");
  auto ring = torus(0.2, 0.08, 96, 48);
  writeStlBinary(dir / "constant/geometry/ring.stl", ring);
  writeStlBinary(dir / "constant/geometry/flipped.stl", flipped(ring));
  for (std::size_t i = 0; i < ring.size(); i += 3)
    std::swap(ring[i][1], ring[i][2]);  // a third turned inward
  writeStlBinary(dir / "constant/geometry/mixed.stl", ring);
  // The same particles; the boundary layers' positions agree to round-off (the nearest-point
  // arithmetic sees the corners in another order).
  auto a = ringCase(dir, "ring.stl");
  expectIdentical(a.particles, ringCase(dir, "flipped.stl").particles, 1e-12);
  expectIdentical(a.particles, ringCase(dir, "mixed.stl").particles, 1e-12);
}

TEST(SurfaceImport, ObjPlyAndVtpReadAsTheStl) {
  const auto dir = caseFolder("formats");
  const auto ring = torus(0.2, 0.08, 64, 32);
  writeStlBinary(dir / "constant/geometry/ring.stl", ring);
  writeObj(dir / "constant/geometry/ring.obj", ring);
  writePly(dir / "constant/geometry/ring.ply", ring);
  writeVtp(dir / "constant/geometry/ring.vtp", ring);
  auto stl = ringCase(dir, "ring.stl");
  for (const char* f : {"ring.obj", "ring.ply", "ring.vtp"}) {
    SCOPED_TRACE(f);
    expectIdentical(stl.particles, ringCase(dir, f).particles);
  }
}

TEST(SurfaceImport, ScaleRotateTranslate) {
  // A unit cube scaled to 0.2, turned 45° about z and moved: the fluid inside is a square
  // prism of side 0.2 standing on a diagonal; its volume stays 0.008 (within 1 % at dx = 0.005).
  const auto dir = caseFolder("transform");
  writeStlAscii(dir / "constant/geometry/cube.stl", cube({0, 0, 0}, {1, 1, 1}));
  auto r = buildFrom(
      "dimension 3; dx 0.005; geometry { c { type surface; role fluid; file \"cube.stl\"; scale 0.2; rotate "
      "(0 0 45);"
      " translate (0.5 0.5 0); } }",
      dir);
  const auto pts = positions(r.particles, true);
  EXPECT_NEAR(pts.size() * 0.005 * 0.005 * 0.005 / 0.008, 1.0, 0.01);
  Vec3 lo = Vec3::Constant(1e9), hi = -lo;
  for (const auto& p : pts) lo = lo.cwiseMin(p), hi = hi.cwiseMax(p);
  const double half = 0.2 * std::sqrt(0.5);  // the rotated square's half-diagonal
  EXPECT_NEAR(lo.x(), 0.5 - half, 0.01);     // the lattice reaches a 90° corner within dx·√2
  EXPECT_NEAR(hi.x(), 0.5 + half, 0.01);
  EXPECT_NEAR(hi.y(), 0.5 + 2 * half, 0.01);
  EXPECT_NEAR(hi.z(), 0.2, 0.005);
}

TEST(SurfaceImport, OpenEmptyMissingAndDegenerateSurfacesAreRefusedWithTheirOwnError) {
  const auto dir = caseFolder("errors");
  auto ring = torus(0.2, 0.08, 32, 16);
  writeStlBinary(dir / "constant/geometry/ring.stl", ring);
  auto open = ring;
  open.pop_back();  // one facet missing: a hole with 3 open edges
  writeStlAscii(dir / "constant/geometry/open.stl", open);
  std::ofstream(dir / "constant/geometry/empty.stl").close();
  auto degenerate = ring;
  degenerate.push_back({ring[0][0], ring[0][1], ring[0][1]});  // a facet with two equal corners...
  degenerate.push_back({ring[0][0],
                        ring[0][1],
                        {(ring[0][0][0] + ring[0][1][0]) / 2, (ring[0][0][1] + ring[0][1][1]) / 2,
                         (ring[0][0][2] + ring[0][1][2]) / 2}});  // ...and a flat one
  writeStlAscii(dir / "constant/geometry/degenerate.stl", degenerate);
  std::ofstream(dir / "constant/geometry/garbage.stl") << "this is not an STL file\n";

  const std::string openMsg = errorOf(dir, "open.stl");
  EXPECT_NE(openMsg.find("open.stl"), std::string::npos) << openMsg;
  EXPECT_NE(openMsg.find("is not closed (not watertight): 3 open (boundary) edges"), std::string::npos)
      << openMsg;
  EXPECT_NE(openMsg.find("setupDict:1"), std::string::npos) << openMsg;

  const std::string emptyMsg = errorOf(dir, "empty.stl");
  EXPECT_NE(emptyMsg.find("empty.stl' is empty (0 bytes)"), std::string::npos) << emptyMsg;

  const std::string missingMsg = errorOf(dir, "nothere.stl");
  EXPECT_NE(missingMsg.find((dir / "constant/geometry/nothere.stl").string() + "' does not exist"),
            std::string::npos)
      << missingMsg;

  const std::string degMsg = errorOf(dir, "degenerate.stl");
  EXPECT_NE(degMsg.find("degenerate (zero-area) triangles"), std::string::npos) << degMsg;

  const std::string garbageMsg = errorOf(dir, "garbage.stl");
  EXPECT_NE(garbageMsg.find("garbage.stl' holds no triangles"), std::string::npos) << garbageMsg;

  const std::string formatMsg = errorOf(dir, "ring.step");
  EXPECT_NE(formatMsg.find("does not exist"), std::string::npos) << formatMsg;
  std::ofstream(dir / "constant/geometry/ring.step") << "x";
  EXPECT_NE(errorOf(dir, "ring.step").find("unknown surface format '.step'; valid: .stl .obj .ply .vtp"),
            std::string::npos);
}

TEST(SurfaceImport, NonManifoldSurfaceIsRefused) {
  // Two cubes sharing one edge: that edge belongs to four triangles.
  const auto dir = caseFolder("nonManifold");
  auto a = cube({0, 0, 0}, {0.1f, 0.1f, 0.1f}), b = cube({0.1f, 0.1f, 0}, {0.2f, 0.2f, 0.1f});
  a.insert(a.end(), b.begin(), b.end());
  writeStlAscii(dir / "constant/geometry/twoCubes.stl", a);
  const std::string msg = errorOf(dir, "twoCubes.stl");
  EXPECT_NE(msg.find("is non-manifold: 1 edges shared by more than two triangles"), std::string::npos) << msg;
}

TEST(SurfaceImport, SelfIntersectingSurfaceIsRefused) {
  // Two interpenetrating cubes in one file: each closed, together crossing along 8 edges.
  const auto dir = caseFolder("selfIntersecting");
  auto a = cube({0, 0, 0}, {0.1f, 0.1f, 0.1f}), b = cube({0.043f, 0.061f, 0.037f}, {0.143f, 0.161f, 0.137f});
  a.insert(a.end(), b.begin(), b.end());
  writeStlBinary(dir / "constant/geometry/twoCubes.stl", a);
  const std::string msg = errorOf(dir, "twoCubes.stl");
  EXPECT_NE(msg.find("twoCubes.stl' is self-intersecting:"), std::string::npos) << msg;
  EXPECT_NE(msg.find("pairs of triangles cross"), std::string::npos) << msg;
}
