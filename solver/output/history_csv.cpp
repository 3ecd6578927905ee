#include "output/history_csv.hpp"

#include <stdexcept>

#include "output/atomic_file.hpp"

namespace mmale {

HistoryCsv::HistoryCsv(std::string path, std::vector<std::string> columns)
    : path_(std::move(path)), columns_(std::move(columns)) {}

void HistoryCsv::add_row(double time, const std::vector<double>& values) {
  if (values.size() != columns_.size()) {
    throw std::invalid_argument("history row with " + std::to_string(values.size()) + " values for " +
                                std::to_string(columns_.size()) + " columns");
  }
  std::vector<double> row{time};
  row.insert(row.end(), values.begin(), values.end());
  rows_.push_back(std::move(row));
}

void HistoryCsv::restore_rows(std::vector<std::vector<double>> rows) {
  for (const std::vector<double>& row : rows) {
    if (row.size() != columns_.size() + 1) {
      throw std::invalid_argument("history row with " + std::to_string(row.size()) + " values for time and " +
                                  std::to_string(columns_.size()) + " columns");
    }
  }
  rows_ = std::move(rows);
}

void HistoryCsv::flush() const {
  write_file_atomically(path_, [this](std::ostream& out) {
    out.precision(17);
    out << "time";
    for (const std::string& c : columns_) out << ',' << c;
    out << '\n';
    for (const std::vector<double>& row : rows_) {
      for (std::size_t i = 0; i < row.size(); ++i) out << (i ? "," : "") << row[i];
      out << '\n';
    }
  });
}

}  // namespace mmale
