// SIGINT and SIGTERM during a run: the signal only sets a flag, which the
// time loop reads between steps; the run then stops after the step in
// progress, writes the state it reached (VTU, history, PVD) and exits with
// status 128 + the signal's number, leaving complete files and no
// temporaries. A second signal stops the process at once (the handler is
// reset to the default by the first).
#pragma once

#include <stdexcept>
#include <string>

namespace mmale {

/// Thrown by run_case after it wrote the state of an interrupted run.
class Interrupted : public std::runtime_error {
 public:
  Interrupted(const std::string& message, int signal) : std::runtime_error(message), signal_(signal) {}
  int signal() const noexcept { return signal_; }

 private:
  int signal_;
};

/// Installs the handlers for its lifetime (the previous ones come back at
/// destruction). One at a time.
class InterruptionGuard {
 public:
  InterruptionGuard();
  ~InterruptionGuard();
  InterruptionGuard(const InterruptionGuard&) = delete;
  InterruptionGuard& operator=(const InterruptionGuard&) = delete;
};

/// The signal received since the guard was installed (SIGINT or SIGTERM),
/// 0 if none.
int interruption_signal();

/// "SIGINT" or "SIGTERM".
const char* signal_name(int signal);

}  // namespace mmale
