#pragma once
// SIGINT (Ctrl-C) and SIGTERM ask the solver to write the current state and stop cleanly.
namespace sph {
void installStopHandlers();
bool stopRequested();
const char* stopSignalName();  // "SIGINT", "SIGTERM" or ""
}  // namespace sph
