// particlesToVTK end to end: the built program run on a small case.
#include <gtest/gtest.h>
#include <sys/wait.h>
#include <vtkNew.h>
#include <vtkPolyData.h>
#include <vtkXMLPolyDataReader.h>

#include <cstdlib>

#include "IoTestSupport.hpp"
#include "io/TimeFolderWriter.hpp"
#include "io/VtkWriter.hpp"

using namespace sph;
using namespace sph::test;
namespace fs = std::filesystem;

namespace {

const std::string program = SPH_BINARY_DIR "/bin/particlesToVTK";

// Runs the program with the arguments; returns its exit status, output in `log`.
int run(const std::string& args, const fs::path& logFile, std::string* log = nullptr) {
  const std::string cmd = "'" + program + "' " + args + " > '" + logFile.string() + "' 2>&1";
  const int status = std::system(cmd.c_str());
  if (log) *log = readText(logFile);
  return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
}

vtkIdType pointsIn(const fs::path& vtp) {
  vtkNew<vtkXMLPolyDataReader> reader;
  reader->SetFileName(vtp.c_str());
  reader->Update();
  return reader->GetOutput()->GetNumberOfPoints();
}

using Series = std::vector<std::pair<double, std::string>>;

class ParticlesToVtk : public ::testing::Test {
 protected:
  void SetUp() override {
    ASSERT_TRUE(fs::exists(program)) << program << " is not built";
    root = tmp / "wave tank";  // a space in the name, on purpose
    ParticleStore a = randomStore(10, 1), b = randomStore(12, 2);
    a.timeIndex = 0;
    a.time = 0;
    b.timeIndex = 25;
    b.time = 0.05;
    writeTimeFolder(root / "0", a);
    writeTimeFolder(root / "0.05", b);
    touch(root / ".tmp.0.1.99999" / "particles.h5");
  }
  std::string caseArg() const { return "-case '" + root.string() + "'"; }
  TempDir tmp;
  fs::path root;
};

}  // namespace

TEST_F(ParticlesToVtk, AllTimes) {
  std::string log;
  ASSERT_EQ(run(caseArg(), tmp / "log", &log), 0) << log;
  EXPECT_EQ(readPvd(root / "VTK" / "wave tank.pvd"),
            (Series{{0, "wave tank_0.vtp"}, {0.05, "wave tank_25.vtp"}}));
  EXPECT_EQ(pointsIn(root / "VTK" / "wave tank_0.vtp"), 10);
  EXPECT_EQ(pointsIn(root / "VTK" / "wave tank_25.vtp"), 12);
  EXPECT_NE(log.find("wave tank_25.vtp"), std::string::npos) << log;
  EXPECT_NE(log.find("wave tank.pvd"), std::string::npos) << log;
}

TEST_F(ParticlesToVtk, LatestTimeThenOneMore) {
  std::string log;
  ASSERT_EQ(run(caseArg() + " -latestTime", tmp / "log", &log), 0) << log;
  EXPECT_FALSE(fs::exists(root / "VTK" / "wave tank_0.vtp"));
  EXPECT_EQ(pointsIn(root / "VTK" / "wave tank_25.vtp"), 12);
  EXPECT_EQ(readPvd(root / "VTK" / "wave tank.pvd"), (Series{{0.05, "wave tank_25.vtp"}}));
  // The series lists every .vtp present, not only those written this time.
  ASSERT_EQ(run(caseArg() + " -time 0", tmp / "log", &log), 0) << log;
  EXPECT_EQ(readPvd(root / "VTK" / "wave tank.pvd"),
            (Series{{0, "wave tank_0.vtp"}, {0.05, "wave tank_25.vtp"}}));
}

TEST_F(ParticlesToVtk, RepeatedTimeIndexUsesRunningNumber) {
  ParticleStore c = randomStore(4, 3);
  c.timeIndex = 25;  // the same as 0.05
  writeTimeFolder(root / "0.1", c);
  std::string log;
  ASSERT_EQ(run(caseArg() + " -time '0.05:'", tmp / "log", &log), 0) << log;
  EXPECT_EQ(readPvd(root / "VTK" / "wave tank.pvd"),
            (Series{{0.05, "wave tank_1.vtp"}, {0.1, "wave tank_2.vtp"}}));
  EXPECT_EQ(pointsIn(root / "VTK" / "wave tank_2.vtp"), 4);
}

TEST_F(ParticlesToVtk, Failures) {
  std::string log;
  fs::create_directories(tmp / "empty" / "system");
  EXPECT_NE(run("-case '" + (tmp / "empty").string() + "'", tmp / "log", &log), 0);
  EXPECT_NE(log.find("no time folders"), std::string::npos) << log;
  EXPECT_FALSE(fs::exists(tmp / "empty" / "VTK" / "empty.pvd"));
  EXPECT_NE(run(caseArg() + " -time 0.3", tmp / "log", &log), 0);
  EXPECT_NE(log.find("0.3"), std::string::npos) << log;
  EXPECT_NE(run(caseArg() + " -time abc", tmp / "log", &log), 0);
  EXPECT_NE(run("-case '" + (tmp / "missing").string() + "'", tmp / "log", &log), 0);
  EXPECT_EQ(run("-help", tmp / "log", &log), 0);
  EXPECT_NE(log.find("-latestTime"), std::string::npos) << log;
}
