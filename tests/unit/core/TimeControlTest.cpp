#include <gtest/gtest.h>

#include <cmath>

#include "TempCase.hpp"
#include "core/TimeControl.hpp"

using namespace sph;
using sph::test::TempCase;

namespace {

TimeControl control(const std::string& body) {
  return TimeControl(Dictionary::parse("deltaT 0.001;\nendTime 1;\n" + body, "system/controlDict"));
}

}  // namespace

TEST(TimeControl, ReadsTheKeys) {
  const Dictionary d = Dictionary::parse(
      "application wcsphSolver;\nstartFrom latestTime;\nstartTime 0.5;\nstopAt endTime;\nendTime 2;\n"
      "deltaT 1e-4;\nmaxDeltaT 1e-3;\nwriteControl adjustableRunTime;\nwriteInterval 0.05;\n"
      "purgeWrite 3;\nwritePrecision 8;\nrunTimeModifiable no;\nfunctions { }\n",
      "system/controlDict");
  const TimeControl tc(d);
  EXPECT_EQ(tc.application(), "wcsphSolver");
  EXPECT_TRUE(tc.startFromLatest());
  EXPECT_DOUBLE_EQ(tc.startTime(), 0.5);
  EXPECT_DOUBLE_EQ(tc.endTime(), 2);
  EXPECT_DOUBLE_EQ(tc.deltaT0(), 1e-4);
  EXPECT_DOUBLE_EQ(tc.maxDeltaT(), 1e-3);
  EXPECT_EQ(tc.writeControl(), TimeControl::WriteControl::adjustableRunTime);
  EXPECT_DOUBLE_EQ(tc.writeInterval(), 0.05);
  EXPECT_EQ(tc.purgeWrite(), 3);
  EXPECT_EQ(tc.writePrecision(), 8);
  EXPECT_FALSE(tc.runTimeModifiable());
  EXPECT_FALSE(tc.stopNow());
  // Only `functions` is left for the function objects.
  const auto unused = d.unusedKeys();
  ASSERT_EQ(unused.size(), 1u);
  EXPECT_NE(unused[0].find("'functions'"), std::string::npos);
}

TEST(TimeControl, Defaults) {
  const TimeControl tc = control("writeInterval 10;\n");
  EXPECT_FALSE(tc.startFromLatest());
  EXPECT_EQ(tc.startTime(), 0);
  EXPECT_TRUE(std::isinf(tc.maxDeltaT()));
  EXPECT_EQ(tc.writeControl(), TimeControl::WriteControl::timeStep);
  EXPECT_EQ(tc.purgeWrite(), 0);
  EXPECT_EQ(tc.writePrecision(), 6);
  EXPECT_TRUE(tc.runTimeModifiable());
  EXPECT_TRUE(tc.running(0.5));
  EXPECT_FALSE(tc.running(1.0));
}

TEST(TimeControl, WriteDueTimeStep) {
  TimeControl tc = control("writeControl timeStep;\nwriteInterval 3;\n");
  std::vector<label> written;
  for (label step = 1; step <= 10; ++step)
    if (tc.writeDue(step * 0.001, step, 0)) written.push_back(step);
  EXPECT_EQ(written, (std::vector<label>{3, 6, 9}));
  EXPECT_TRUE(std::isinf(tc.nextWriteTime()));
}

TEST(TimeControl, AdjustableRunTimeLandsExactlyOnWriteTimes) {
  TimeControl tc = control("maxDeltaT 0.03;\nwriteControl adjustableRunTime;\nwriteInterval 0.1;\n");
  double t = 0;
  label step = 0;
  std::vector<std::string> names;
  while (tc.running(t)) {
    const double dt = tc.clipDeltaT(t, 0.07);  // a solver's CFL step, limited by maxDeltaT
    EXPECT_LE(dt, 0.03 + 1e-15);
    t += dt;
    ++step;
    if (tc.writeDue(t, step, 0)) {
      names.push_back(tc.timeName(t));
      EXPECT_NEAR(t, std::round(t * 10) / 10, 1e-12);
    }
  }
  EXPECT_EQ(names,
            (std::vector<std::string>{"0.1", "0.2", "0.3", "0.4", "0.5", "0.6", "0.7", "0.8", "0.9", "1"}));
  EXPECT_NEAR(t, 1.0, 1e-12);
  EXPECT_EQ(step, 40);  // 4 equal steps of 0.025 per interval
}

