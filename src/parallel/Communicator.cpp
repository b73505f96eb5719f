#include "parallel/Communicator.hpp"

#include <mpi.h>

#include <cstdlib>
#include <limits>

#include "core/Error.hpp"

namespace sph {

namespace {
bool sessionActive = false;

void check(int rc, const char* what) {
  if (rc != MPI_SUCCESS) throw FatalError(std::string("MPI call failed: ") + what);
}

int toInt(std::size_t n) {
  if (n > std::size_t(std::numeric_limits<int>::max()))
    throw FatalError("Communicator: a message of more than 2 GiB; use more processes");
  return int(n);
}
}  // namespace

Communicator Communicator::world() {
  if (!sessionActive) throw FatalError("Communicator::world: MPI is not initialised (-parallel)");
  Communicator c;
  MPI_Comm_rank(MPI_COMM_WORLD, &c.rank_);
  MPI_Comm_size(MPI_COMM_WORLD, &c.size_);
  c.parallel_ = true;
  return c;
}

void Communicator::maxAll(double* v, int n) const {
  if (parallel_) check(MPI_Allreduce(MPI_IN_PLACE, v, n, MPI_DOUBLE, MPI_MAX, MPI_COMM_WORLD), "max");
}
void Communicator::minAll(double* v, int n) const {
  if (parallel_) check(MPI_Allreduce(MPI_IN_PLACE, v, n, MPI_DOUBLE, MPI_MIN, MPI_COMM_WORLD), "min");
}
void Communicator::sumAll(double* v, int n) const {
  if (parallel_) check(MPI_Allreduce(MPI_IN_PLACE, v, n, MPI_DOUBLE, MPI_SUM, MPI_COMM_WORLD), "sum");
}
void Communicator::sumAll(std::uint64_t* v, int n) const {
  if (parallel_) check(MPI_Allreduce(MPI_IN_PLACE, v, n, MPI_UINT64_T, MPI_SUM, MPI_COMM_WORLD), "sum");
}

std::vector<std::uint64_t> Communicator::allGather(std::uint64_t v) const {
  std::vector<std::uint64_t> all(std::size_t(size_), v);
  if (parallel_)
    check(MPI_Allgather(&v, 1, MPI_UINT64_T, all.data(), 1, MPI_UINT64_T, MPI_COMM_WORLD), "allgather");
  return all;
}

std::vector<double> Communicator::allGatherv(const std::vector<double>& v) const {
  if (!parallel_) return v;
  const auto counts64 = allGather(v.size());
  std::vector<int> counts(counts64.size()), displs(counts64.size(), 0);
  std::size_t total = 0;
  for (std::size_t r = 0; r < counts64.size(); ++r) {
    counts[r] = toInt(counts64[r]);
    displs[r] = toInt(total);
    total += counts64[r];
  }
  std::vector<double> all(total);
  check(MPI_Allgatherv(v.data(), toInt(v.size()), MPI_DOUBLE, all.data(), counts.data(), displs.data(),
                       MPI_DOUBLE, MPI_COMM_WORLD),
        "allgatherv");
  return all;
}

void Communicator::barrier() const {
  if (parallel_) MPI_Barrier(MPI_COMM_WORLD);
}

std::vector<std::vector<char>> Communicator::exchange(const std::vector<std::vector<char>>& send,
                                                      const std::vector<std::uint64_t>* expected) const {
  const std::size_t P = std::size_t(size_);
  std::vector<std::vector<char>> recv(P);
  if (!parallel_) {
    if (!send.empty()) recv[0] = send[0];
    return recv;
  }
  std::vector<std::uint64_t> counts(P, 0);
  if (expected) {
    counts = *expected;
  } else {
    std::vector<std::uint64_t> mine(P, 0);
    for (std::size_t r = 0; r < P && r < send.size(); ++r) mine[r] = send[r].size();
    check(MPI_Alltoall(mine.data(), 1, MPI_UINT64_T, counts.data(), 1, MPI_UINT64_T, MPI_COMM_WORLD),
          "alltoall");
  }
  std::vector<MPI_Request> req;
  req.reserve(2 * P);
  for (std::size_t r = 0; r < P; ++r) {
    if (!counts[r]) continue;
    recv[r].resize(counts[r]);
    req.emplace_back();
    check(MPI_Irecv(recv[r].data(), toInt(counts[r]), MPI_BYTE, int(r), 7, MPI_COMM_WORLD, &req.back()),
          "irecv");
  }
  for (std::size_t r = 0; r < P && r < send.size(); ++r) {
    if (send[r].empty()) continue;
    req.emplace_back();
    check(MPI_Isend(send[r].data(), toInt(send[r].size()), MPI_BYTE, int(r), 7, MPI_COMM_WORLD, &req.back()),
          "isend");
  }
  check(MPI_Waitall(int(req.size()), req.data(), MPI_STATUSES_IGNORE), "waitall");
  return recv;
}

void Communicator::abort(int code) const {
  if (parallel_) MPI_Abort(MPI_COMM_WORLD, code);
  std::exit(code);
}

MpiSession::MpiSession(int& argc, char**& argv) {
  int provided = 0;
  if (MPI_Init_thread(&argc, &argv, MPI_THREAD_FUNNELED, &provided) != MPI_SUCCESS)
    throw FatalError("MPI_Init_thread failed");
  sessionActive = true;
}

MpiSession::~MpiSession() {
  sessionActive = false;
  MPI_Finalize();
}

bool MpiSession::active() { return sessionActive; }

}  // namespace sph
