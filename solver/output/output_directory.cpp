#include "output/output_directory.hpp"

#include <fcntl.h>
#include <sys/file.h>
#include <unistd.h>

#include <algorithm>
#include <cctype>
#include <cerrno>
#include <cstring>
#include <filesystem>
#include <stdexcept>

#include "output/atomic_file.hpp"

namespace mmale {
namespace {

namespace fs = std::filesystem;

/// The number NNNN of a result file STEM_NNNN.vtu or
/// STEM_interfaces_NNNN.vtp (result_files.hpp); -1 for other files.
long result_number(const std::string& name, const std::string& stem) {
  const auto numbered = [&](const std::string& prefix, const std::string& extension) -> long {
    if (name.size() < prefix.size() + 4 + extension.size()) return -1;  // at least four digits
    if (name.size() > prefix.size() + 9 + extension.size()) return -1;  // more than a run writes
    if (!name.starts_with(prefix) || !name.ends_with(extension)) return -1;
    const auto digits = name.substr(prefix.size(), name.size() - prefix.size() - extension.size());
    if (!std::all_of(digits.begin(), digits.end(), [](unsigned char c) { return std::isdigit(c) != 0; })) return -1;
    return std::stol(digits);
  };
  const long vtu = numbered(stem + "_", ".vtu");
  return vtu >= 0 ? vtu : numbered(stem + "_interfaces_", ".vtp");
}

}  // namespace

OutputDirectory::OutputDirectory(const std::string& path, const std::string& stem, int kept_outputs) {
  std::error_code error;
  fs::create_directories(path, error);
  if (error) throw std::runtime_error("cannot create the output directory '" + path + "': " + error.message());
  const std::string lock_path = (fs::path(path) / ".mmale.lock").string();
  lock_ = ::open(lock_path.c_str(), O_RDWR | O_CREAT | O_CLOEXEC, 0644);
  if (lock_ < 0) throw std::runtime_error("cannot open '" + lock_path + "': " + std::strerror(errno));
  if (::flock(lock_, LOCK_EX | LOCK_NB) != 0) {
    const int reason = errno;
    ::close(lock_);
    lock_ = -1;
    throw std::runtime_error(reason == EWOULDBLOCK
                                 ? "another run is writing into '" + path + "' (it holds " + lock_path +
                                       "); give this run another --output directory"
                                 : "cannot lock '" + lock_path + "': " + std::strerror(reason));
  }
  try {
    remove_earlier_results(path, stem, kept_outputs);
  } catch (...) {
    ::close(lock_);
    throw;
  }
}

void OutputDirectory::remove_earlier_results(const std::string& path, const std::string& stem, int kept_outputs) {
  std::error_code error;
  fs::directory_iterator entries(path, error);
  if (error) throw std::runtime_error("cannot list the output directory '" + path + "': " + error.message());
  for (; entries != fs::directory_iterator(); entries.increment(error)) {
    if (error) throw std::runtime_error("cannot list the output directory '" + path + "': " + error.message());
    const fs::path file = entries->path();
    const std::string name = file.filename().string();
    std::error_code type_error;
    const long number = result_number(name, stem);
    if (!entries->is_regular_file(type_error) || !(number >= kept_outputs || name.ends_with(partial_suffix)))
      continue;
    std::error_code remove_error;
    if (!fs::remove(file, remove_error)) {
      throw std::runtime_error("cannot remove '" + file.string() + "', left by an earlier run: " +
                               remove_error.message());
    }
    ++removed_;
  }
  if (error) throw std::runtime_error("cannot list the output directory '" + path + "': " + error.message());
}

OutputDirectory::~OutputDirectory() {
  if (lock_ >= 0) ::close(lock_);  // releases the flock
}

}  // namespace mmale
