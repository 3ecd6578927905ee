// A flat binary record: unsigned integers, doubles (their IEEE-754 bits, so
// a value read back is the value written, bit for bit), text and arrays,
// in the machine's byte order, with an FNV-1a checksum over the whole. The
// reader checks every length against what is left and names the item it
// was reading when a record is truncated or corrupt.
#pragma once

#include <cstdint>
#include <string>
#include <string_view>
#include <vector>

namespace mmale {

/// FNV-1a, 64 bits (Fowler, Noll, Vo): a checksum, not a cryptographic hash.
std::uint64_t fnv1a(std::string_view bytes, std::uint64_t hash = 0xcbf29ce484222325ULL);

class BinaryWriter {
 public:
  void u64(std::uint64_t value);
  void i64(std::int64_t value) { u64(static_cast<std::uint64_t>(value)); }
  void f64(double value);
  void text(std::string_view value);
  void doubles(const std::vector<double>& values);
  void integers(const std::vector<int>& values);
  /// The record with its checksum appended.
  std::string sealed() const;

 private:
  std::string bytes_;
};

class BinaryReader {
 public:
  /// `bytes` as written by BinaryWriter::sealed(); `source` names it in
  /// messages. Throws std::runtime_error if the checksum does not match.
  BinaryReader(std::string bytes, std::string source);
  std::uint64_t u64(const char* what);
  std::int64_t i64(const char* what) { return static_cast<std::int64_t>(u64(what)); }
  double f64(const char* what);
  std::string text(const char* what);
  std::vector<double> doubles(const char* what);
  std::vector<int> integers(const char* what);
  /// Throws unless every byte before the checksum was read.
  void expect_end() const;

 private:
  /// The next n bytes; throws naming `what` if fewer are left.
  std::string_view take(std::size_t n, const char* what);
  /// An element count, at most what the rest of the record can hold.
  std::size_t count(std::size_t element_size, const char* what);

  std::string bytes_, source_;
  std::size_t position_ = 0, end_ = 0;
};

}  // namespace mmale
