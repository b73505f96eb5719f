#include "StopSignal.hpp"

#include <csignal>

namespace sph {
namespace {
volatile std::sig_atomic_t received = 0;
extern "C" void onStop(int sig) { received = sig; }
}  // namespace

void installStopHandlers() {
  struct sigaction sa {};
  sa.sa_handler = onStop;
  sigemptyset(&sa.sa_mask);
  sigaction(SIGINT, &sa, nullptr);
  sigaction(SIGTERM, &sa, nullptr);
}
bool stopRequested() { return received != 0; }
const char* stopSignalName() { return received == SIGINT ? "SIGINT" : received == SIGTERM ? "SIGTERM" : ""; }
}  // namespace sph
