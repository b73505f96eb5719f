#include "parallel/DecompositionMethod.hpp"

#include <algorithm>
#include <cmath>

namespace sph {

std::unique_ptr<DecompositionMethod> DecompositionMethod::create(const Dictionary& d) {
  const std::string method = d.getWord("method");
  if (!Selector::instance().has(method))
    d.error("method", "Unknown decomposition method '" + method +
                          "'; valid: " + joinNames(Selector::instance().names()));
  return Selector::instance().create(method, "decomposition method", d);
}

DecompositionSettings DecompositionSettings::read(const Dictionary& d) {
  DecompositionSettings s;
  const label n = d.getLabel("numberOfSubdomains");
  if (n < 1) d.error("numberOfSubdomains", "expected a whole number >= 1, got " + std::to_string(n));
  s.numberOfSubdomains = int(n);
  s.method = d.getWord("method");
  s.balanceWork = d.getChoiceOr("balance", {"particles", "work"}, "particles") == "work";
  s.rebalanceThreshold = d.getScalarOr("rebalanceThreshold", 1.2);
  if (s.rebalanceThreshold != 0 && !(s.rebalanceThreshold > 1))
    d.error("rebalanceThreshold",
            "expected 0 (never) or a ratio > 1 of the largest to the mean particle count");
  return s;
}

std::vector<double> balanceWeights(const ParticleStore& ps, bool work) {
  std::vector<double> w(ps.owned(), 1.0);
  if (work)
    for (std::size_t i = 0; i < w.size(); ++i) w[i] = ps.type[i] == 0 ? 1.0 : 0.4;
  return w;
}

Subdomains decompose(const Dictionary& d, const ParticleStore& ps, int dimension, const Communicator& comm) {
  const DecompositionSettings s = DecompositionSettings::read(d);
  const auto method = DecompositionMethod::create(d);
  Subdomains sub;
  sub.method = s.method;
  sub.dimension = dimension;
  sub.boxes = method->cut(ps, balanceWeights(ps, s.balanceWork), s.numberOfSubdomains, dimension, comm);
  return sub;
}

double weightedCut(const ParticleStore& ps, const std::vector<double>& w, const Box& box, int axis, double f,
                   int dimension, const Communicator& comm) {
  const std::vector<double>& c = axis == 0 ? ps.x : axis == 1 ? ps.y : ps.z;
  const std::size_t n = ps.owned();
  double range[2] = {-INFINITY, -INFINITY};  // -min, max
  for (std::size_t i = 0; i < n; ++i)
    if (box.contains(ps.x[i], ps.y[i], ps.z[i], dimension)) {
      range[0] = std::max(range[0], -c[i]);
      range[1] = std::max(range[1], c[i]);
    }
  comm.maxAll(range, 2);
  double lo = -range[0], hi = range[1];
  if (!(hi >= lo)) return 0.5 * (std::max(box.lower[axis], -1e30) + std::min(box.upper[axis], 1e30));
  hi += 1e-9 * std::max(1.0, std::abs(hi) + (hi - lo));  // the largest coordinate inside the last bin
  constexpr int bins = 4096;
  double below = 0, target = -1;
  for (int pass = 0; pass < 2; ++pass) {
    std::vector<double> hist(bins + 1, 0.0);  // last entry: total weight (pass 0)
    const double width = (hi - lo) / bins;
    for (std::size_t i = 0; i < n; ++i) {
      if (!box.contains(ps.x[i], ps.y[i], ps.z[i], dimension) || c[i] < lo || c[i] >= hi) continue;
      const int b = std::min(bins - 1, int((c[i] - lo) / width));
      hist[std::size_t(b)] += w[i];
      hist[bins] += w[i];
    }
    comm.sumAll(hist.data(), bins + 1);
    if (pass == 0) target = f * hist[bins];
    double cum = below;
    for (int b = 0; b < bins; ++b) {
      const double hb = hist[std::size_t(b)];
      if (cum + hb >= target || b == bins - 1) {
        const double edge = lo + b * width;
        if (pass == 1) return target - cum < 0.5 * hb ? edge : edge + width;
        below = cum;
        lo = edge;
        hi = edge + width;
        break;
      }
      cum += hb;
    }
  }
  return lo;
}

}  // namespace sph
