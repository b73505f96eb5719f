#include <gtest/gtest.h>
#include <vtkCellArray.h>
#include <vtkDataArray.h>
#include <vtkFieldData.h>
#include <vtkNew.h>
#include <vtkPointData.h>
#include <vtkPoints.h>
#include <vtkPolyData.h>
#include <vtkType.h>
#include <vtkXMLPolyDataReader.h>

#include <cstring>

#include "IoTestSupport.hpp"
#include "core/Error.hpp"
#include "io/VtkWriter.hpp"

using namespace sph;
using namespace sph::test;
namespace fs = std::filesystem;

namespace {

// The bytes of a read array, checked for its VTK type and component count.
template <class T>
std::vector<T> arrayValues(vtkPolyData* poly, const char* name, int vtkType, int components = 1) {
  vtkDataArray* a = poly->GetPointData()->GetArray(name);
  EXPECT_NE(a, nullptr) << name;
  if (!a) return {};
  EXPECT_EQ(a->GetDataType(), vtkType) << name;
  EXPECT_EQ(a->GetNumberOfComponents(), components) << name;
  if (a->GetDataType() != vtkType || a->GetNumberOfComponents() != components) return {};
  std::vector<T> v(static_cast<std::size_t>(a->GetNumberOfTuples()) * components);
  if (!v.empty()) std::memcpy(v.data(), a->GetVoidPointer(0), v.size() * sizeof(T));
  return v;
}

template <class T>
std::vector<T> interleave(const std::vector<T>& a, const std::vector<T>& b, const std::vector<T>& c) {
  std::vector<T> out;
  for (std::size_t i = 0; i < a.size(); ++i) out.insert(out.end(), {a[i], b[i], c[i]});
  return out;
}

constexpr int realVtkType = sizeof(real) == 8 ? VTK_DOUBLE : VTK_FLOAT;

}  // namespace

TEST(VtkWriter, VtpRoundTrip) {
  TempDir tmp;
  const ParticleStore ps = randomStore(300, 3);
  const fs::path f = tmp / "out" / "case_7.vtp";
  writeVtp(f, ps);
  const std::string text = readText(f);
  EXPECT_NE(text.find("type=\"PolyData\""), std::string::npos);
  EXPECT_NE(text.find("<AppendedData encoding=\"raw\">"), std::string::npos);

  vtkNew<vtkXMLPolyDataReader> reader;
  reader->SetFileName(f.c_str());
  reader->Update();
  vtkPolyData* poly = reader->GetOutput();
  ASSERT_EQ(poly->GetNumberOfPoints(), 300);
  EXPECT_EQ(poly->GetNumberOfVerts(), 300);
  EXPECT_EQ(poly->GetVerts()->GetNumberOfConnectivityIds(), 300);
  EXPECT_EQ(poly->GetPoints()->GetDataType(), VTK_DOUBLE);
  std::vector<double> xyz(900);
  std::memcpy(xyz.data(), poly->GetPoints()->GetVoidPointer(0), 900 * sizeof(double));
  EXPECT_TRUE(sameBits(xyz, interleave(ps.x, ps.y, ps.z), "points"));

  EXPECT_TRUE(sameBits(arrayValues<real>(poly, "velocity", realVtkType, 3), interleave(ps.vx, ps.vy, ps.vz),
                       "velocity"));
  EXPECT_TRUE(sameBits(arrayValues<real>(poly, "density", realVtkType), ps.rho, "density"));
  EXPECT_TRUE(sameBits(arrayValues<real>(poly, "pressure", realVtkType), ps.p, "pressure"));
  EXPECT_TRUE(sameBits(arrayValues<real>(poly, "mass", realVtkType), ps.mass, "mass"));
  EXPECT_TRUE(sameBits(arrayValues<std::uint64_t>(poly, "id", VTK_TYPE_UINT64), ps.id, "id"));
  EXPECT_TRUE(sameBits(arrayValues<std::uint8_t>(poly, "type", VTK_TYPE_UINT8), ps.type, "type"));
  EXPECT_TRUE(sameBits(arrayValues<std::uint16_t>(poly, "group", VTK_TYPE_UINT16), ps.group, "group"));
  EXPECT_TRUE(sameBits(arrayValues<real>(poly, "nut", realVtkType), ps.field("nut"), "nut"));
  EXPECT_TRUE(
      sameBits(arrayValues<real>(poly, "vorticity", realVtkType), ps.field("vorticity"), "vorticity"));
  EXPECT_EQ(poly->GetPointData()->GetNumberOfArrays(), 9);
  vtkDataArray* t = poly->GetFieldData()->GetArray("TimeValue");
  ASSERT_NE(t, nullptr);
  EXPECT_EQ(t->GetTuple1(0), ps.time);
  EXPECT_FALSE(fs::exists(tmp / "out" / (".tmp.case_7.vtp." + std::to_string(::getpid()))));
}

TEST(VtkWriter, EmptyStore) {
  TempDir tmp;
  ParticleStore ps;
  writeVtp(tmp / "e.vtp", ps);
  vtkNew<vtkXMLPolyDataReader> reader;
  reader->SetFileName((tmp / "e.vtp").c_str());
  reader->Update();
  EXPECT_EQ(reader->GetOutput()->GetNumberOfPoints(), 0);
}

TEST(VtkWriter, PvdSeries) {
  TempDir tmp;
  const std::vector<std::pair<double, std::string>> series{
      {0, "a_0.vtp"}, {0.1 + 0.2, "a_1.vtp"}, {2.5, "a&b.vtp"}};
  writePvd(tmp / "a.pvd", series);
  const std::string text = readText(tmp / "a.pvd");
  EXPECT_NE(text.find("<VTKFile type=\"Collection\""), std::string::npos);
  EXPECT_NE(text.find("<DataSet timestep=\"0.30000000000000004\" group=\"\" part=\"0\" file=\"a_1.vtp\"/>"),
            std::string::npos);
  EXPECT_NE(text.find("file=\"a&amp;b.vtp\""), std::string::npos);
  EXPECT_EQ(readPvd(tmp / "a.pvd"), series);
  EXPECT_THROW(readPvd(tmp / "none.pvd"), FatalError);
}
