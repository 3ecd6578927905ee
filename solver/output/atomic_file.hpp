// Atomic file writes: the content goes to a temporary of a unique name in
// the same directory (PATH.<pid>-<n>.partial), is flushed to the disk, and
// the temporary is then renamed to PATH, so a reader (ParaView, a plot
// script) never sees a half-written file, an interrupted run leaves the
// previous version intact, and two writers never share a temporary.
#pragma once

#include <functional>
#include <ostream>
#include <string>

namespace mmale {

/// Writes PATH through `write`. A symbolic link at PATH is followed (the
/// file it names is replaced, the link kept); a PATH that exists and is not
/// a regular file (a device such as /dev/null, a FIFO) is written directly,
/// without the temporary; a directory is refused. The directory of PATH must
/// exist. Throws std::runtime_error naming PATH on any failure, after
/// removing the temporary.
void write_file_atomically(const std::string& path, const std::function<void(std::ostream&)>& write);

/// The suffix of the temporaries (an output directory's stale ones, left by
/// a killed run, end with it).
inline constexpr const char* partial_suffix = ".partial";

}  // namespace mmale
