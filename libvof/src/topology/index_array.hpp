// Compact storage of one array of mesh indices (node or element numbers,
// CSR offsets). Entries take 4 bytes when every value the array will hold
// fits in int32_t, else 8 bytes; the width is chosen once, at construction,
// from the largest value the caller announces. Values may be negative (the
// VOF_NO_ELEMENT / VOF_HALO_FRONTIER markers) down to INT32_MIN.
#pragma once

#include <cstddef>
#include <cstdint>
#include <limits>
#include <vector>

namespace vof {

class IndexArray {
 public:
  IndexArray() = default;

  /// `size` zero entries able to hold values in [INT32_MIN, max_value].
  IndexArray(std::size_t size, std::int64_t max_value)
      : wide_(max_value > std::numeric_limits<std::int32_t>::max()) {
    if (wide_) {
      wide_values_.assign(size, 0);
    } else {
      narrow_values_.assign(size, 0);
    }
  }

  std::int64_t operator[](std::size_t i) const noexcept {
    return wide_ ? wide_values_[i] : narrow_values_[i];
  }

  /// Stores value, which must lie in the range announced at construction.
  void set(std::size_t i, std::int64_t value) noexcept {
    if (wide_) {
      wide_values_[i] = value;
    } else {
      narrow_values_[i] = static_cast<std::int32_t>(value);
    }
  }

  std::size_t size() const noexcept { return wide_ ? wide_values_.size() : narrow_values_.size(); }

  /// True if the entries take 8 bytes.
  bool wide() const noexcept { return wide_; }

  /// Heap bytes held.
  std::size_t memory_bytes() const noexcept {
    return wide_values_.capacity() * sizeof(std::int64_t) +
           narrow_values_.capacity() * sizeof(std::int32_t);
  }

 private:
  bool wide_ = false;
  std::vector<std::int32_t> narrow_values_;
  std::vector<std::int64_t> wide_values_;
};

/// Read-only view of the entries [first, first + count) of an IndexArray,
/// usable in range-for loops.
class IndexRange {
 public:
  class Iterator {
   public:
    Iterator(const IndexArray* array, std::size_t i) : array_(array), i_(i) {}
    std::int64_t operator*() const noexcept { return (*array_)[i_]; }
    Iterator& operator++() noexcept {
      ++i_;
      return *this;
    }
    bool operator==(const Iterator& other) const noexcept { return i_ == other.i_; }

   private:
    const IndexArray* array_;
    std::size_t i_;
  };

  IndexRange(const IndexArray& array, std::size_t first, std::size_t count)
      : array_(&array), first_(first), count_(count) {}

  std::size_t size() const noexcept { return count_; }
  std::int64_t operator[](std::size_t i) const noexcept { return (*array_)[first_ + i]; }
  Iterator begin() const noexcept { return {array_, first_}; }
  Iterator end() const noexcept { return {array_, first_ + count_}; }

 private:
  const IndexArray* array_;
  std::size_t first_;
  std::size_t count_;
};

}  // namespace vof
