#include "output/binary_record.hpp"

#include <cstring>
#include <limits>
#include <stdexcept>

namespace mmale {

std::uint64_t fnv1a(std::string_view bytes, std::uint64_t hash) {
  for (const char c : bytes) {
    hash ^= static_cast<unsigned char>(c);
    hash *= 0x100000001b3ULL;
  }
  return hash;
}

void BinaryWriter::u64(std::uint64_t value) {
  char raw[sizeof value];
  std::memcpy(raw, &value, sizeof value);
  bytes_.append(raw, sizeof value);
}

void BinaryWriter::f64(double value) {
  std::uint64_t bits;
  std::memcpy(&bits, &value, sizeof bits);
  u64(bits);
}

void BinaryWriter::text(std::string_view value) {
  u64(value.size());
  bytes_.append(value);
}

void BinaryWriter::doubles(const std::vector<double>& values) {
  u64(values.size());
  for (const double v : values) f64(v);
}

void BinaryWriter::integers(const std::vector<int>& values) {
  u64(values.size());
  for (const int v : values) i64(v);
}

std::string BinaryWriter::sealed() const {
  BinaryWriter checksum;
  checksum.u64(fnv1a(bytes_));
  return bytes_ + checksum.bytes_;
}

BinaryReader::BinaryReader(std::string bytes, std::string source) : bytes_(std::move(bytes)), source_(std::move(source)) {
  std::uint64_t stored = 0;
  if (bytes_.size() < sizeof stored) throw std::runtime_error(source_ + " is too short to be a checkpoint");
  end_ = bytes_.size() - sizeof stored;
  std::memcpy(&stored, bytes_.data() + end_, sizeof stored);
  if (stored != fnv1a(std::string_view(bytes_).substr(0, end_)))
    throw std::runtime_error(source_ + " is corrupt or truncated (its checksum does not match its content)");
}

std::string_view BinaryReader::take(std::size_t n, const char* what) {
  if (n > end_ - position_) {
    throw std::runtime_error(source_ + " ends inside " + what + " (byte " + std::to_string(position_) + " of " +
                             std::to_string(end_) + ")");
  }
  const std::string_view part = std::string_view(bytes_).substr(position_, n);
  position_ += n;
  return part;
}

std::uint64_t BinaryReader::u64(const char* what) {
  std::uint64_t value;
  std::memcpy(&value, take(sizeof value, what).data(), sizeof value);
  return value;
}

double BinaryReader::f64(const char* what) {
  const std::uint64_t bits = u64(what);
  double value;
  std::memcpy(&value, &bits, sizeof value);
  return value;
}

std::size_t BinaryReader::count(std::size_t element_size, const char* what) {
  const std::uint64_t n = u64(what);
  if (n > (end_ - position_) / element_size) {
    throw std::runtime_error(source_ + ": " + what + " claims " + std::to_string(n) + " entries, more than the " +
                             std::to_string(end_ - position_) + " bytes left hold");
  }
  return static_cast<std::size_t>(n);
}

std::string BinaryReader::text(const char* what) { return std::string(take(count(1, what), what)); }

std::vector<double> BinaryReader::doubles(const char* what) {
  std::vector<double> values(count(sizeof(double), what));
  for (double& v : values) v = f64(what);
  return values;
}

std::vector<int> BinaryReader::integers(const char* what) {
  std::vector<int> values(count(sizeof(std::int64_t), what));
  for (int& v : values) {
    const std::int64_t wide = i64(what);
    if (wide < std::numeric_limits<int>::min() || wide > std::numeric_limits<int>::max())
      throw std::runtime_error(source_ + ": " + what + " out of range");
    v = static_cast<int>(wide);
  }
  return values;
}

void BinaryReader::expect_end() const {
  if (position_ != end_) {
    throw std::runtime_error(source_ + " has " + std::to_string(end_ - position_) +
                             " bytes more than its content (another format version?)");
  }
}

}  // namespace mmale
