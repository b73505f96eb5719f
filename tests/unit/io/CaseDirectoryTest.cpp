#include <gtest/gtest.h>

#include "IoTestSupport.hpp"
#include "core/Error.hpp"
#include "io/CaseDirectory.hpp"

using namespace sph;
using namespace sph::test;
namespace fs = std::filesystem;

namespace {

std::vector<std::string> names(const std::vector<TimeEntry>& ts) {
  std::vector<std::string> out;
  for (const auto& t : ts) out.push_back(t.name);
  return out;
}

using Names = std::vector<std::string>;

// A case with time folders 0 0.05 0.1 0.25 1 1.5 2 and things that are not time folders.
class CaseDirectoryTest : public ::testing::Test {
 protected:
  void SetUp() override {
    root = tmp / "damBreak";
    for (const char* t : {"1.5", "0", "0.1", "2", "0.05", "1", "0.25"}) touch(root / t / "particles.h5");
    touch(root / ".tmp.3.12345" / "particles.h5");  // a writer's temporary folder
    touch(root / ".old.4.12345" / "particles.h5");
    touch(root / ".5" / "particles.h5");  // hidden: ignored although it parses
    touch(root / "abc" / "particles.h5");
    touch(root / "constant" / "particles.h5");
    touch(root / "6" / "particles.xmf");  // no particles.h5
    touch(root / "7");                    // a file, not a folder
    touch(root / "0x10" / "particles.h5");
    touch(root / "inf" / "particles.h5");
  }
  TempDir tmp;
  fs::path root;
};

}  // namespace

TEST_F(CaseDirectoryTest, TimesSortedByValueIgnoringOthers) {
  const CaseDirectory cd(root);
  const auto ts = cd.times();
  EXPECT_EQ(names(ts), (Names{"0", "0.05", "0.1", "0.25", "1", "1.5", "2"}));
  ASSERT_EQ(ts.size(), 7u);
  EXPECT_DOUBLE_EQ(ts[3].value, 0.25);
  EXPECT_EQ(names(cd.latestTime()), Names{"2"});
  EXPECT_TRUE(CaseDirectory(tmp / "empty").times().empty());
  EXPECT_TRUE(CaseDirectory(tmp / "empty").latestTime().empty());
}

TEST_F(CaseDirectoryTest, SelectTimesWithOpenFoamSyntax) {
  const CaseDirectory cd(root);
  EXPECT_EQ(names(cd.selectTimes("0.1")), Names{"0.1"});
  EXPECT_EQ(names(cd.selectTimes("0.5")), Names{});
  EXPECT_EQ(names(cd.selectTimes("0:1")), (Names{"0", "0.05", "0.1", "0.25", "1"}));
  EXPECT_EQ(names(cd.selectTimes(":0.05,1.5")), (Names{"0", "0.05", "1.5"}));
  EXPECT_EQ(names(cd.selectTimes("1:")), (Names{"1", "1.5", "2"}));
  EXPECT_EQ(names(cd.selectTimes(":")), (Names{"0", "0.05", "0.1", "0.25", "1", "1.5", "2"}));
  EXPECT_EQ(names(cd.selectTimes("0.1, 2")), (Names{"0.1", "2"}));
  EXPECT_EQ(names(cd.selectTimes("0:0.1,0.05,2")), (Names{"0", "0.05", "0.1", "2"}));  // no duplicates
  EXPECT_EQ(names(cd.selectTimes("0.2:0.3")), Names{"0.25"});
  EXPECT_EQ(names(cd.selectTimes("1e-1,+1.5")), (Names{"0.1", "1.5"}));
  // Small tolerance on values and range ends, but no more.
  EXPECT_EQ(names(cd.selectTimes("0.1000000000001")), Names{"0.1"});
  EXPECT_EQ(names(cd.selectTimes("0.1001")), Names{});
  EXPECT_EQ(names(cd.selectTimes("0.2500000000001:1.4999999999999")), (Names{"0.25", "1", "1.5"}));
}

TEST_F(CaseDirectoryTest, SelectTimesRejectsBadItems) {
  const CaseDirectory cd(root);
  for (const char* bad : {"abc", "1:2:3", "2:1", "", " , ", "0.1,x", "1:b"}) {
    EXPECT_THROW(cd.selectTimes(bad), FatalError) << "'" << bad << "'";
  }
  try {
    cd.selectTimes("0.1,zz");
    FAIL();
  } catch (const FatalError& e) {
    EXPECT_NE(std::string(e.what()).find("'zz'"), std::string::npos) << e.what();
  }
}

TEST_F(CaseDirectoryTest, ProcessorDirsSortedByNumber) {
  for (const char* p : {"processor10", "processor2", "processor0", "processorX", "processor", "processor1a"})
    fs::create_directories(root / p);
  touch(root / "processor1");  // a file
  const auto dirs = CaseDirectory(root).processorDirs();
  ASSERT_EQ(dirs.size(), 3u);
  EXPECT_EQ(dirs[0].filename(), "processor0");
  EXPECT_EQ(dirs[1].filename(), "processor2");
  EXPECT_EQ(dirs[2].filename(), "processor10");
}

TEST_F(CaseDirectoryTest, CaseNameIsTheLastComponent) {
  EXPECT_EQ(CaseDirectory(root).caseName(), "damBreak");
  EXPECT_EQ(CaseDirectory(root.string() + "/").caseName(), "damBreak");
  EXPECT_EQ(CaseDirectory(root / ".").caseName(), "damBreak");
  EXPECT_EQ(CaseDirectory(root / "0" / "..").caseName(), "damBreak");
  EXPECT_EQ(CaseDirectory(root).system("controlDict"), root / "system" / "controlDict");
  EXPECT_EQ(CaseDirectory(root).constant("sphProperties"), root / "constant" / "sphProperties");
}
