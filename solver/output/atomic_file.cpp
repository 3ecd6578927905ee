#include "output/atomic_file.hpp"

#include <fcntl.h>
#include <unistd.h>

#include <atomic>
#include <cerrno>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <stdexcept>

namespace mmale {
namespace {

namespace fs = std::filesystem;

std::runtime_error failure(const std::string& path, const std::string& what) {
  return std::runtime_error("cannot write '" + path + "': " + what);
}

/// Writes `file` (PATH itself, or its temporary) through `write`.
void write_to(const fs::path& file, const std::string& path, const std::function<void(std::ostream&)>& write) {
  std::ofstream out(file);
  if (!out) throw failure(path, "cannot open '" + file.string() + "' (" + std::strerror(errno) + ")");
  write(out);
  out.flush();
  if (!out) throw failure(path, "the write failed (" + std::string(std::strerror(errno)) + ")");
}

/// Flushes the written file to the disk before the rename makes it visible.
void sync_to_disk(const fs::path& file, const std::string& path) {
  const int fd = ::open(file.c_str(), O_RDONLY | O_CLOEXEC);
  if (fd < 0) throw failure(path, "cannot reopen the temporary (" + std::string(std::strerror(errno)) + ")");
  const int status = ::fsync(fd);
  const int error = errno;
  ::close(fd);
  if (status != 0) throw failure(path, "fsync failed (" + std::string(std::strerror(error)) + ")");
}

}  // namespace

void write_file_atomically(const std::string& path, const std::function<void(std::ostream&)>& write) {
  std::error_code error;  // status() reports a missing file through it: not an error here
  fs::path target(path);
  if (fs::is_symlink(fs::symlink_status(target, error))) {
    target = fs::weakly_canonical(target, error);
    if (error) throw failure(path, "cannot follow the link: " + error.message());
  }
  const fs::file_status status = fs::status(target, error);
  if (fs::is_directory(status)) throw failure(path, "it is a directory");
  if (fs::exists(status) && !fs::is_regular_file(status)) {  // a device or a FIFO: in place, no rename
    write_to(target, path, write);
    return;
  }
  const fs::path directory = target.has_parent_path() ? target.parent_path() : fs::path(".");
  if (!fs::is_directory(directory, error)) throw failure(path, "the directory '" + directory.string() + "' does not exist");

  static std::atomic<unsigned long> counter{0};
  const fs::path temporary =
      target.string() + "." + std::to_string(::getpid()) + "-" + std::to_string(counter++) + partial_suffix;
  try {
    write_to(temporary, path, write);
    sync_to_disk(temporary, path);
    fs::rename(temporary, target, error);
    if (error) throw failure(path, "cannot rename '" + temporary.string() + "' to it: " + error.message());
  } catch (...) {
    fs::remove(temporary, error);
    throw;
  }
}

}  // namespace mmale
