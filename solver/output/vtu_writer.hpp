// VTK XML UnstructuredGrid (.vtu) output of a polygonal mesh with cell data,
// readable by ParaView. Files are written atomically: to a temporary file in
// the same directory, then renamed, so an interrupted run leaves no corrupt
// file behind.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

namespace mmale {

struct CellField {
  std::string name;
  std::vector<double> values;  // one per cell
};

struct PolygonMeshView {
  const std::vector<double>& node_xy;          // interleaved x, y
  const std::vector<std::int64_t>& offsets;    // CSR, 0-based, n_cells + 1
  const std::vector<std::int64_t>& connectivity;
};

/// Writes the mesh and fields; throws std::runtime_error naming the file on
/// any I/O failure (the previous file at path, if any, stays intact).
void write_vtu(const std::string& path, const PolygonMeshView& mesh, const std::vector<CellField>& fields);

}  // namespace mmale
