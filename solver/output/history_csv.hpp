// The history CSV of a run: a column "time" and one column per history
// quantity, one row per accepted step. The rows are kept and the whole file
// is rewritten atomically on flush(), so the file on disk is always complete.
#pragma once

#include <string>
#include <vector>

namespace mmale {

class HistoryCsv {
 public:
  HistoryCsv(std::string path, std::vector<std::string> columns);
  /// One row: the time and one value per column.
  void add_row(double time, const std::vector<double>& values);
  /// Rewrites the file; throws std::runtime_error on I/O failure.
  void flush() const;
  std::size_t n_rows() const { return rows_.size(); }
  /// The rows so far ({time, values...}), and a restart's: they replace
  /// the rows (each of 1 + columns values, else std::invalid_argument).
  const std::vector<std::vector<double>>& rows() const { return rows_; }
  void restore_rows(std::vector<std::vector<double>> rows);

 private:
  std::string path_;
  std::vector<std::string> columns_;
  std::vector<std::vector<double>> rows_;
};

}  // namespace mmale
