#include <gtest/gtest.h>
#include <poll.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <thread>

#include "IoTestSupport.hpp"
#include "core/Error.hpp"
#include "io/CaseDirectory.hpp"
#include "io/ParticleFile.hpp"
#include "io/TimeFolderWriter.hpp"

using namespace sph;
using namespace sph::test;
namespace fs = std::filesystem;

namespace {

std::vector<std::string> hiddenEntries(const fs::path& dir) {
  std::vector<std::string> out;
  for (const auto& e : fs::directory_iterator(dir))
    if (e.path().filename().string().front() == '.') out.push_back(e.path().filename().string());
  return out;
}

// The pid of a process that has ended (a child that exits at once, reaped).
pid_t deadPid() {
  const pid_t pid = ::fork();
  if (pid == 0) ::_exit(0);
  ::waitpid(pid, nullptr, 0);
  return pid;
}

// A forked child that is SIGKILLed and reaped when this goes out of scope.
struct Child {
  pid_t pid = -1;
  ~Child() { stop(); }
  void stop() {
    if (pid > 0) {
      ::kill(pid, SIGKILL);
      ::waitpid(pid, nullptr, 0);
      pid = -1;
    }
  }
};

template <class F>
bool waitFor(F&& done, double seconds) {
  const auto end = std::chrono::steady_clock::now() + std::chrono::duration<double>(seconds);
  while (!done()) {
    if (std::chrono::steady_clock::now() > end) return false;
    std::this_thread::sleep_for(std::chrono::microseconds(200));
  }
  return true;
}

std::uintmax_t sizeOr0(const fs::path& p) {
  std::error_code ec;
  const auto s = fs::file_size(p, ec);
  return ec ? 0 : s;
}

}  // namespace

TEST(TimeFolderWriter, WritesParticlesSideCarAndExtras) {
  TempDir tmp;
  const ParticleStore ps = randomStore(50);
  writeTimeFolder(tmp / "case" / "0.05", ps,
                  {{"uniform/time", "value 0.05;\n"}, {"waveMaker", "phase 1.25;\n"}});
  const fs::path t = tmp / "case" / "0.05";
  expectSameBits(ps, readParticleFile(t / "particles.h5"));
  EXPECT_NE(readText(t / "particles.xmf").find("particles.h5:/position"), std::string::npos);
  EXPECT_EQ(readText(t / "uniform" / "time"), "value 0.05;\n");
  EXPECT_EQ(readText(t / "waveMaker"), "phase 1.25;\n");
  EXPECT_TRUE(hiddenEntries(tmp / "case").empty());
  EXPECT_TRUE(hiddenEntries(t).empty());
}

TEST(TimeFolderWriter, ReplacesAnExistingFolderWhole) {
  TempDir tmp;
  const fs::path t = tmp / "1";
  writeTimeFolder(t, randomStore(10, 1), {{"stale", "old"}});
  const ParticleStore ps = randomStore(20, 2);
  writeTimeFolder(t, ps, {{"uniform/time", "new"}});
  expectSameBits(ps, readParticleFile(t / "particles.h5"));
  EXPECT_FALSE(fs::exists(t / "stale"));
  EXPECT_EQ(readText(t / "uniform" / "time"), "new");
  EXPECT_TRUE(hiddenEntries(tmp.path()).empty());
}

TEST(TimeFolderWriter, BadExtraNameWritesNothing) {
  TempDir tmp;
  const fs::path t = tmp / "1";
  writeTimeFolder(t, randomStore(3), {{"a", "kept"}});
  for (const char* bad : {"../escape", "/abs", "particles.h5", "", "uniform/../../x"}) {
    EXPECT_THROW(writeTimeFolder(t, randomStore(5), {{bad, "x"}}), FatalError) << bad;
  }
  EXPECT_EQ(readText(t / "a"), "kept");
  EXPECT_EQ(readParticleFile(t / "particles.h5").size(), 3u);
  EXPECT_TRUE(hiddenEntries(tmp.path()).empty());
}

