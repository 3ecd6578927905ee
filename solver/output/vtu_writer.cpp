#include "output/vtu_writer.hpp"

#include <filesystem>
#include <fstream>
#include <stdexcept>

namespace mmale {
namespace {

// VTK cell types of polygons by vertex count.
int vtk_cell_type(std::int64_t n_vertices) {
  constexpr int vtk_triangle = 5, vtk_quad = 9, vtk_polygon = 7;
  if (n_vertices == 3) return vtk_triangle;
  if (n_vertices == 4) return vtk_quad;
  return vtk_polygon;
}

}  // namespace

void write_vtu(const std::string& path, const PolygonMeshView& mesh, const std::vector<CellField>& fields) {
  const std::size_t n_points = mesh.node_xy.size() / 2;
  const std::size_t n_cells = mesh.offsets.size() - 1;
  for (const CellField& f : fields) {
    if (f.values.size() != n_cells) throw std::runtime_error("field '" + f.name + "' does not have one value per cell");
  }
  const std::filesystem::path target(path);
  if (target.has_parent_path()) std::filesystem::create_directories(target.parent_path());
  const std::filesystem::path temporary = target.string() + ".partial";
  {
    std::ofstream out(temporary);
    if (!out) throw std::runtime_error("cannot open '" + temporary.string() + "' for writing");
    out.precision(17);
    out << "<?xml version=\"1.0\"?>\n"
        << "<VTKFile type=\"UnstructuredGrid\" version=\"1.0\" byte_order=\"LittleEndian\" header_type=\"UInt64\">\n"
        << "<UnstructuredGrid>\n"
        << "<Piece NumberOfPoints=\"" << n_points << "\" NumberOfCells=\"" << n_cells << "\">\n"
        << "<Points>\n<DataArray type=\"Float64\" NumberOfComponents=\"3\" format=\"ascii\">\n";
    for (std::size_t i = 0; i < n_points; ++i) out << mesh.node_xy[2 * i] << ' ' << mesh.node_xy[2 * i + 1] << " 0\n";
    out << "</DataArray>\n</Points>\n<Cells>\n"
        << "<DataArray type=\"Int64\" Name=\"connectivity\" format=\"ascii\">\n";
    for (std::int64_t node : mesh.connectivity) out << node << '\n';
    out << "</DataArray>\n<DataArray type=\"Int64\" Name=\"offsets\" format=\"ascii\">\n";
    for (std::size_t c = 1; c <= n_cells; ++c) out << mesh.offsets[c] << '\n';
    out << "</DataArray>\n<DataArray type=\"UInt8\" Name=\"types\" format=\"ascii\">\n";
    for (std::size_t c = 0; c < n_cells; ++c) out << vtk_cell_type(mesh.offsets[c + 1] - mesh.offsets[c]) << '\n';
    out << "</DataArray>\n</Cells>\n<CellData>\n";
    for (const CellField& f : fields) {
      out << "<DataArray type=\"Float64\" Name=\"" << f.name << "\" format=\"ascii\">\n";
      for (double v : f.values) out << v << '\n';
      out << "</DataArray>\n";
    }
    out << "</CellData>\n</Piece>\n</UnstructuredGrid>\n</VTKFile>\n";
    out.flush();
    if (!out) throw std::runtime_error("writing '" + temporary.string() + "' failed");
  }
  std::error_code error;
  std::filesystem::rename(temporary, target, error);
  if (error) throw std::runtime_error("cannot rename '" + temporary.string() + "' to '" + path + "': " + error.message());
}

}  // namespace mmale