TEST(TimeControl, ClipDeltaTSpreadsStepsAndStopsAtEndTime) {
  const TimeControl tc = control("writeControl adjustableRunTime;\nwriteInterval 0.1;\n");
  EXPECT_DOUBLE_EQ(tc.nextWriteTime(), 0.1);
  EXPECT_DOUBLE_EQ(tc.clipDeltaT(0, 0.04), 0.1 / 3);  // 3 steps of 0.0333 rather than 0.04 0.04 0.02
  EXPECT_NEAR(tc.clipDeltaT(0.09, 0.05), 0.01, 1e-15);
  EXPECT_DOUBLE_EQ(tc.clipDeltaT(0, 0.1), 0.1);
  const TimeControl rt = control("writeControl runTime;\nwriteInterval 0.1;\n");
  EXPECT_DOUBLE_EQ(rt.clipDeltaT(0, 0.04), 0.04);       // runTime does not adjust to write times
  EXPECT_NEAR(rt.clipDeltaT(0.99, 0.04), 0.01, 1e-15);  // not past endTime
}

TEST(TimeControl, WriteDueRunTimeWritesTheFirstStepPastEachWriteTime) {
  TimeControl tc = control("writeControl runTime;\nwriteInterval 0.25;\n");  // runTime is accepted too
  EXPECT_EQ(tc.writeControl(), TimeControl::WriteControl::runTime);
  std::vector<std::string> names;
  double t = 0;
  for (label step = 1; t < 1 - 1e-12; ++step) {
    t += 0.0625 * 1.5;  // 0.09375: never exactly on a write time
    if (tc.writeDue(t, step, 0)) names.push_back(tc.timeName(t));
  }
  EXPECT_EQ(names, (std::vector<std::string>{"0.28125", "0.5625", "0.75", "1.03125"}));
}

TEST(TimeControl, WriteDueClockTime) {
  TimeControl tc = control("writeControl clockTime;\nwriteInterval 60;\n");
  EXPECT_FALSE(tc.writeDue(0.001, 1, 10));
  EXPECT_FALSE(tc.writeDue(0.002, 2, 59.9));
  EXPECT_TRUE(tc.writeDue(0.003, 3, 60.5));
  EXPECT_FALSE(tc.writeDue(0.004, 4, 100));
  EXPECT_TRUE(tc.writeDue(0.005, 5, 250));  // a long step: one write, not three
  EXPECT_FALSE(tc.writeDue(0.006, 6, 260));
  EXPECT_TRUE(tc.writeDue(0.007, 7, 300));
}

TEST(TimeControl, RestartKeepsTheWriteGrid) {
  TimeControl tc = control("startFrom latestTime;\nwriteControl adjustableRunTime;\nwriteInterval 0.1;\n");
  tc.setCurrentTime(0.234);  // latest time folder, written by writeNow
  EXPECT_DOUBLE_EQ(tc.nextWriteTime(), 0.3);
  tc.setCurrentTime(0.3);
  EXPECT_NEAR(tc.nextWriteTime(), 0.4, 1e-15);
  EXPECT_FALSE(tc.writeDue(0.35, 1, 0));
  EXPECT_TRUE(tc.writeDue(0.4, 2, 0));
}

TEST(TimeControl, TimeNameUsesWritePrecision) {
  EXPECT_EQ(control("writeInterval 1;\nwritePrecision 3;\n").timeName(0.123456), "0.123");
  EXPECT_EQ(control("writeInterval 1;\n").timeName(0.1 + 0.2), "0.3");
}

TEST(TimeControl, PurgeWriteKeepsTheLastN) {
  const TimeControl tc = control("writeInterval 1;\npurgeWrite 2;\n");
  EXPECT_TRUE(tc.toPurge({"0.1", "0.2"}).empty());
  EXPECT_EQ(tc.toPurge({"0.1", "0.2", "0.3", "1", "0.05"}), (std::vector<std::string>{"0.05", "0.1", "0.2"}));
  const TimeControl all = control("writeInterval 1;\npurgeWrite 0;\n");
  EXPECT_TRUE(all.toPurge({"0.1", "0.2", "0.3"}).empty());
}

