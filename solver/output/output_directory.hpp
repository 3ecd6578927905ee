// The output directory of a run: created if missing, locked for the run so
// that a second run writing into it is refused (an advisory flock on
// DIR/.mmale.lock, released when the process ends, also when it is killed),
// and cleared of what an earlier run of the same case left there that the
// new PVD would not list: its VTU/VTP files (STEM_NNNN.vtu,
// STEM_interfaces_NNNN.vtp; a restart keeps those its checkpoint lists)
// and the temporaries (*.partial) of a killed run. Other files are left
// alone.
#pragma once

#include <string>

namespace mmale {

class OutputDirectory {
 public:
  /// Throws std::runtime_error naming the directory if it cannot be created
  /// or locked (another run holds it) or an old file cannot be removed.
  /// Result files numbered below `kept_outputs` stay (a restart's).
  OutputDirectory(const std::string& path, const std::string& stem, int kept_outputs = 0);
  ~OutputDirectory();
  OutputDirectory(const OutputDirectory&) = delete;
  OutputDirectory& operator=(const OutputDirectory&) = delete;

  /// Files removed as left by an earlier run.
  int removed() const { return removed_; }

 private:
  void remove_earlier_results(const std::string& path, const std::string& stem, int kept_outputs);

  int lock_ = -1;
  int removed_ = 0;
};

}  // namespace mmale
