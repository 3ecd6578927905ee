// The run's log: messages to the console and to DIR/mmale.log. On a
// terminal the per-step progress is one line rewritten in place; otherwise
// (a pipe, a file, a batch job) each progress message is a plain line.
// --quiet keeps the console to errors; the log file always gets everything.
#pragma once

#include <chrono>
#include <cstdio>
#include <fstream>
#include <string>

namespace mmale {

class RunLog {
 public:
  /// `terminal`: stdout is a terminal (isatty); `quiet`: console errors only.
  RunLog(bool terminal, bool quiet);
  /// Starts the log file (`append`: after what it holds, for a restart);
  /// throws std::runtime_error if it cannot be opened.
  void open_file(const std::string& path, bool append = false);
  void info(const std::string& message);
  void progress(const std::string& message);
  void error(const std::string& message);
  double elapsed_seconds() const;

 private:
  void end_progress_line();
  void to_file(const std::string& message);

  bool terminal_, quiet_;
  bool progress_pending_ = false;
  std::ofstream file_;
  std::chrono::steady_clock::time_point start_ = std::chrono::steady_clock::now();
};

/// "3.2 s", "4 min 05 s", "2 h 03 min".
std::string format_duration(double seconds);

/// The wall-clock time now, UTC, ISO 8601: "2026-12-22T13:22:43Z".
std::string utc_timestamp();

/// Estimated wall time left after `elapsed` seconds for simulated time
/// done = t - t0 of total = t_end - t0 (linear extrapolation); negative if
/// unknown (nothing done yet).
double estimated_seconds_left(double elapsed, double done, double total);

}  // namespace mmale
