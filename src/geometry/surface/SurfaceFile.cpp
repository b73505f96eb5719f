#include "geometry/surface/SurfaceFile.hpp"

#include <vtkCallbackCommand.h>
#include <vtkCellArray.h>
#include <vtkCleanPolyData.h>
#include <vtkCommand.h>
#include <vtkFeatureEdges.h>
#include <vtkMath.h>
#include <vtkOBJReader.h>
#include <vtkPLYReader.h>
#include <vtkSTLReader.h>
#include <vtkTriangle.h>
#include <vtkTriangleFilter.h>
#include <vtkXMLPolyDataReader.h>

#include <algorithm>
#include <string>

#include "core/Error.hpp"
#include "geometry/surface/SelfIntersection.hpp"

namespace sph {

namespace {

// Collects the messages of VTK's error and warning events instead of printing them.
struct VtkMessages {
  std::string text;
  static void record(vtkObject*, unsigned long, void* self, void* callData) {
    auto& t = static_cast<VtkMessages*>(self)->text;
    if (callData && t.empty()) t = static_cast<const char*>(callData);
  }
};

template <class Reader>
vtkSmartPointer<vtkPolyData> readWith(const std::filesystem::path& file, VtkMessages& msgs) {
  auto reader = vtkSmartPointer<Reader>::New();
  auto cb = vtkSmartPointer<vtkCallbackCommand>::New();
  cb->SetCallback(&VtkMessages::record);
  cb->SetClientData(&msgs);
  reader->AddObserver(vtkCommand::ErrorEvent, cb);
  reader->AddObserver(vtkCommand::WarningEvent, cb);
  reader->SetFileName(file.string().c_str());
  // The pipeline's own complaint about a failed read goes to the log otherwise.
  const int display = vtkObject::GetGlobalWarningDisplay();
  vtkObject::GlobalWarningDisplayOff();
  reader->Update();
  vtkObject::SetGlobalWarningDisplay(display);
  vtkSmartPointer<vtkPolyData> out = reader->GetOutput();
  return out;
}

// Edges of one kind (boundary or non-manifold) of a triangulated surface.
vtkIdType countEdges(vtkPolyData* surface, bool boundary) {
  auto fe = vtkSmartPointer<vtkFeatureEdges>::New();
  fe->SetInputData(surface);
  fe->FeatureEdgesOff();
  fe->ManifoldEdgesOff();
  fe->BoundaryEdgesOff();
  fe->NonManifoldEdgesOff();
  if (boundary)
    fe->BoundaryEdgesOn();
  else
    fe->NonManifoldEdgesOn();
  fe->Update();
  return fe->GetOutput()->GetNumberOfLines();
}

}  // namespace

vtkSmartPointer<vtkPolyData> readClosedSurface(const std::filesystem::path& file) {
  const std::string name = "surface file '" + file.string() + "'";
  std::error_code ec;
  if (!std::filesystem::exists(file, ec)) throw FatalError(name + " does not exist");
  if (std::filesystem::is_directory(file, ec)) throw FatalError(name + " is a directory, not a surface file");
  if (std::filesystem::file_size(file, ec) == 0) throw FatalError(name + " is empty (0 bytes)");
  std::string ext = file.extension().string();
  std::transform(ext.begin(), ext.end(), ext.begin(), [](unsigned char c) { return std::tolower(c); });
  VtkMessages msgs;
  vtkSmartPointer<vtkPolyData> raw;
  if (ext == ".stl")
    raw = readWith<vtkSTLReader>(file, msgs);
  else if (ext == ".obj")
    raw = readWith<vtkOBJReader>(file, msgs);
  else if (ext == ".ply")
    raw = readWith<vtkPLYReader>(file, msgs);
  else if (ext == ".vtp")
    raw = readWith<vtkXMLPolyDataReader>(file, msgs);
  else
    throw FatalError(name + ": unknown surface format '" + ext + "'; valid: .stl .obj .ply .vtp");
  if (!raw || raw->GetNumberOfPolys() + raw->GetNumberOfStrips() == 0)
    throw FatalError(name + " holds no triangles" + (msgs.text.empty() ? "" : " (VTK: " + msgs.text + ")"));

  // Triangles only, coincident points merged (exactly: tolerance 0), collapsed cells dropped.
  auto tri = vtkSmartPointer<vtkTriangleFilter>::New();
  tri->SetInputData(raw);
  tri->PassLinesOff();
  tri->PassVertsOff();
  tri->Update();
  auto clean = vtkSmartPointer<vtkCleanPolyData>::New();
  clean->SetInputConnection(tri->GetOutputPort());
  clean->PointMergingOn();
  clean->SetTolerance(0.0);
  clean->ConvertPolysToLinesOff();
  clean->ConvertLinesToPointsOff();
  clean->ConvertStripsToPolysOff();
  clean->Update();
  vtkSmartPointer<vtkPolyData> surface = clean->GetOutput();

  // Degenerate: collapsed by the merge, or a sliver whose height is below 2e-6 of its
  // longest edge (area <= 1e-6 edge²).
  const vtkIdType nIn = tri->GetOutput()->GetNumberOfPolys(), nOut = surface->GetNumberOfPolys();
  vtkIdType zeroArea = nIn - nOut;
  for (vtkIdType c = 0; c < nOut; ++c) {
    double p[3][3];
    vtkIdType npts;
    const vtkIdType* ids;
    surface->GetCellPoints(c, npts, ids);
    for (int k = 0; k < 3; ++k) surface->GetPoint(ids[k], p[k]);
    double e2 = 0;
    for (int k = 0; k < 3; ++k) e2 = std::max(e2, vtkMath::Distance2BetweenPoints(p[k], p[(k + 1) % 3]));
    if (vtkTriangle::TriangleArea(p[0], p[1], p[2]) <= 1e-6 * e2) ++zeroArea;
  }
  if (zeroArea > 0)
    throw FatalError(name + " has " + std::to_string(zeroArea) +
                     " degenerate (zero-area) triangles; repair the surface (e.g. in ParaView or MeshLab)");
  if (const vtkIdType open = countEdges(surface, true); open > 0)
    throw FatalError(name + " is not closed (not watertight): " + std::to_string(open) +
                     " open (boundary) edges; an inside cannot be defined");
  if (const vtkIdType nm = countEdges(surface, false); nm > 0)
    throw FatalError(name + " is non-manifold: " + std::to_string(nm) +
                     " edges shared by more than two triangles");
  if (const CrossingPair x = findCrossingTriangles(surface); x.count > 0)
    throw FatalError(name + " is self-intersecting: " + (x.count >= 100 ? "at least " : "") +
                     std::to_string(x.count) + " pairs of triangles cross (the first: triangles " +
                     std::to_string(x.first) + " and " + std::to_string(x.second) + ")");
  return surface;
}

}  // namespace sph
