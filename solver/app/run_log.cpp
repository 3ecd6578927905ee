#include "app/run_log.hpp"

#include <cmath>
#include <ctime>
#include <stdexcept>

namespace mmale {

RunLog::RunLog(bool terminal, bool quiet) : terminal_(terminal), quiet_(quiet) {}

void RunLog::open_file(const std::string& path, bool append) {
  file_.open(path, std::ios::out | (append ? std::ios::app : std::ios::trunc));
  if (!file_) throw std::runtime_error("cannot open the log file '" + path + "'");
}

double RunLog::elapsed_seconds() const {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - start_).count();
}

void RunLog::to_file(const std::string& message) {
  if (!file_.is_open()) return;
  char stamp[32];
  std::snprintf(stamp, sizeof stamp, "[%9.2f s] ", elapsed_seconds());
  file_ << stamp << message << '\n';
  file_.flush();
}

void RunLog::end_progress_line() {
  if (progress_pending_) std::fputs("\n", stdout);
  progress_pending_ = false;
}

void RunLog::info(const std::string& message) {
  to_file(message);
  if (quiet_) return;
  end_progress_line();
  std::printf("%s\n", message.c_str());
  std::fflush(stdout);
}

void RunLog::progress(const std::string& message) {
  to_file(message);
  if (quiet_) return;
  if (terminal_) {
    std::printf("\r%s\033[K", message.c_str());  // rewrite the line in place, clear its rest
    progress_pending_ = true;
  } else {
    std::printf("%s\n", message.c_str());
  }
  std::fflush(stdout);
}

void RunLog::error(const std::string& message) {
  to_file("error: " + message);
  end_progress_line();
  std::fflush(stdout);
  std::fprintf(stderr, "mmale: error: %s\n", message.c_str());
}

std::string utc_timestamp() {
  const std::time_t now = std::time(nullptr);
  std::tm utc{};
  gmtime_r(&now, &utc);
  char text[32];
  std::strftime(text, sizeof text, "%Y-%m-%dT%H:%M:%SZ", &utc);
  return text;
}

std::string format_duration(double seconds) {
  char text[64];
  if (!std::isfinite(seconds) || seconds < 0.0) return "?";
  if (seconds < 60.0) {
    std::snprintf(text, sizeof text, "%.1f s", seconds);
  } else if (seconds < 3600.0) {
    const long s = std::lround(seconds);
    std::snprintf(text, sizeof text, "%ld min %02ld s", s / 60, s % 60);
  } else {
    const long m = std::lround(seconds / 60.0);
    std::snprintf(text, sizeof text, "%ld h %02ld min", m / 60, m % 60);
  }
  return text;
}

double estimated_seconds_left(double elapsed, double done, double total) {
  if (!(done > 0.0) || !(total > 0.0)) return -1.0;
  return elapsed * std::max(0.0, total - done) / done;
}

}  // namespace mmale
