// The command line of mmale:
//   mmale CASE.toml [--output DIR] [--quiet] [--restart FILE]   run a case
//   mmale --check CASE.toml                    validate a case only
//   mmale --help | --version
#pragma once

#include <stdexcept>
#include <string>

namespace mmale {

class UsageError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

struct CommandLine {
  enum class Mode { run, check, help, version };
  Mode mode = Mode::run;
  std::string case_path;
  std::string output_dir;  ///< default: the case file's stem in the working directory, "<stem>.out"
  bool quiet = false;
  std::string restart;  ///< a checkpoint to continue from ("": start at t = 0)
};

/// Throws UsageError on unknown options, a missing case file argument or
/// missing option values.
CommandLine parse_command_line(int argc, const char* const* argv);

const char* usage_text();

}  // namespace mmale
