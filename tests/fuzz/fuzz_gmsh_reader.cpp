// Fuzz target: the Gmsh MSH 4.1 reader (solver/mesh/gmsh_reader.hpp) on
// arbitrary bytes, written to a scratch file (the reader takes a path).
//
// Its contract: a mesh, or a CaseError whose message starts with the path
// (the file, then the line). Any other exception escapes and libFuzzer
// reports it (uncaught exception: abort); sanitizer reports, out-of-memory
// and time-outs are failures too. A mesh read must be one the rest of the
// solver can index: 3- or 4-node elements whose nodes, and the entries of
// the node sets, edge sets and element groups, refer to existing nodes and
// elements.
#include <cstdint>
#include <string>

#include "case/case_error.hpp"
#include "fuzz_support.hpp"
#include "mesh/gmsh_reader.hpp"

namespace {

void check_mesh(const mmale::GmshMesh& read) {
  const mmale::Mesh2D& mesh = read.mesh;
  const std::int64_t elements = mesh.n_elements(), nodes = mesh.n_nodes();
  fuzz::require(!mesh.element_offsets.empty() && mesh.element_offsets[0] == 0, "element offsets do not start at 0");
  fuzz::require(mesh.element_offsets.back() == static_cast<std::int64_t>(mesh.element_nodes.size()),
                "element offsets do not end at the number of element nodes");
  fuzz::require(static_cast<std::int64_t>(read.element_lines.size()) == elements, "one file line per element");
  fuzz::require(mesh.element_groups.empty() || static_cast<std::int64_t>(mesh.element_groups.size()) == elements,
                "element groups: none or one per element");
  for (std::int64_t e = 0; e < elements; ++e) {
    const std::int64_t count = mesh.element_offsets[e + 1] - mesh.element_offsets[e];
    fuzz::require(count == 3 || count == 4, "element " + std::to_string(e) + " is not a triangle or quadrangle");
  }
  for (const std::int64_t node : mesh.element_nodes) fuzz::require(node >= 0 && node < nodes, "element node out of range");
  for (const auto& [name, set] : mesh.node_sets) {
    for (const std::int64_t node : set) fuzz::require(node >= 0 && node < nodes, "node set '" + name + "' out of range");
  }
  for (const auto& [name, set] : mesh.edge_sets) {
    for (const auto& [element, edge] : set) {
      fuzz::require(element >= 0 && element < elements && edge >= 0 &&
                        edge < mesh.element_offsets[element + 1] - mesh.element_offsets[element],
                    "edge set '" + name + "' out of range");
    }
  }
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  static const fuzz::ScratchDirectory scratch;
  static const std::string path = (scratch.path() / "mesh.msh").string();
  fuzz::write_file(path, data, size);
  try {
    check_mesh(mmale::read_gmsh(path));
  } catch (const mmale::CaseError& e) {
    fuzz::require(std::string(e.what()).starts_with(path + ":"), std::string("error without the path: ") + e.what());
  }
  return 0;
}
