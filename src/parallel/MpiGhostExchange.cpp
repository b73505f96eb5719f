#include "parallel/MpiGhostExchange.hpp"

#include <algorithm>
#include <cmath>
#include <iostream>

#include "core/Error.hpp"
#include "parallel/ParticlePacking.hpp"

namespace sph {

namespace {
using Clock = std::chrono::steady_clock;
struct Stopwatch {
  double& total;
  Clock::time_point t0 = Clock::now();
  ~Stopwatch() { total += std::chrono::duration<double>(Clock::now() - t0).count(); }
};
}  // namespace

MpiGhostExchange::MpiGhostExchange(const Communicator& comm, Subdomains boxes, const DecompositionSettings& s,
                                   std::unique_ptr<DecompositionMethod> method)
    : comm_(comm), sub_(std::move(boxes)), settings_(s), method_(std::move(method)) {
  if (sub_.size() != comm_.size())
    throw FatalError("The case is decomposed into " + std::to_string(sub_.size()) +
                     " subdomains but runs on " + std::to_string(comm_.size()) +
                     " processes: run decomposeCase again or mpirun -np " + std::to_string(sub_.size()));
}

void MpiGhostExchange::maxAll(double* v, int n) {
  Stopwatch w{seconds_};
  comm_.maxAll(v, n);
}

std::uint64_t MpiGhostExchange::sumAll(std::uint64_t v) {
  Stopwatch w{seconds_};
  return comm_.sum(v);
}

void MpiGhostExchange::maybeRebalance(ParticleStore& ps) {
  if (settings_.rebalanceThreshold <= 0 || !method_ || comm_.size() == 1) return;
  const auto counts = comm_.allGather(ps.owned());
  double total = 0, largest = 0;
  for (auto c : counts) total += double(c), largest = std::max(largest, double(c));
  const double mean = total / double(counts.size());
  if (!(largest > settings_.rebalanceThreshold * mean)) return;
  sub_.boxes =
      method_->cut(ps, balanceWeights(ps, settings_.balanceWork), comm_.size(), sub_.dimension, comm_);
  ++rebalances_;
  if (comm_.master())
    std::cout << "Re-balancing: the largest subdomain held " << largest << " particles, " << largest / mean
              << " x the mean (threshold " << settings_.rebalanceThreshold << "); the " << sub_.method
              << " cuts moved" << std::endl;
}

void MpiGhostExchange::migrate(ParticleStore& ps) {
  const std::size_t P = std::size_t(comm_.size()), n = ps.size();
  const int me = comm_.rank();
  std::vector<std::vector<std::uint32_t>> leave(P);
  std::vector<std::uint8_t> gone(n, 0);
  for (std::size_t i = 0; i < n; ++i) {
    const int r = sub_.owner(ps.x[i], ps.y[i], ps.z[i]);
    if (r == me || r < 0) continue;
    leave[std::size_t(r)].push_back(std::uint32_t(i));
    gone[i] = 1;
  }
  std::vector<std::vector<char>> send(P);
  std::size_t count = 0;
  for (std::size_t r = 0; r < P; ++r) {
    if (!leave[r].empty()) packRecords(ps, leave[r], send[r]);
    count += leave[r].size();
    bytesSent_ += send[r].size();
  }
  if (count) ps.eraseFlagged(gone);
  migrated_ += count;
  const auto recv = comm_.exchange(send);
  for (std::size_t r = 0; r < P; ++r)
    if (!recv[r].empty()) unpackRecords(ps, recv[r]);
}

void MpiGhostExchange::rebuild(ParticleStore& ps, double width) {
  Stopwatch w{seconds_};
  ps.dropGhosts();
  maybeRebalance(ps);
  migrate(ps);
  // Export lists: owned particles within `width` of another subdomain (box distance).
  const std::size_t P = std::size_t(comm_.size()), n = ps.size();
  const int me = comm_.rank(), dim = sub_.dimension;
  const Box& mine = sub_.boxes[std::size_t(me)];
  const double w2 = width * width;
  sendIdx_.assign(P, {});
  for (std::size_t i = 0; i < n; ++i) {
    const double x = ps.x[i], y = ps.y[i], z = ps.z[i];
    // Deep inside its own box: no other box within reach.
    bool interior = x - mine.lower[0] >= width && mine.upper[0] - x >= width && z - mine.lower[2] >= width &&
                    mine.upper[2] - z >= width;
    if (dim == 3) interior = interior && y - mine.lower[1] >= width && mine.upper[1] - y >= width;
    if (interior) continue;
    for (std::size_t r = 0; r < P; ++r)
      if (int(r) != me && sub_.boxes[r].distance2(x, y, z, dim) < w2) sendIdx_[r].push_back(std::uint32_t(i));
  }
  std::vector<std::vector<char>> send(P);
  for (std::size_t r = 0; r < P; ++r) {
    if (!sendIdx_[r].empty()) packRecords(ps, sendIdx_[r], send[r]);
    bytesSent_ += send[r].size();
  }
  const auto recv = comm_.exchange(send);
  recvIdx_.assign(P, {});
  for (std::size_t r = 0; r < P; ++r) {
    const std::size_t first = ps.size();
    const std::size_t k = recv[r].empty() ? 0 : unpackRecords(ps, recv[r]);
    for (std::size_t j = 0; j < k; ++j) recvIdx_[r].push_back(std::uint32_t(first + j));
    ps.ghosts += k;
  }
  ghosts_ = ps.ghosts;
}

void MpiGhostExchange::reorder(const std::vector<std::uint32_t>& order) {
  inverse_.resize(order.size());
  for (std::size_t i = 0; i < order.size(); ++i) inverse_[order[i]] = std::uint32_t(i);
  for (auto* lists : {&sendIdx_, &recvIdx_})
    for (auto& l : *lists)
      for (auto& i : l) i = inverse_[i];
}

template <class Pack, class Unpack>
void MpiGhostExchange::update(const ParticleStore& ps, Pack&& pack, Unpack&& unpack,
                              std::size_t bytesPerParticle) {
  Stopwatch w{seconds_};
  if (ps.ghosts != ghosts_)
    throw FatalError("MpiGhostExchange: the store's ghosts (" + std::to_string(ps.ghosts) +
                     ") are not those of the halo plan (" + std::to_string(ghosts_) + "): rebuild first");
  const std::size_t P = std::size_t(comm_.size());
  std::vector<std::vector<char>> send(P);
  std::vector<std::uint64_t> expected(P, 0);
  for (std::size_t r = 0; r < P; ++r) {
    if (!sendIdx_[r].empty()) pack(sendIdx_[r], send[r]);
    bytesSent_ += send[r].size();
    expected[r] = recvIdx_[r].size() * bytesPerParticle;
  }
  const auto recv = comm_.exchange(send, &expected);
  for (std::size_t r = 0; r < P; ++r)
    if (!recvIdx_[r].empty()) unpack(recvIdx_[r], recv[r].data());
}

void MpiGhostExchange::updateKinematics(ParticleStore& ps) {
  if (comm_.size() == 1) return;
  update(
      ps,
      [&](const auto& idx, auto& out) {
        packFields(idx, out, ps.x, ps.y, ps.z, ps.vx, ps.vy, ps.vz, ps.rho);
      },
      [&](const auto& idx, const char* in) {
        unpackFields(idx, in, ps.x, ps.y, ps.z, ps.vx, ps.vy, ps.vz, ps.rho);
      },
      3 * sizeof(double) + 4 * sizeof(real));
}

void MpiGhostExchange::updatePressure(ParticleStore& ps) {
  if (comm_.size() == 1) return;
  update(
      ps, [&](const auto& idx, auto& out) { packFields(idx, out, ps.p, ps.rho); },
      [&](const auto& idx, const char* in) { unpackFields(idx, in, ps.p, ps.rho); }, 2 * sizeof(real));
}

}  // namespace sph