TEST(TimeFolderWriter, FailedParticleWriteLeavesOldFolder) {
  TempDir tmp;
  const fs::path t = tmp / "1";
  writeTimeFolder(t, randomStore(3));
  ParticleStore bad = randomStore(4);
  bad.field("nut").resize(2);
  EXPECT_THROW(writeTimeFolder(t, bad), FatalError);
  EXPECT_EQ(readParticleFile(t / "particles.h5").size(), 3u);
  EXPECT_TRUE(hiddenEntries(tmp.path()).empty());
}

TEST(TimeFolderWriter, WriteFileAtomic) {
  TempDir tmp;
  const fs::path f = tmp / "sub" / "controlDict";
  writeFileAtomic(f, "first");
  EXPECT_EQ(readText(f), "first");
  std::string big(1 << 20, 'x');
  big[12345] = '\0';
  writeFileAtomic(f, big);
  EXPECT_EQ(readText(f), big);
  writeFileAtomic(f, "");
  EXPECT_EQ(readText(f), "");
  EXPECT_TRUE(hiddenEntries(tmp / "sub").empty());
  EXPECT_THROW(writeFileAtomic(tmp / "nodir" / "x" / "", "a"), FatalError);
}

TEST(TimeFolderWriter, RemoveStaleTemporaries) {
  TempDir tmp;
  const fs::path c = tmp / "case";
  writeTimeFolder(c / "0.3", randomStore(2));
  const std::string dead = std::to_string(deadPid());
  touch(c / (".tmp.0.1." + dead) / "particles.h5", "half");
  touch(c / (".tmp.controlDict." + dead), "half");
  writeTimeFolder(c / (".old.0.2." + dead), randomStore(7));  // killed between its two renames
  touch(c / (".old.0.3." + dead) / "particles.h5", "superseded");
  touch(c / "processor0" / (".tmp.0.1." + dead) / "particles.h5");
  touch(c / "VTK" / (".tmp.c_1.vtp." + dead));
  // Left alone: a running writer (our parent process), names that are not temporaries.
  const std::string live = std::to_string(::getppid());
  touch(c / (".tmp.0.4." + live) / "particles.h5");
  touch(c / ".tmp.noPid" / "particles.h5");
  touch(c / ".hidden");

  EXPECT_EQ(removeStaleTemporaries(c), 6u);
  std::vector<std::string> left = hiddenEntries(c);
  std::sort(left.begin(), left.end());
  EXPECT_EQ(left, (std::vector<std::string>{".hidden", ".tmp.0.4." + live, ".tmp.noPid"}));
  EXPECT_EQ(readParticleFile(c / "0.2" / "particles.h5").size(), 7u);  // restored
  EXPECT_EQ(readParticleFile(c / "0.3" / "particles.h5").size(), 2u);  // the newer one kept
  EXPECT_TRUE(hiddenEntries(c / "processor0").empty());
  EXPECT_TRUE(hiddenEntries(c / "VTK").empty());
  EXPECT_EQ(removeStaleTemporaries(c), 0u);
}

