// Checked access to one table of a TOML case file. Every getter names the
// key path and the source position (file:line:column) of the offending node
// in its error; reject_unknown_keys() turns every key that no getter read
// into an error, so a misspelt key is never silently ignored.
#pragma once

#include <array>
#include <cstdint>
#include <limits>
#include <memory>
#include <optional>
#include <set>
#include <string>
#include <string_view>
#include <vector>

#include <toml++/toml.h>

#include "case/case_error.hpp"
#include "model/problem.hpp"

namespace mmale {

class CaseTable {
 public:
  /// `path` is the key path of the table ("" for the root).
  CaseTable(const toml::table& table, std::string path, std::string file);

  const std::string& path() const { return path_; }
  const std::string& file() const { return file_; }
  bool contains(std::string_view key) const;

  /// Numbers: integers and floats are accepted; the value must be finite and
  /// in [min, max].
  double number(std::string_view key, double min = -inf, double max = inf) const;
  double number_or(std::string_view key, double fallback, double min = -inf, double max = inf) const;
  std::optional<double> optional_number(std::string_view key, double min = -inf, double max = inf) const;
  std::int64_t integer(std::string_view key, std::int64_t min, std::int64_t max) const;
  std::int64_t integer_or(std::string_view key, std::int64_t fallback, std::int64_t min, std::int64_t max) const;
  bool boolean_or(std::string_view key, bool fallback) const;
  std::string string(std::string_view key) const;
  std::string string_or(std::string_view key, std::string fallback) const;
  /// A string that must be one of `choices`.
  std::string choice(std::string_view key, const std::vector<std::string>& choices) const;
  std::string choice_or(std::string_view key, const std::vector<std::string>& choices, std::string fallback) const;
  /// An array of strings (empty if the key is absent); `error_at_item`
  /// gives errors at one of them.
  std::vector<std::string> strings_or_empty(std::string_view key) const;
  CaseError error_at_item(std::string_view key, std::size_t index, const std::string& message) const;
  /// An array of at least `min_size` finite numbers.
  std::vector<double> number_list(std::string_view key, std::size_t min_size) const;
  /// An array of exactly `size` finite numbers.
  std::vector<double> numbers(std::string_view key, std::size_t size) const;
  /// An array of [x, y] pairs (at least `min_points`).
  std::vector<std::array<double, 2>> points(std::string_view key, std::size_t min_points) const;
  /// A number (a constant) or an array of [t, value] pairs with strictly
  /// increasing t: a function of time.
  PiecewiseLinear function_of_time(std::string_view key) const;

  CaseTable table(std::string_view key) const;
  std::optional<CaseTable> optional_table(std::string_view key) const;
  /// An array of tables ([[key]]); empty if the key is absent.
  std::vector<CaseTable> array_of_tables(std::string_view key) const;
  /// The keys of a table whose keys are names chosen by the user
  /// ([materials.NAME]); all of them count as read.
  std::vector<std::string> keys() const;

  /// An error at the key's node (or at the table if the key is absent).
  CaseError error_at(std::string_view key, const std::string& message) const;
  /// "file:line:column: path" of the table, for messages.
  std::string location() const;
  /// An error at the table itself.
  CaseError error(const std::string& message) const;
  /// Throws for the first key of the table that no getter has read.
  void reject_unknown_keys() const;

  static constexpr double inf = std::numeric_limits<double>::infinity();

 private:
  const toml::node* use(std::string_view key) const;  // nullptr if absent
  const toml::node& require(std::string_view key) const;
  std::string key_path(std::string_view key) const;
  CaseError error_at_node(const toml::node& node, const std::string& key_path, const std::string& message) const;
  double to_number(const toml::node& node, const std::string& key_path, double min, double max) const;

  const toml::table* table_;
  std::string path_;
  std::string file_;
  std::shared_ptr<std::set<std::string, std::less<>>> used_;
};

/// "file:line:column: " of a source position (just "file: " if unknown).
std::string source_prefix(const std::string& file, const toml::source_position& position);

/// A name that can head a CSV column and an XML attribute as it is: not
/// empty, no control characters (bytes below 0x20, 0x7f), commas or
/// double quotes.
bool is_plain_name(std::string_view name);

}  // namespace mmale