TEST(TimeControl, RunTimeModifiableReReadsEndTimeIntervalAndStopAt) {
  TempCase c;
  const std::string base = "deltaT 0.001;\nwriteControl adjustableRunTime;\nrunTimeModifiable yes;\n";
  const auto file = c.write("system/controlDict", base + "endTime 1;\nwriteInterval 0.1;\n");
  TimeControl tc(Dictionary::read(file));
  EXPECT_FALSE(tc.reReadIfModified(file));  // unchanged
  EXPECT_TRUE(tc.writeDue(0.1, 1, 0));
  tc.writeDue(0.15, 2, 0);

  auto touch = [&](const std::string& text) {
    const auto before = std::filesystem::last_write_time(file);
    c.write("system/controlDict", text);
    std::filesystem::last_write_time(file, before + std::chrono::seconds(2));
  };
  touch(base + "endTime 3;\nwriteInterval 0.25;\n");
  EXPECT_TRUE(tc.reReadIfModified(file));
  EXPECT_FALSE(tc.reReadIfModified(file));
  EXPECT_DOUBLE_EQ(tc.endTime(), 3);
  EXPECT_DOUBLE_EQ(tc.writeInterval(), 0.25);
  EXPECT_DOUBLE_EQ(tc.nextWriteTime(), 0.25);  // the schedule follows the new interval
  EXPECT_TRUE(tc.running(2.5));
  EXPECT_FALSE(tc.stopNow());

  touch(base + "endTime 3;\nwriteInterval 0.25;\nstopAt writeNow;\n");
  EXPECT_TRUE(tc.reReadIfModified(file));
  EXPECT_TRUE(tc.stopNow());
  EXPECT_TRUE(tc.writeDue(0.16, 3, 0));
  EXPECT_FALSE(tc.running(0.16));
}

TEST(TimeControl, NotModifiableIgnoresChanges) {
  TempCase c;
  const auto file =
      c.write("controlDict", "deltaT 1;\nendTime 1;\nwriteInterval 1;\nrunTimeModifiable off;\n");
  TimeControl tc(Dictionary::read(file));
  const auto before = std::filesystem::last_write_time(file);
  c.write("controlDict", "deltaT 1;\nendTime 5;\nwriteInterval 1;\nrunTimeModifiable off;\n");
  std::filesystem::last_write_time(file, before + std::chrono::seconds(2));
  EXPECT_FALSE(tc.reReadIfModified(file));
  EXPECT_DOUBLE_EQ(tc.endTime(), 1);
}

TEST(TimeControl, BadValues) {
  auto expectError = [](const std::string& text, int line, const std::string& part) {
    try {
      TimeControl tc(Dictionary::parse(text, "system/controlDict"));
      ADD_FAILURE() << "expected an error for " << text;
    } catch (const FatalIOError& e) {
      EXPECT_EQ(e.file(), "system/controlDict");
      EXPECT_EQ(e.line(), line) << e.what();
      EXPECT_NE(std::string(e.what()).find(part), std::string::npos) << e.what();
    }
  };
  expectError("deltaT 0.1;\nendTime 1;\nwriteInterval -0.1;\n", 3,
              "writeInterval must be positive, found -0.1");
  expectError("deltaT 0.1;\nendTime 1;\nwriteControl runtime;\nwriteInterval 1;\n", 3,
              "Unknown writeControl 'runtime'; valid: adjustableRunTime runTime timeStep clockTime");
  expectError("deltaT 0.1;\nendTime 1;\nwriteInterval 1.5;\n", 3, "whole number of steps");
  expectError("deltaT 0;\nendTime 1;\nwriteInterval 1;\n", 1, "deltaT must be positive");
  expectError("deltaT 0.1;\nendTime 1;\nwriteInterval 1;\nstopAt never;\n", 4, "valid: endTime writeNow");
  expectError("deltaT 0.1;\nendTime 1;\nwriteInterval 1;\nstartFrom first;\n", 4,
              "valid: startTime latestTime");
  expectError("deltaT 0.1;\nendTime 1;\nwriteInterval 1;\npurgeWrite -1;\n", 4, "purgeWrite");
  expectError("deltaT 0.1;\nstartTime 2;\nendTime 1;\nwriteInterval 1;\n", 3, "before startTime");
  expectError("deltaT 0.1;\nwriteInterval 1;\n", 0,
              "key 'endTime': missing from dictionary 'system/controlDict'");
}