// A writer killed at any moment leaves either the old or the new time folder, complete, and
// no half-written folder that a reader would take for a time.
TEST(TimeFolderWriter, KilledWriterLeavesNoPartialTimeFolder) {
  TempDir tmp;
  const fs::path c = tmp / "case";
  const std::size_t nSmall = 1000, nBig = 2'000'000;
  const ParticleStore small = indexedStore(nSmall, 1);
  const ParticleStore big = indexedStore(nBig, 5'000'000);
  writeTimeFolder(c / "0", small);
  writeTimeFolder(c / "1", small, {{"uniform/time", "small"}});

  // Checks what a reader sees now; returns the number of particles in folder 1.
  const auto checkCase = [&](const char* when) -> std::size_t {
    SCOPED_TRACE(when);
    const auto ts = CaseDirectory(c).times();
    std::vector<std::string> names;
    for (const auto& t : ts) names.push_back(t.name);
    EXPECT_EQ(names, (std::vector<std::string>{"0", "1"}));
    std::size_t n1 = 0;
    for (const auto& t : ts) {
      ParticleStore ps;
      EXPECT_NO_THROW(ps = readParticleFile(c / t.name / "particles.h5"));
      const bool isSmall = ps.size() == nSmall;
      EXPECT_TRUE(isSmall || (t.name == "1" && ps.size() == nBig)) << t.name << ": " << ps.size();
      const ParticleStore& expected = isSmall ? small : big;
      EXPECT_TRUE(sameBits(ps.id, expected.id, "id"));
      EXPECT_TRUE(sameBits(ps.z, expected.z, "z"));
      EXPECT_TRUE(sameBits(ps.rho, expected.rho, "density"));
      if (t.name == "1") {
        n1 = ps.size();
        EXPECT_EQ(readText(c / "1" / "uniform" / "time"), isSmall ? "small" : "big");
        EXPECT_TRUE(fs::exists(c / "1" / "particles.xmf"));
      }
    }
    return n1;
  };

  // A child that rewrites folder 1 with the big store, again and again, and reports each
  // complete write with one byte on a pipe (read end in `done`).
  Child child;
  int done = -1;
  const auto startWriter = [&] {
    if (done >= 0) ::close(done);
    int fds[2];
    if (::pipe(fds) != 0) throw std::runtime_error("pipe failed");
    child.pid = ::fork();
    if (child.pid < 0) throw std::runtime_error("fork failed");
    if (child.pid == 0) {
      ::close(fds[0]);
      try {
        for (;;) {
          writeTimeFolder(c / "1", big, {{"uniform/time", "big"}});
          if (::write(fds[1], "w", 1) != 1) ::_exit(3);
        }
      } catch (...) {
        ::_exit(2);
      }
    }
    ::close(fds[1]);
    done = fds[0];
    return c / (".tmp.1." + std::to_string(child.pid)) / "particles.h5";
  };
  const auto waitWrite = [&] {
    pollfd p{done, POLLIN, 0};
    char b;
    return ::poll(&p, 1, 15000) == 1 && ::read(done, &b, 1) == 1;
  };
  const auto midWrite = [](const fs::path& tmpFile) {
    return waitFor([&] { return sizeOr0(tmpFile) > (8u << 20); }, 15);
  };

  // 1. Killed in the middle of its first particles.h5: the old small folder is intact.
  fs::path tmpFile = startWriter();
  ASSERT_TRUE(midWrite(tmpFile)) << "no temporary folder appeared";
  child.stop();
  EXPECT_EQ(checkCase("killed during the first write"), nSmall);
  EXPECT_TRUE(fs::exists(tmpFile.parent_path()));  // the leftover that removeStaleTemporaries clears
  EXPECT_GE(removeStaleTemporaries(c), 1u);
  EXPECT_TRUE(hiddenEntries(c).empty());

  // 2. Killed during its second write: the first complete big folder stays.
  tmpFile = startWriter();
  ASSERT_TRUE(waitWrite()) << "the writer does not finish a write";
  ASSERT_TRUE(midWrite(tmpFile));
  child.stop();
  EXPECT_EQ(checkCase("killed during the second write"), nBig);
  removeStaleTemporaries(c);

  // 3. Kills at moments spread over writes (renames and clean-up included): old or new, whole.
  for (int delayMs : {0, 40, 120, 250, 400, 550, 700}) {
    startWriter();
    std::this_thread::sleep_for(std::chrono::milliseconds(delayMs));
    child.stop();
    checkCase(("killed after " + std::to_string(delayMs) + " ms").c_str());
    removeStaleTemporaries(c);
    EXPECT_TRUE(hiddenEntries(c).empty());
  }
  ::close(done);
}
