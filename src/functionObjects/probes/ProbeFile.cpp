#include "functionObjects/probes/ProbeFile.hpp"

#include <iomanip>

#include "core/Error.hpp"

namespace sph {

namespace {
constexpr int timePrecision = 10;  // sample times are not rounded to writeInterval
constexpr int valuePrecision = 8;
}  // namespace

ProbeFile::ProbeFile(const std::filesystem::path& file, const std::string& label,
                     const std::vector<Vec3>& locations, int coords)
    : path_(file), os_(file) {
  if (!os_) throw FatalError("Cannot open '" + file.string() + "' for writing");
  os_ << std::setprecision(valuePrecision);
  for (std::size_t i = 0; i < locations.size(); ++i) {
    os_ << "# " << label << ' ' << i << " (";
    for (int c = 0; c < coords; ++c) os_ << (c ? " " : "") << locations[i][c];
    os_ << ")\n";
  }
  os_ << '#' << std::setw(width - 1) << "Time";
  for (std::size_t i = 0; i < locations.size(); ++i) os_ << ' ' << std::setw(width) << i;
  os_ << std::endl;
}

void ProbeFile::beginRow(double time) {
  os_ << std::setw(width) << std::setprecision(timePrecision) << time << std::setprecision(valuePrecision);
}

void ProbeFile::value(double v) { os_ << ' ' << std::setw(width) << v; }

void ProbeFile::value(const Vec3& v) { os_ << " (" << v.x() << ' ' << v.y() << ' ' << v.z() << ')'; }

void ProbeFile::endRow() { os_ << std::endl; }

}  // namespace sph
