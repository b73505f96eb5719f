#include "io/VtkWriter.hpp"

#include <unistd.h>
#include <vtkAOSDataArrayTemplate.h>
#include <vtkCellArray.h>
#include <vtkDoubleArray.h>
#include <vtkFieldData.h>
#include <vtkIdTypeArray.h>
#include <vtkNew.h>
#include <vtkPointData.h>
#include <vtkPoints.h>
#include <vtkPolyData.h>
#include <vtkTypeUInt16Array.h>
#include <vtkTypeUInt64Array.h>
#include <vtkTypeUInt8Array.h>
#include <vtkXMLPolyDataWriter.h>

#include <cerrno>
#include <charconv>
#include <cstdio>
#include <cstring>
#include <fstream>
#include <set>
#include <sstream>

#include "core/Error.hpp"
#include "io/TimeFolderWriter.hpp"
#include "io/XmlText.hpp"

namespace sph {

namespace {

namespace fs = std::filesystem;

// A one-component point array holding a copy of v.
template <class Array, class T>
void addScalar(vtkPointData* pd, const char* name, const std::vector<T>& v) {
  vtkNew<Array> a;
  a->SetName(name);
  a->SetNumberOfComponents(1);
  a->SetNumberOfTuples(static_cast<vtkIdType>(v.size()));
  if (!v.empty()) std::memcpy(a->GetPointer(0), v.data(), v.size() * sizeof(T));
  pd->AddArray(a);
}

}  // namespace

void writeVtp(const fs::path& file, const ParticleStore& ps) {
  static const std::set<std::string> standard{"velocity", "density", "pressure", "mass",
                                              "id",       "type",    "group"};
  for (const auto& [name, v] : ps.fields())
    if (standard.count(name) || name.empty())
      throw FatalError("Cannot write '" + file.string() + "': optional field name '" + name +
                       "' is empty or repeats a standard field");
  const auto n = static_cast<vtkIdType>(ps.size());

  vtkNew<vtkDoubleArray> xyz;
  xyz->SetNumberOfComponents(3);
  xyz->SetNumberOfTuples(n);
  for (vtkIdType i = 0; i < n; ++i) {
    double* t = xyz->GetPointer(3 * i);
    t[0] = ps.x[i];
    t[1] = ps.y[i];
    t[2] = ps.z[i];
  }
  vtkNew<vtkPoints> points;
  points->SetData(xyz);

  // One vertex cell per particle, so that ParaView shows every point.
  vtkNew<vtkIdTypeArray> offsets, connectivity;
  offsets->SetNumberOfTuples(n + 1);
  connectivity->SetNumberOfTuples(n);
  for (vtkIdType i = 0; i <= n; ++i) offsets->SetValue(i, i);
  for (vtkIdType i = 0; i < n; ++i) connectivity->SetValue(i, i);
  vtkNew<vtkCellArray> verts;
  verts->SetData(offsets, connectivity);

  vtkNew<vtkPolyData> poly;
  poly->SetPoints(points);
  poly->SetVerts(verts);

  vtkPointData* pd = poly->GetPointData();
  using RealArray = vtkAOSDataArrayTemplate<real>;
  {
    vtkNew<RealArray> vel;
    vel->SetName("velocity");
    vel->SetNumberOfComponents(3);
    vel->SetNumberOfTuples(n);
    for (vtkIdType i = 0; i < n; ++i) {
      real* t = vel->GetPointer(3 * i);
      t[0] = ps.vx[i];
      t[1] = ps.vy[i];
      t[2] = ps.vz[i];
    }
    pd->AddArray(vel);
    pd->SetActiveVectors("velocity");
  }
  addScalar<RealArray>(pd, "density", ps.rho);
  addScalar<RealArray>(pd, "pressure", ps.p);
  addScalar<RealArray>(pd, "mass", ps.mass);
  addScalar<vtkTypeUInt64Array>(pd, "id", ps.id);
  addScalar<vtkTypeUInt8Array>(pd, "type", ps.type);
  addScalar<vtkTypeUInt16Array>(pd, "group", ps.group);
  for (const auto& [name, v] : ps.fields()) addScalar<RealArray>(pd, name.c_str(), v);

  // ParaView reads the time of a single file from the field data array TimeValue.
  vtkNew<vtkDoubleArray> timeValue;
  timeValue->SetName("TimeValue");
  timeValue->InsertNextValue(ps.time);
  poly->GetFieldData()->AddArray(timeValue);

  const fs::path parent = file.has_parent_path() ? file.parent_path() : fs::path(".");
  fs::create_directories(parent);
  const fs::path tmp = parent / (".tmp." + file.filename().string() + "." + std::to_string(::getpid()));
  vtkNew<vtkXMLPolyDataWriter> writer;
  writer->SetFileName(tmp.c_str());
  writer->SetInputData(poly);
  writer->SetDataModeToAppended();
  writer->EncodeAppendedDataOff();  // raw binary
  writer->SetCompressorTypeToNone();
  writer->SetHeaderTypeToUInt64();
  if (writer->Write() != 1 || writer->GetErrorCode() != 0) {
    std::error_code ec;
    fs::remove(tmp, ec);
    throw FatalError("Cannot write VTK file '" + file.string() + "'");
  }
  if (std::rename(tmp.c_str(), file.c_str()) != 0)
    throw FatalError("Cannot rename '" + tmp.string() + "' to '" + file.string() +
                     "': " + std::strerror(errno));
}

void writePvd(const fs::path& file, const std::vector<std::pair<double, std::string>>& series) {
  std::ostringstream os;
  os << "<?xml version=\"1.0\"?>\n"
     << "<VTKFile type=\"Collection\" version=\"1.0\" byte_order=\"LittleEndian\" header_type=\"UInt64\">\n"
     << "  <Collection>\n";
  for (const auto& [t, f] : series)
    os << "    <DataSet timestep=\"" << numberText(t) << "\" group=\"\" part=\"0\" file=\"" << xmlEscape(f)
       << "\"/>\n";
  os << "  </Collection>\n"
     << "</VTKFile>\n";
  writeFileAtomic(file, os.str());
}

std::vector<std::pair<double, std::string>> readPvd(const fs::path& file) {
  std::ifstream in(file);
  if (!in) throw FatalError("Cannot open ParaView collection '" + file.string() + "'");
  std::stringstream ss;
  ss << in.rdbuf();
  const std::string text = ss.str();
  const auto attribute = [&](const std::string& tag, const std::string& key, std::string& value) {
    const std::string k = " " + key + "=\"";
    const auto b = tag.find(k);
    if (b == std::string::npos) return false;
    const auto e = tag.find('"', b + k.size());
    if (e == std::string::npos) return false;
    value = tag.substr(b + k.size(), e - b - k.size());
    return true;
  };
  const auto unescape = [](std::string s) {
    const std::pair<const char*, char> table[] = {
        {"&lt;", '<'}, {"&gt;", '>'}, {"&quot;", '"'}, {"&apos;", '\''}, {"&amp;", '&'}};
    for (const auto& [from, to] : table)
      for (auto pos = s.find(from); pos != std::string::npos; pos = s.find(from, pos + 1))
        s.replace(pos, std::strlen(from), 1, to);
    return s;
  };
  std::vector<std::pair<double, std::string>> out;
  for (auto pos = text.find("<DataSet"); pos != std::string::npos; pos = text.find("<DataSet", pos + 1)) {
    const auto end = text.find('>', pos);
    if (end == std::string::npos) break;
    const std::string tag = text.substr(pos, end - pos);
    std::string t, f;
    if (!attribute(tag, "timestep", t) || !attribute(tag, "file", f))
      throw FatalError("ParaView collection '" + file.string() + "': a DataSet without timestep or file");
    double value = 0;
    const auto r = std::from_chars(t.data(), t.data() + t.size(), value);
    if (r.ec != std::errc() || r.ptr != t.data() + t.size())
      throw FatalError("ParaView collection '" + file.string() + "': timestep '" + t + "' is not a number");
    out.emplace_back(value, unescape(f));
  }
  return out;
}

}  // namespace sph
