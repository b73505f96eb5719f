#pragma once
// Access to a case directory (DESIGN §2): its dictionaries, time folders and processor folders.
#include <filesystem>
#include <string>
#include <vector>

namespace sph {

struct TimeEntry {
  double value;
  std::string name;  // folder name as written
};

class CaseDirectory {
 public:
  explicit CaseDirectory(std::filesystem::path root);
  const std::filesystem::path& root() const { return root_; }
  std::filesystem::path system(const std::string& file) const { return root_ / "system" / file; }
  std::filesystem::path constant(const std::string& file) const { return root_ / "constant" / file; }
  std::string caseName() const;  // last component of the absolute root

  // Time folders that hold a particles.h5, sorted by value (temporary folders ignored).
  std::vector<TimeEntry> times() const;
  // Selection by OpenFOAM's -time syntax ("0.5", "0:1", ":0.2,1.5", "1:") or the latest only.
  std::vector<TimeEntry> selectTimes(const std::string& ranges) const;
  std::vector<TimeEntry> latestTime() const;  // empty if none
  std::filesystem::path timePath(const std::string& name) const { return root_ / name; }

  // processor0, processor1, ... (sorted by number).
  std::vector<std::filesystem::path> processorDirs() const;

 private:
  std::filesystem::path root_;
};

}  // namespace sph
