#include "core/TimeControl.hpp"

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <limits>

#include "io/TimeName.hpp"

namespace sph {

namespace {
constexpr double inf = std::numeric_limits<double>::infinity();
// Relative slack for times that should land on a write time or on endTime.
constexpr double timeTol = 1e-8;

std::string num(double v) { return timeName(v, 10); }
}  // namespace

TimeControl::TimeControl(const Dictionary& d) {
  application_ = d.getWordOr("application", "");
  startFromLatest_ = d.getChoiceOr("startFrom", {"startTime", "latestTime"}, "startTime") == "latestTime";
  startTime_ = d.getScalarOr("startTime", 0);
  deltaT0_ = d.getScalar("deltaT");
  if (!(deltaT0_ > 0)) d.error("deltaT", "deltaT must be positive, found " + num(deltaT0_));
  maxDeltaT_ = d.getScalarOr("maxDeltaT", inf);
  if (!(maxDeltaT_ > 0)) d.error("maxDeltaT", "maxDeltaT must be positive, found " + num(maxDeltaT_));

  std::string wc =
      d.getChoiceOr("writeControl", {"adjustableRunTime", "runTime", "timeStep", "clockTime"}, "timeStep");
  writeControl_ = wc == "adjustableRunTime" ? WriteControl::adjustableRunTime
                  : wc == "runTime"         ? WriteControl::runTime
                  : wc == "timeStep"        ? WriteControl::timeStep
                                            : WriteControl::clockTime;
  purgeWrite_ = d.getLabelOr("purgeWrite", 0);
  if (purgeWrite_ < 0) d.error("purgeWrite", "purgeWrite must be 0 (keep all) or positive");
  const label precision = d.getLabelOr("writePrecision", 6);
  if (precision < 1 || precision > 17)
    d.error("writePrecision", "writePrecision must be between 1 and 17, found " + std::to_string(precision));
  writePrecision_ = static_cast<int>(precision);
  runTimeModifiable_ = d.getBoolOr("runTimeModifiable", true);
  readModifiable(d);
  currentTime_ = startTime_;

  std::error_code ec;
  if (std::filesystem::is_regular_file(d.file(), ec)) {
    auto m = std::filesystem::last_write_time(d.file(), ec);
    if (!ec) mtime_ = m;
  }
}

void TimeControl::readModifiable(const Dictionary& d) {
  endTime_ = d.getScalar("endTime");
  if (endTime_ < startTime_)
    d.error("endTime", "endTime " + num(endTime_) + " is before startTime " + num(startTime_));
  writeInterval_ = d.getScalar("writeInterval");
  if (!(writeInterval_ > 0))
    d.error("writeInterval", "writeInterval must be positive, found " + num(writeInterval_));
  if (writeControl_ == WriteControl::timeStep && writeInterval_ != std::floor(writeInterval_))
    d.error("writeInterval",
            "writeInterval must be a whole number of steps with writeControl timeStep, found " +
                num(writeInterval_));
  stopNow_ = d.getChoiceOr("stopAt", {"endTime", "writeNow"}, "endTime") == "writeNow";
}

label TimeControl::writeIndex(double t) const {
  return static_cast<label>(std::floor((t - startTime_) / writeInterval_ + timeTol));
}

void TimeControl::setCurrentTime(double t) {
  currentTime_ = t;
  lastWriteIndex_ =
      writeControl_ == WriteControl::clockTime || writeControl_ == WriteControl::timeStep ? 0 : writeIndex(t);
}

bool TimeControl::running(double t) const {
  return !stopNow_ && t < endTime_ - timeTol * std::max(writeInterval_, std::abs(endTime_));
}

bool TimeControl::writeDue(double tNew, label stepIndex, double wallSeconds) {
  currentTime_ = tNew;
  if (stopNow_) return true;
  label k = 0;
  switch (writeControl_) {
    case WriteControl::timeStep:
      return stepIndex % static_cast<label>(writeInterval_) == 0;
    case WriteControl::adjustableRunTime:
    case WriteControl::runTime:
      k = writeIndex(tNew);
      break;
    case WriteControl::clockTime:
      k = static_cast<label>(std::floor(wallSeconds / writeInterval_));
      break;
  }
  if (k <= lastWriteIndex_) return false;
  lastWriteIndex_ = k;
  return true;
}

double TimeControl::nextWriteTime() const {
  if (writeControl_ != WriteControl::adjustableRunTime && writeControl_ != WriteControl::runTime) return inf;
  return startTime_ + static_cast<double>(lastWriteIndex_ + 1) * writeInterval_;
}

double TimeControl::clipDeltaT(double t, double dt) const {
  dt = std::min(dt, maxDeltaT_);
  double target = endTime_;
  if (writeControl_ == WriteControl::adjustableRunTime) target = std::min(target, nextWriteTime());
  const double remaining = target - t;
  if (!(remaining > 0) || !(dt > 0)) return dt;
  // The fewest steps of at most dt that reach the target, each of equal length.
  const double n = std::max(1.0, std::ceil(remaining / dt - 1e-9));
  return remaining / n;
}

std::string TimeControl::timeName(double t) const { return sph::timeName(t, writePrecision_); }

std::vector<std::string> TimeControl::toPurge(const std::vector<std::string>& writtenTimes) const {
  if (purgeWrite_ <= 0 || static_cast<label>(writtenTimes.size()) <= purgeWrite_) return {};
  std::vector<std::string> sorted = writtenTimes;
  std::stable_sort(sorted.begin(), sorted.end(), [](const std::string& a, const std::string& b) {
    return std::strtod(a.c_str(), nullptr) < std::strtod(b.c_str(), nullptr);
  });
  sorted.resize(sorted.size() - static_cast<std::size_t>(purgeWrite_));
  return sorted;
}

bool TimeControl::reReadIfModified(const std::filesystem::path& controlDict) {
  if (!runTimeModifiable_) return false;
  std::error_code ec;
  const auto m = std::filesystem::last_write_time(controlDict, ec);
  if (ec) return false;
  if (!mtime_) {  // first look: remember the time only
    mtime_ = m;
    return false;
  }
  if (m == *mtime_) return false;
  mtime_ = m;
  const double oldInterval = writeInterval_;
  readModifiable(Dictionary::read(controlDict));
  if (writeInterval_ != oldInterval && writeControl_ != WriteControl::timeStep &&
      writeControl_ != WriteControl::clockTime)
    lastWriteIndex_ = writeIndex(currentTime_);
  return true;
}

}  // namespace sph
