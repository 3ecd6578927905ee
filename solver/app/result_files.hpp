// The result files of a run in the output directory: one VTU per output
// time (STEM_0000.vtu, STEM_0001.vtu, ...), with several materials the
// interfaces as VTK PolyData (STEM_interfaces_0000.vtp, ...), the PVD
// collection STEM.pvd rewritten after each output, and history.csv.
#pragma once

#include <string>
#include <utility>
#include <vector>

#include "output/history_csv.hpp"
#include "output/pvd_writer.hpp"
#include "output/vtu_writer.hpp"

namespace mmale {

/// What a checkpoint holds of the result files: the PVD's entries, the
/// number of VTU files written, and the history rows.
struct ResultRecord {
  std::vector<PvdDataSet> datasets;
  int n_outputs = 0;
  std::vector<std::vector<double>> history_rows;
};

class ResultFiles {
 public:
  ResultFiles(const std::string& directory, const std::string& stem, std::vector<std::string> history_columns);
  /// Writes the next VTU file and the PVD; returns the VTU file's path.
  std::string write_output(double time, const PolygonMeshView& mesh, const std::vector<DataField>& point_fields,
                           const std::vector<DataField>& cell_fields);
  /// The interface segments {x0, y0, x1, y1} of the last output's time and
  /// the material each bounds, as part 1 of that time in the PVD.
  void write_interfaces(const std::vector<double>& segments, const std::vector<int>& materials);
  void add_history(double time, const std::vector<double>& values) { history_.add_row(time, values); }
  void flush_history() const { history_.flush(); }
  int n_outputs() const { return n_outputs_; }
  std::string pvd_path() const { return directory_ + "/" + stem_ + ".pvd"; }
  /// The record of the files so far, and a restart's: the next output
  /// continues its numbering, the PVD and the history continue its entries.
  ResultRecord record() const { return {datasets_, n_outputs_, history_.rows()}; }
  void restore(ResultRecord record);

 private:
  std::string directory_, stem_;
  std::vector<PvdDataSet> datasets_;
  int n_outputs_ = 0;
  HistoryCsv history_;
};

}  // namespace mmale
