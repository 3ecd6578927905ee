#include "app/result_files.hpp"

#include <cstdio>

#include "output/vtp_writer.hpp"

namespace mmale {

ResultFiles::ResultFiles(const std::string& directory, const std::string& stem, std::vector<std::string> history_columns)
    : directory_(directory), stem_(stem), history_(directory + "/history.csv", std::move(history_columns)) {}

std::string ResultFiles::write_output(double time, const PolygonMeshView& mesh, const std::vector<DataField>& point_fields,
                                      const std::vector<DataField>& cell_fields) {
  char number[24];
  std::snprintf(number, sizeof number, "_%04d.vtu", n_outputs_);
  const std::string name = stem_ + number;
  const std::string path = directory_ + "/" + name;
  write_vtu(path, mesh, point_fields, cell_fields);
  datasets_.push_back({time, name, 0});
  ++n_outputs_;
  write_pvd(pvd_path(), datasets_);
  return path;
}

void ResultFiles::restore(ResultRecord record) {
  history_.restore_rows(std::move(record.history_rows));
  datasets_ = std::move(record.datasets);
  n_outputs_ = record.n_outputs;
}

void ResultFiles::write_interfaces(const std::vector<double>& segments, const std::vector<int>& materials) {
  char number[40];
  std::snprintf(number, sizeof number, "_interfaces_%04d.vtp", n_outputs_ - 1);
  const std::string name = stem_ + number;
  write_vtp_segments(directory_ + "/" + name, segments, "material", materials);
  datasets_.push_back({datasets_.back().time, name, 1});
  write_pvd(pvd_path(), datasets_);
}

}  // namespace mmale
