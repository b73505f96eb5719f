#pragma once
// Run-time control from system/controlDict (DESIGN §2): start and end, time step limits, when
// to write (adjustableRunTime | runTime | timeStep | clockTime), purgeWrite, time-folder
// names, and re-reading the dictionary while running (runTimeModifiable, stopAt writeNow).
// `functions` is left to the function objects.
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "core/Dictionary.hpp"

namespace sph {

class TimeControl {
 public:
  enum class WriteControl { adjustableRunTime, runTime, timeStep, clockTime };

  // Reads the keys; throws FatalIOError on a bad value (e.g. writeInterval <= 0).
  explicit TimeControl(const Dictionary& controlDict);

  const std::string& application() const { return application_; }
  bool startFromLatest() const { return startFromLatest_; }
  double startTime() const { return startTime_; }  // the dictionary's startTime
  double endTime() const { return endTime_; }
  double deltaT0() const { return deltaT0_; }
  double maxDeltaT() const { return maxDeltaT_; }  // +inf when not given
  WriteControl writeControl() const { return writeControl_; }
  double writeInterval() const { return writeInterval_; }
  label purgeWrite() const { return purgeWrite_; }
  int writePrecision() const { return writePrecision_; }
  bool runTimeModifiable() const { return runTimeModifiable_; }
  bool stopNow() const { return stopNow_; }  // stopAt writeNow: write and stop

  // The time the run actually starts from (a restart from latestTime); write times stay on
  // the grid startTime + k writeInterval of the dictionary, as in an uninterrupted run.
  void setCurrentTime(double t);
  // True while t < endTime and no writeNow was asked for.
  bool running(double t) const;

  // Call once per step with the new time, the step index and the wall-clock seconds since the
  // start; true when this step is to be written (the schedule then moves on).
  bool writeDue(double tNew, label stepIndex, double wallSeconds);
  // Next write time for adjustableRunTime/runTime (+inf for the other modes).
  double nextWriteTime() const;
  // dt limited by maxDeltaT and, for adjustableRunTime, shortened (never lengthened) so that
  // a whole number of steps lands exactly on the next write time; never steps past endTime.
  double clipDeltaT(double t, double dt) const;

  std::string timeName(double t) const;
  // purgeWrite N: the written time names to delete so that the last N remain (0: none).
  std::vector<std::string> toPurge(const std::vector<std::string>& writtenTimes) const;

  // With runTimeModifiable: re-reads the file when its modification time changed, taking
  // endTime, writeInterval and stopAt; true when it was re-read.
  bool reReadIfModified(const std::filesystem::path& controlDict);

 private:
  void readModifiable(const Dictionary& d);
  label writeIndex(double t) const;

  std::string application_;
  bool startFromLatest_ = false;
  double startTime_ = 0, endTime_ = 0, deltaT0_ = 0, maxDeltaT_ = 0;
  WriteControl writeControl_ = WriteControl::timeStep;
  double writeInterval_ = 1;
  label purgeWrite_ = 0;
  int writePrecision_ = 6;
  bool runTimeModifiable_ = true;
  bool stopNow_ = false;

  double currentTime_ = 0;
  label lastWriteIndex_ = 0;  // runTime modes: index k of the last write time; clockTime: last slot
  std::optional<std::filesystem::file_time_type> mtime_;
};

}  // namespace sph
