#include "parallel/ParallelProgram.hpp"

#include <cstdio>
#include <cstring>
#include <iostream>

#include "core/ArgList.hpp"
#include "core/Error.hpp"

namespace sph {

bool wantsParallel(int argc, char** argv) {
  for (int i = 1; i < argc; ++i)
    if (std::strcmp(argv[i], "-parallel") == 0) return true;
  return false;
}

int runParallelProgram(const Communicator& comm, const std::function<int()>& body) {
  if (!comm.parallel() || comm.size() == 1) return runProgram(body);
  const std::string who =
      "[process " + std::to_string(comm.rank()) + " of " + std::to_string(comm.size()) + "] ";
  try {
    return body();
  } catch (const std::exception& e) {
    // One write, so that the processes' messages do not interleave.
    const std::string text = "\n--> FATAL ERROR " + who + "\n" + e.what() + "\n\nStopping all processes.\n\n";
    std::fwrite(text.data(), 1, text.size(), stderr);
    std::fflush(stderr);
    comm.abort(1);
  }
}

}  // namespace sph
