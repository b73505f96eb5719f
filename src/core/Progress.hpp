#pragma once
// Progress of long work: simulated time, % done, steps, dt, ETA, printed at most every
// `interval` seconds of wall time, one line each (logs are files, not terminals).
#include <chrono>
#include <iosfwd>
#include <string>

namespace sph {

std::string formatDuration(double seconds);  // 3723 s -> "1h02m03s"

class Progress {
 public:
  Progress(double startTime, double endTime, double intervalSeconds = 5.0);
  // Returns true (and prints) when a line is due.
  bool update(std::ostream& os, double time, long step, double dt, bool force = false);
  double elapsed() const;  // wall seconds since construction

 private:
  using Clock = std::chrono::steady_clock;
  double start_, end_, interval_;
  Clock::time_point t0_, last_;
  bool first_ = true;
};

}  // namespace sph
