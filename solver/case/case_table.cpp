#include "case/case_table.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <sstream>

namespace mmale {
namespace {

/// A key path as it can be printed: control characters as \u00XX.
std::string printable(std::string_view path) {
  std::string out;
  for (const char c : path) {
    const auto byte = static_cast<unsigned char>(c);
    if (byte >= 0x20 && byte != 0x7f) {
      out += c;
      continue;
    }
    char code[8];
    std::snprintf(code, sizeof code, "\\u%04x", byte);
    out += code;
  }
  return out;
}

std::string format_number(double v) {
  std::ostringstream s;
  s << v;
  return s.str();
}

std::string type_name(const toml::node& node) {
  switch (node.type()) {
    case toml::node_type::table: return "a table";
    case toml::node_type::array: return "an array";
    case toml::node_type::string: return "a string";
    case toml::node_type::integer: return "an integer";
    case toml::node_type::floating_point: return "a float";
    case toml::node_type::boolean: return "a boolean";
    default: return "a date/time";
  }
}

std::string range_text(double min, double max) {
  if (min == -CaseTable::inf) return "<= " + format_number(max);
  if (max == CaseTable::inf) return ">= " + format_number(min);
  return "in [" + format_number(min) + ", " + format_number(max) + "]";
}

}  // namespace

std::string source_prefix(const std::string& file, const toml::source_position& position) {
  if (!position) return file + ": ";
  return file + ":" + std::to_string(position.line) + ":" + std::to_string(position.column) + ": ";
}

CaseTable::CaseTable(const toml::table& table, std::string path, std::string file)
    : table_(&table), path_(std::move(path)), file_(std::move(file)),
      used_(std::make_shared<std::set<std::string, std::less<>>>()) {}

bool CaseTable::contains(std::string_view key) const { return table_->contains(key); }

std::string CaseTable::key_path(std::string_view key) const {
  return path_.empty() ? std::string(key) : path_ + "." + std::string(key);
}

const toml::node* CaseTable::use(std::string_view key) const {
  used_->insert(std::string(key));
  return table_->get(key);
}

const toml::node& CaseTable::require(std::string_view key) const {
  const toml::node* node = use(key);
  if (!node) throw error("missing required key '" + key_path(key) + "'");
  return *node;
}

CaseError CaseTable::error_at_node(const toml::node& node, const std::string& path, const std::string& message) const {
  return CaseError(source_prefix(file_, node.source().begin) + printable(path) + ": " + message);
}

CaseError CaseTable::error_at(std::string_view key, const std::string& message) const {
  if (const toml::node* node = table_->get(key)) return error_at_node(*node, key_path(key), message);
  return error(printable(key_path(key)) + ": " + message);
}

std::string CaseTable::location() const { return source_prefix(file_, table_->source().begin) + path_; }

CaseError CaseTable::error(const std::string& message) const {
  std::string where;
  if (!path_.empty()) where.append("[").append(printable(path_)).append("] ");
  return CaseError(source_prefix(file_, table_->source().begin) + where + message);
}

double CaseTable::to_number(const toml::node& node, const std::string& path, double min, double max) const {
  if (!node.is_number()) throw error_at_node(node, path, "expected a number, found " + type_name(node));
  // An integer is its nearest double (toml++'s value<double>() refuses the
  // integers beyond 2^53 that a double cannot hold exactly).
  const double v = node.is_integer() ? static_cast<double>(node.as_integer()->get()) : node.as_floating_point()->get();
  if (!std::isfinite(v)) throw error_at_node(node, path, "must be finite");
  if (v < min || v > max) throw error_at_node(node, path, "value " + format_number(v) + " out of range: must be " + range_text(min, max));
  return v;
}

double CaseTable::number(std::string_view key, double min, double max) const {
  return to_number(require(key), key_path(key), min, max);
}

double CaseTable::number_or(std::string_view key, double fallback, double min, double max) const {
  return optional_number(key, min, max).value_or(fallback);
}

std::optional<double> CaseTable::optional_number(std::string_view key, double min, double max) const {
  const toml::node* node = use(key);
  if (!node) return std::nullopt;
  return to_number(*node, key_path(key), min, max);
}

std::int64_t CaseTable::integer(std::string_view key, std::int64_t min, std::int64_t max) const {
  const toml::node& node = require(key);
  if (!node.is_integer()) throw error_at_node(node, key_path(key), "expected an integer, found " + type_name(node));
  const std::int64_t v = node.as_integer()->get();
  if (v < min || v > max) {
    throw error_at_node(node, key_path(key), "value " + std::to_string(v) + " out of range: must be in [" +
                                                 std::to_string(min) + ", " + std::to_string(max) + "]");
  }
  return v;
}

std::int64_t CaseTable::integer_or(std::string_view key, std::int64_t fallback, std::int64_t min, std::int64_t max) const {
  if (!table_->contains(key)) {
    used_->insert(std::string(key));
    return fallback;
  }
  return integer(key, min, max);
}

bool CaseTable::boolean_or(std::string_view key, bool fallback) const {
  const toml::node* node = use(key);
  if (!node) return fallback;
  if (!node->is_boolean()) throw error_at_node(*node, key_path(key), "expected a boolean, found " + type_name(*node));
  return node->as_boolean()->get();
}

std::string CaseTable::string(std::string_view key) const {
  const toml::node& node = require(key);
  if (!node.is_string()) throw error_at_node(node, key_path(key), "expected a string, found " + type_name(node));
  return node.as_string()->get();
}

std::string CaseTable::string_or(std::string_view key, std::string fallback) const {
  if (!table_->contains(key)) {
    used_->insert(std::string(key));
    return fallback;
  }
  return string(key);
}

std::string CaseTable::choice(std::string_view key, const std::vector<std::string>& choices) const {
  const std::string v = string(key);
  if (std::find(choices.begin(), choices.end(), v) == choices.end()) {
    std::string list;
    for (const std::string& c : choices) list += (list.empty() ? "'" : ", '") + c + "'";
    throw error_at(key, "unknown value '" + v + "': expected one of " + list);
  }
  return v;
}

std::string CaseTable::choice_or(std::string_view key, const std::vector<std::string>& choices, std::string fallback) const {
  if (!table_->contains(key)) {
    used_->insert(std::string(key));
    return fallback;
  }
  return choice(key, choices);
}

std::vector<std::string> CaseTable::strings_or_empty(std::string_view key) const {
  const toml::node* node = use(key);
  if (!node) return {};
  const toml::array* array = node->as_array();
  if (!array) throw error_at_node(*node, key_path(key), "expected an array of strings, found " + type_name(*node));
  std::vector<std::string> values;
  for (std::size_t i = 0; i < array->size(); ++i) {
    if (!(*array)[i].is_string())
      throw error_at_item(key, i, "expected a string, found " + type_name((*array)[i]));
    values.push_back((*array)[i].as_string()->get());
  }
  return values;
}

CaseError CaseTable::error_at_item(std::string_view key, std::size_t index, const std::string& message) const {
  const toml::array* array = table_->get(key) ? table_->get(key)->as_array() : nullptr;
  if (!array || index >= array->size()) return error_at(key, message);
  return error_at_node((*array)[index], key_path(key) + "[" + std::to_string(index) + "]", message);
}

std::vector<double> CaseTable::number_list(std::string_view key, std::size_t min_size) const {
  const toml::node& node = require(key);
  const toml::array* array = node.as_array();
  if (!array || array->size() < min_size) {
    throw error_at_node(node, key_path(key), "expected an array of at least " + std::to_string(min_size) + " numbers");
  }
  std::vector<double> values;
  for (std::size_t i = 0; i < array->size(); ++i)
    values.push_back(to_number((*array)[i], key_path(key) + "[" + std::to_string(i) + "]", -inf, inf));
  return values;
}

std::vector<double> CaseTable::numbers(std::string_view key, std::size_t size) const {
  const toml::node& node = require(key);
  const toml::array* array = node.as_array();
  if (!array || array->size() != size) {
    throw error_at_node(node, key_path(key), "expected an array of " + std::to_string(size) + " numbers");
  }
  std::vector<double> values;
  for (std::size_t i = 0; i < size; ++i) values.push_back(to_number((*array)[i], key_path(key) + "[" + std::to_string(i) + "]", -inf, inf));
  return values;
}

std::vector<std::array<double, 2>> CaseTable::points(std::string_view key, std::size_t min_points) const {
  const toml::node& node = require(key);
  const toml::array* array = node.as_array();
  if (!array || array->size() < min_points) {
    throw error_at_node(node, key_path(key), "expected an array of at least " + std::to_string(min_points) + " [x, y] pairs");
  }
  std::vector<std::array<double, 2>> result;
  for (std::size_t i = 0; i < array->size(); ++i) {
    const std::string item_path = key_path(key) + "[" + std::to_string(i) + "]";
    const toml::array* pair = (*array)[i].as_array();
    if (!pair || pair->size() != 2) throw error_at_node((*array)[i], item_path, "expected a pair [x, y]");
    result.push_back({to_number((*pair)[0], item_path + "[0]", -inf, inf), to_number((*pair)[1], item_path + "[1]", -inf, inf)});
  }
  return result;
}

PiecewiseLinear CaseTable::function_of_time(std::string_view key) const {
  const toml::node& node = require(key);
  PiecewiseLinear f;
  if (node.is_number()) {
    f.points.emplace_back(0.0, to_number(node, key_path(key), -inf, inf));
    return f;
  }
  if (!node.is_array()) {
    throw error_at_node(node, key_path(key), "expected a number or an array of [time, value] pairs, found " + type_name(node));
  }
  const auto table = points(key, 1);
  const toml::array& array = *node.as_array();
  for (std::size_t i = 0; i < table.size(); ++i) {
    if (i > 0 && !(table[i][0] > table[i - 1][0])) {
      throw error_at_node(array[i], key_path(key) + "[" + std::to_string(i) + "]", "times must be strictly increasing");
    }
    f.points.emplace_back(table[i][0], table[i][1]);
  }
  return f;
}

CaseTable CaseTable::table(std::string_view key) const {
  const toml::node& node = require(key);
  if (!node.is_table()) throw error_at_node(node, key_path(key), "expected a table, found " + type_name(node));
  return CaseTable(*node.as_table(), key_path(key), file_);
}

std::optional<CaseTable> CaseTable::optional_table(std::string_view key) const {
  if (!table_->contains(key)) {
    used_->insert(std::string(key));
    return std::nullopt;
  }
  return table(key);
}

std::vector<CaseTable> CaseTable::array_of_tables(std::string_view key) const {
  const toml::node* node = use(key);
  std::vector<CaseTable> result;
  if (!node) return result;
  const toml::array* array = node->as_array();
  if (!array) throw error_at_node(*node, key_path(key), "expected an array of tables ([[" + key_path(key) + "]]), found " + type_name(*node));
  for (std::size_t i = 0; i < array->size(); ++i) {
    const std::string item_path = key_path(key) + "[" + std::to_string(i) + "]";
    const toml::table* item = (*array)[i].as_table();
    if (!item) throw error_at_node((*array)[i], item_path, "expected a table, found " + type_name((*array)[i]));
    result.emplace_back(*item, item_path, file_);
  }
  return result;
}

std::vector<std::string> CaseTable::keys() const {
  std::vector<std::string> result;
  for (const auto& [key, node] : *table_) {
    result.emplace_back(key.str());
    used_->insert(std::string(key.str()));
  }
  return result;
}

void CaseTable::reject_unknown_keys() const {
  for (const auto& [key, node] : *table_) {
    if (used_->find(key.str()) == used_->end()) {
      throw CaseError(source_prefix(file_, key.source().begin) + key_path(key.str()) + ": unknown key");
    }
  }
}

bool is_plain_name(std::string_view name) {
  if (name.empty()) return false;
  for (const char c : name) {
    const auto byte = static_cast<unsigned char>(c);
    if (byte < 0x20 || byte == 0x7f || c == ',' || c == '"') return false;
  }
  return true;
}

}  // namespace mmale
