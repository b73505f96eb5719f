#include "waves/piston/WindowMean.hpp"

#include <string>

#include "core/Error.hpp"

namespace sph::waves {

WindowMean::WindowMean(double window, int samples) : window_(window), spacing_(window / samples) {
  if (!(window > 0) || samples < 2)
    throw FatalError("WindowMean: expected a window > 0 and at least 2 samples (got " +
                     std::to_string(window) + ", " + std::to_string(samples) + ")");
}

double WindowMean::add(double t, double v) {
  if (!started_) {
    started_ = true;
    lastT_ = t;
    lastV_ = v;
    lastI_ = 0;
    kept_.assign(1, {t, 0.0});
    return v;
  }
  lastI_ += 0.5 * (v + lastV_) * (t - lastT_);
  lastT_ = t;
  lastV_ = v;
  if (t - kept_.back().first >= spacing_) kept_.push_back({t, lastI_});
  const double t0 = t - window_;
  while (kept_.size() > 1 && kept_[1].first <= t0) kept_.pop_front();  // kept_[0]: the last at or before t0
  const auto& [ta, Ia] = kept_.front();
  if (ta >= t0) return t > ta ? (lastI_ - Ia) / (t - ta) : v;  // less than a window so far
  // I(t0) between kept_[0] (at or before t0) and the next kept point (or now).
  const double tb = kept_.size() > 1 ? kept_[1].first : t, Ib = kept_.size() > 1 ? kept_[1].second : lastI_;
  const double I0 = tb > ta ? Ia + (Ib - Ia) * (t0 - ta) / (tb - ta) : Ib;
  return (lastI_ - I0) / window_;
}

std::vector<double> WindowMean::state() const {
  std::vector<double> s;
  if (!started_) return s;
  s = {lastT_, lastV_, lastI_};
  for (const auto& [t, I] : kept_) s.insert(s.end(), {t, I});
  return s;
}

void WindowMean::setState(const std::vector<double>& s) {
  if (s.empty()) {
    started_ = false;
    kept_.clear();
    return;
  }
  if (s.size() < 5 || s.size() % 2 == 0)
    throw FatalError("WindowMean: a state is (t v I t0 I0 t1 I1 ...), got " + std::to_string(s.size()) +
                     " numbers");
  started_ = true;
  lastT_ = s[0];
  lastV_ = s[1];
  lastI_ = s[2];
  kept_.clear();
  for (std::size_t k = 3; k + 1 < s.size(); k += 2) kept_.push_back({s[k], s[k + 1]});
}

}  // namespace sph::waves
