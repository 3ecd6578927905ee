#include "case/case_reader.hpp"

#include <filesystem>

#include "case/case_sections.hpp"

namespace mmale {

Problem read_case(const std::string& path) {
  toml::table root;
  std::error_code error;
  if (std::filesystem::is_directory(path, error)) throw CaseError(path + ": is a directory, not a case file");
  try {
    root = toml::parse_file(path);
  } catch (const toml::parse_error& e) {
    throw CaseError(source_prefix(path, e.source().begin) + std::string(e.description()));
  }
  const CaseTable table(root, "", path);
  Problem problem;
  problem.case_file = path;
  problem.title = table.string_or("title", std::filesystem::path(path).stem().string());
  problem.geometry = table.choice_or("geometry", {"plane_strain", "axisymmetric"}, "plane_strain") == "axisymmetric"
                         ? Geometry::axisymmetric
                         : Geometry::plane_strain;
  const std::filesystem::path case_dir = std::filesystem::path(path).parent_path();
  read_mesh_section(table.table("mesh"), case_dir, problem);
  read_materials_section(table.table("materials"), problem);
  read_regions_section(table.optional_table("regions"), problem);
  read_loads_section(table.optional_table("loads"), problem);
  read_initial_section(table.optional_table("initial"), problem);
  read_boundary_sections(table.array_of_tables("boundary"), problem);
  read_time_section(table.table("time"), table.optional_table("newton"), problem);
  read_solver_section(table.optional_table("solver"), problem);
  read_ale_section(table.optional_table("ale"), problem);
  read_output_section(table.optional_table("output"), problem);
  table.reject_unknown_keys();
  return problem;
}

}  // namespace mmale
