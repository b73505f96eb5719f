#pragma once
// A temporary folder per test (removed afterwards) for writing dictionary files.
#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <string>

namespace sph::test {

class TempCase {
 public:
  TempCase() {
    const auto* info = ::testing::UnitTest::GetInstance()->current_test_info();
    dir_ = std::filesystem::temp_directory_path() / ("sphbasin-" + std::string(info->test_suite_name()) +
                                                     "-" + info->name() + "-" + std::to_string(::getpid()));
    std::filesystem::remove_all(dir_);
    std::filesystem::create_directories(dir_);
  }
  ~TempCase() {
    std::error_code ec;
    std::filesystem::remove_all(dir_, ec);
  }
  TempCase(const TempCase&) = delete;
  TempCase& operator=(const TempCase&) = delete;

  const std::filesystem::path& dir() const { return dir_; }
  // Writes `text` to dir()/rel (creating folders) and returns the full path.
  std::filesystem::path write(const std::string& rel, const std::string& text) const {
    const std::filesystem::path p = dir_ / rel;
    std::filesystem::create_directories(p.parent_path());
    std::ofstream(p) << text;
    return p;
  }

 private:
  std::filesystem::path dir_;
};

inline const char* foamHeader =
    "FoamFile\n{\n    version 2.0;\n    format ascii;\n    class dictionary;\n    object test;\n}\n";

}  // namespace sph::test
