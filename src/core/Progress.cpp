#include "core/Progress.hpp"

#include <cmath>
#include <cstdio>
#include <ostream>

namespace sph {

std::string formatDuration(double s) {
  if (!std::isfinite(s) || s < 0) return "--";
  const long t = std::lround(s);
  char buf[32];
  if (t >= 3600) std::snprintf(buf, sizeof buf, "%ldh%02ldm%02lds", t / 3600, (t / 60) % 60, t % 60);
  else if (t >= 60) std::snprintf(buf, sizeof buf, "%ldm%02lds", t / 60, t % 60);
  else std::snprintf(buf, sizeof buf, "%.1fs", s);
  return buf;
}

Progress::Progress(double startTime, double endTime, double interval)
    : start_(startTime), end_(endTime), interval_(interval), t0_(Clock::now()), last_(t0_) {}

double Progress::elapsed() const { return std::chrono::duration<double>(Clock::now() - t0_).count(); }

bool Progress::update(std::ostream& os, double time, long step, double dt, bool force) {
  const auto now = Clock::now();
  if (!force && !first_ && std::chrono::duration<double>(now - last_).count() < interval_) return false;
  first_ = false;
  last_ = now;
  const double frac = end_ > start_ ? (time - start_) / (end_ - start_) : 1.0;
  const double wall = std::chrono::duration<double>(now - t0_).count();
  const double eta = frac > 1e-9 ? wall * (1 - frac) / frac : NAN;
  char buf[200];
  std::snprintf(buf, sizeof buf, "Time = %-10.6g %5.1f%%  step %-9ld dt = %-10.4g wall %-9s ETA %s", time,
                100 * frac, step, dt, formatDuration(wall).c_str(), formatDuration(eta).c_str());
  os << buf << std::endl;
  return true;
}

}  // namespace sph
