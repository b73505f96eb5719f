#pragma once
// The processes of a run (DESIGN §6): Open MPI's MPI_COMM_WORLD under `-parallel`, or a lone
// process without MPI at all (serial programs, unit tests). The collective calls below are the
// only ones the code uses, so a serial Communicator answers them locally.
#include <cstdint>
#include <vector>

namespace sph {

class Communicator {
 public:
  // A single process; no MPI call is made.
  Communicator() = default;
  // MPI_COMM_WORLD (MPI must be initialised: MpiSession).
  static Communicator world();

  int rank() const { return rank_; }
  int size() const { return size_; }
  bool parallel() const { return parallel_; }
  bool master() const { return rank_ == 0; }

  void maxAll(double* v, int n) const;
  void minAll(double* v, int n) const;
  void sumAll(double* v, int n) const;
  void sumAll(std::uint64_t* v, int n) const;
  double max(double v) const { return maxAll(&v, 1), v; }
  double min(double v) const { return minAll(&v, 1), v; }
  std::uint64_t sum(std::uint64_t v) const { return sumAll(&v, 1), v; }
  // Element r of the result is `v` of process r.
  std::vector<std::uint64_t> allGather(std::uint64_t v) const;
  // Every process's `v`, concatenated in process order (the same on all).
  std::vector<double> allGatherv(const std::vector<double>& v) const;
  void barrier() const;

  // Sparse exchange of byte buffers: send[r] goes to process r (empty: nothing); returns what
  // each process sent here. `expected[r]` gives the byte count coming from r when the caller
  // knows it (a halo plan), or is empty (the counts are exchanged first: migration).
  std::vector<std::vector<char>> exchange(const std::vector<std::vector<char>>& send,
                                          const std::vector<std::uint64_t>* expected = nullptr) const;

  // Stops every process (after the caller printed why): MPI_Abort under MPI.
  [[noreturn]] void abort(int code) const;

 private:
  int rank_ = 0, size_ = 1;
  bool parallel_ = false;
};

// MPI_Init_thread (funneled: OpenMP threads never call MPI) and MPI_Finalize, for the length
// of a program run with -parallel.
class MpiSession {
 public:
  MpiSession(int& argc, char**& argv);
  ~MpiSession();
  MpiSession(const MpiSession&) = delete;
  MpiSession& operator=(const MpiSession&) = delete;
  static bool active();
};

}  // namespace sph
