#include "parallel/HaloExchange.hpp"

#include <algorithm>
#include <cmath>
#include <cstring>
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

HaloExchange::HaloExchange(const Communicator& comm, Subdomains boxes, const DecompositionSettings& s,
                           std::unique_ptr<DecompositionMethod> method, const Periodicity& periodic)
    : comm_(comm),
      sub_(std::move(boxes)),
      settings_(s),
      method_(std::move(method)),
      periodic_(periodic),
      shifts_(periodic.shifts()) {
  if (sub_.size() != comm_.size())
    throw FatalError("The case is decomposed into " + std::to_string(sub_.size()) +
                     " subdomains but runs on " + std::to_string(comm_.size()) +
                     " processes: run decomposeCase again or mpirun -np " + std::to_string(sub_.size()));
}

void HaloExchange::maxAll(double* v, int n) {
  Stopwatch w{seconds_};
  comm_.maxAll(v, n);
}

std::uint64_t HaloExchange::sumAll(std::uint64_t v) {
  Stopwatch w{seconds_};
  return comm_.sum(v);
}

void HaloExchange::maybeRebalance(ParticleStore& ps) {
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

void HaloExchange::migrate(ParticleStore& ps) {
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

Box HaloExchange::clipped(int r) const {
  Box b = sub_.boxes[std::size_t(r)];
  for (int d = 0; d < 3; ++d)
    if (periodic_.on[std::size_t(d)]) {
      b.lower[d] = std::max(b.lower[d], periodic_.lower[d]);
      b.upper[d] = std::min(b.upper[d], periodic_.upper[d]);
    }
  return b;
}

void HaloExchange::shiftPositions(std::size_t r, char* data, std::size_t rb) const {
  const auto& sh = sendShift_[r];
  const std::size_t n = sh.size();
  for (std::size_t k = 0; k < n; ++k) {
    if (sh[k] == 0) continue;
    const Vec3& s = shifts_[sh[k]];
    for (int d = 0; d < 3; ++d) {
      char* at = rb ? data + k * rb + std::size_t(d) * sizeof(double)
                    : data + (std::size_t(d) * n + k) * sizeof(double);
      double v;
      std::memcpy(&v, at, sizeof v);
      v += s[d];
      std::memcpy(at, &v, sizeof v);
    }
  }
}

void HaloExchange::rebuild(ParticleStore& ps, double width) {
  Stopwatch w{seconds_};
  ps.dropGhosts();
  if (periodic_.any())
    for (std::size_t i = 0; i < ps.size(); ++i) periodic_.wrap(ps.x[i], ps.y[i], ps.z[i]);
  maybeRebalance(ps);
  migrate(ps);
  // Export lists: owned particles (or their periodic images) within `width` of a subdomain
  // other than the particle itself (box distance).
  const std::size_t P = std::size_t(comm_.size()), n = ps.size();
  const int me = comm_.rank(), dim = sub_.dimension;
  std::vector<Box> boxes;
  for (int r = 0; r < comm_.size(); ++r) boxes.push_back(clipped(r));
  const Box& mine = boxes[std::size_t(me)];
  const double w2 = width * width;
  sendIdx_.assign(P, {});
  sendShift_.assign(P, {});
  for (std::size_t i = 0; i < n; ++i) {
    const double x = ps.x[i], y = ps.y[i], z = ps.z[i];
    // Deep inside its own box: no other box (or image) within reach.
    bool interior = x - mine.lower[0] >= width && mine.upper[0] - x >= width && z - mine.lower[2] >= width &&
                    mine.upper[2] - z >= width;
    if (dim == 3) interior = interior && y - mine.lower[1] >= width && mine.upper[1] - y >= width;
    if (interior) continue;
    for (std::size_t s = 0; s < shifts_.size(); ++s) {
      const Vec3& sh = shifts_[s];
      for (std::size_t r = 0; r < P; ++r)
        if ((s != 0 || int(r) != me) && boxes[r].distance2(x + sh[0], y + sh[1], z + sh[2], dim) < w2) {
          sendIdx_[r].push_back(std::uint32_t(i));
          sendShift_[r].push_back(std::uint8_t(s));
        }
    }
  }
  std::vector<std::vector<char>> send(P);
  for (std::size_t r = 0; r < P; ++r) {
    if (!sendIdx_[r].empty()) {
      packRecords(ps, sendIdx_[r], send[r]);
      shiftPositions(r, send[r].data(), recordBytes(ps));
    }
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

void HaloExchange::reorder(const std::vector<std::uint32_t>& order) {
  inverse_.resize(order.size());
  for (std::size_t i = 0; i < order.size(); ++i) inverse_[order[i]] = std::uint32_t(i);
  for (auto* lists : {&sendIdx_, &recvIdx_})
    for (auto& l : *lists)
      for (auto& i : l) i = inverse_[i];
}

template <class Pack, class Unpack>
void HaloExchange::update(const ParticleStore& ps, Pack&& pack, Unpack&& unpack,
                          std::size_t bytesPerParticle) {
  Stopwatch w{seconds_};
  if (ps.ghosts != ghosts_)
    throw FatalError("HaloExchange: the store's ghosts (" + std::to_string(ps.ghosts) +
                     ") are not those of the halo plan (" + std::to_string(ghosts_) + "): rebuild first");
  const std::size_t P = std::size_t(comm_.size());
  sendBuffers_.resize(P);  // kept between updates: no allocation once their sizes are reached
  expectedBytes_.assign(P, 0);
  for (std::size_t r = 0; r < P; ++r) {
    sendBuffers_[r].clear();
    if (!sendIdx_[r].empty()) pack(r, sendIdx_[r], sendBuffers_[r]);
    bytesSent_ += sendBuffers_[r].size();
    expectedBytes_[r] = recvIdx_[r].size() * bytesPerParticle;
  }
  const auto recv = comm_.exchange(sendBuffers_, &expectedBytes_);
  for (std::size_t r = 0; r < P; ++r)
    if (!recvIdx_[r].empty()) unpack(recvIdx_[r], recv[r].data());
}

void HaloExchange::updateKinematics(ParticleStore& ps) {
  update(
      ps,
      [&](std::size_t r, const auto& idx, auto& out) {
        packFields(idx, out, ps.x, ps.y, ps.z, ps.vx, ps.vy, ps.vz, ps.rho);
        if (shifts_.size() > 1) shiftPositions(r, out.data(), 0);  // periodic images
      },
      [&](const auto& idx, const char* in) {
        unpackFields(idx, in, ps.x, ps.y, ps.z, ps.vx, ps.vy, ps.vz, ps.rho);
      },
      3 * sizeof(double) + 4 * sizeof(real));
}

void HaloExchange::updateFields(ParticleStore& ps, const std::vector<std::vector<real>*>& fields) {
  if (fields.empty()) return;
  const std::size_t nf = fields.size();
  for (const auto* f : fields)
    if (f->size() != ps.size()) throw FatalError("HaloExchange::updateFields: a field of another length");
  update(
      ps,
      [&](std::size_t, const auto& idx, auto& out) {
        out.resize(idx.size() * nf * sizeof(real));
        real* d = reinterpret_cast<real*>(out.data());
        for (std::size_t f = 0; f < nf; ++f)
          for (std::size_t k = 0; k < idx.size(); ++k) d[f * idx.size() + k] = (*fields[f])[idx[k]];
      },
      [&](const auto& idx, const char* in) {
        for (std::size_t f = 0; f < nf; ++f)
          for (std::size_t k = 0; k < idx.size(); ++k)
            std::memcpy(&(*fields[f])[idx[k]], in + (f * idx.size() + k) * sizeof(real), sizeof(real));
      },
      nf * sizeof(real));
}

void HaloExchange::updatePressure(ParticleStore& ps) {
  update(
      ps, [&](std::size_t, const auto& idx, auto& out) { packFields(idx, out, ps.p, ps.rho); },
      [&](const auto& idx, const char* in) { unpackFields(idx, in, ps.p, ps.rho); }, 2 * sizeof(real));
}

}  // namespace sph
