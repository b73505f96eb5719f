#pragma once
// Text files in OpenFOAM's probes layout (DESIGN §3): one header line per location,
// `# Probe N (x y z)`, a last header line naming the columns, `#  Time  0  1 ...`, then one
// row per sample, `Time value value ...` (vectors as `(x y z)`). Each row is flushed, so a
// killed run keeps what it sampled. Shared by probes and surfaceElevation.
#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include "core/Types.hpp"

namespace sph {

class ProbeFile {
 public:
  static constexpr int width = 14;  // column width, as OpenFOAM's (precision + 6)

  // Opens `file` (truncating) and writes the header; `label` is "Probe" or "Gauge";
  // `coords` the number of coordinates printed per location (3: (x y z), 2: (x y)).
  ProbeFile(const std::filesystem::path& file, const std::string& label, const std::vector<Vec3>& locations,
            int coords = 3);

  void beginRow(double time);
  void value(double v);
  void value(const Vec3& v);  // written as (x y z)
  void endRow();              // newline and flush
  void flush() { os_.flush(); }
  const std::filesystem::path& path() const { return path_; }

 private:
  std::filesystem::path path_;
  std::ofstream os_;
};

}  // namespace sph
