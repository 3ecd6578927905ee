#include "mesh/gmsh_reader.hpp"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <map>
#include <set>
#include <sstream>

#include "case/case_error.hpp"

namespace mmale {
namespace {

constexpr int gmsh_point = 15, gmsh_line = 1, gmsh_triangle = 2, gmsh_quadrangle = 3;
constexpr std::int64_t max_tag = std::int64_t{1} << 53;  // the integers a double holds exactly

// The file as lines, read one at a time with line numbers for messages.
class LineCursor {
 public:
  explicit LineCursor(const std::string& path) : path_(path) {
    std::error_code error;
    if (std::filesystem::is_directory(path, error)) throw CaseError(path + ": is a directory, not a Gmsh mesh file");
    std::ifstream in(path, std::ios::binary);
    if (!in) throw CaseError(path + ": cannot open the Gmsh mesh file");
    std::string line;
    while (std::getline(in, line)) {
      if (!line.empty() && line.back() == '\r') line.pop_back();
      lines_.push_back(line);
    }
  }
  bool done() const { return next_ >= lines_.size(); }
  std::int64_t line_number() const { return static_cast<std::int64_t>(next_); }  // of the last line read
  const std::string& next_line(const char* expected) {
    if (done()) throw error_here(std::string("unexpected end of file: expected ") + expected);
    return lines_[next_++];
  }
  /// The whitespace-separated numbers of the next line (at least `min_count`).
  std::vector<double> next_numbers(std::size_t min_count, const char* expected) {
    const std::string& line = next_line(expected);
    std::istringstream s(line);
    std::vector<double> values;
    std::string token;
    while (s >> token) {
      std::size_t used = 0;
      double v = 0.0;
      try {
        v = std::stod(token, &used);
      } catch (const std::exception&) {
        used = 0;
      }
      if (used != token.size()) throw error_here("'" + token + "' is not a number (expected " + expected + ")");
      values.push_back(v);
    }
    if (values.size() < min_count) {
      throw error_here("expected " + std::string(expected) + " (" + std::to_string(min_count) + " numbers), found " +
                       std::to_string(values.size()));
    }
    return values;
  }
  CaseError error_here(const std::string& message) const {
    return CaseError(path_ + ":" + std::to_string(line_number()) + ": " + message);
  }

 private:
  std::string path_;
  std::vector<std::string> lines_;
  std::size_t next_ = 0;
};

/// The integer a number of the file stands for: a whole number in
/// [min, 2^53] (tested before the conversion, which is undefined out of
/// range); anything else is an error naming `what`.
std::int64_t whole_number(double v, const LineCursor& cursor, const char* what, std::int64_t min = 0) {
  if (!(v >= static_cast<double>(min) && v <= static_cast<double>(max_tag) && v == std::floor(v))) {
    std::ostringstream found;
    found << v;
    throw cursor.error_here(std::string(what) + " must be a whole number in [" + std::to_string(min) + ", 2^53], not " +
                            found.str());
  }
  return static_cast<std::int64_t>(v);
}

struct Element2D {
  std::vector<std::int64_t> node_tags;
  std::int64_t entity = 0;
  std::int64_t line = 0;
};

struct LowerElement {  // a point or a line of a physical group
  int dim = 0;
  std::vector<std::int64_t> node_tags;
  std::int64_t entity = 0;
  std::int64_t line = 0;
};

struct GmshFile {
  std::map<std::pair<int, std::int64_t>, std::string> physical_names;  // (dim, tag) -> name
  std::map<std::pair<int, std::int64_t>, std::vector<std::int64_t>> entity_physicals;
  std::map<std::pair<int, std::int64_t>, std::int64_t> entity_lines;
  std::map<std::int64_t, std::array<double, 2>> nodes;
  std::vector<Element2D> elements;
  std::vector<LowerElement> lower;
  bool has_format = false;
};

void read_format(LineCursor& cursor, GmshFile& file) {
  const std::string& line = cursor.next_line("the format line 'version file-type data-size'");
  std::istringstream s(line);
  std::string version;
  int file_type = -1;
  s >> version >> file_type;
  if (version != "4.1") throw cursor.error_here("MSH version '" + version + "' is not supported: save the mesh as MSH 4.1 ASCII");
  if (file_type != 0) throw cursor.error_here("binary MSH files are not supported: save the mesh as MSH 4.1 ASCII");
  file.has_format = true;
}

void read_physical_names(LineCursor& cursor, GmshFile& file) {
  const std::int64_t n = whole_number(cursor.next_numbers(1, "the number of physical names")[0], cursor, "the number of physical names");
  for (std::int64_t i = 0; i < n; ++i) {
    const std::string& line = cursor.next_line("a physical name 'dim tag \"name\"'");
    const auto open = line.find('"'), close = line.rfind('"');
    std::istringstream s(line.substr(0, open));
    int dim = -1;
    std::int64_t tag = 0;
    if (!(s >> dim >> tag) || open == std::string::npos || close == open) {
      throw cursor.error_here("expected a physical name 'dim tag \"name\"'");
    }
    file.physical_names[{dim, tag}] = line.substr(open + 1, close - open - 1);
  }
}

void read_entities(LineCursor& cursor, GmshFile& file) {
  const std::vector<double> counts = cursor.next_numbers(4, "the entity counts");
  for (int dim = 0; dim < 4; ++dim) {
    const std::int64_t n = whole_number(counts[static_cast<std::size_t>(dim)], cursor, "an entity count");
    for (std::int64_t i = 0; i < n; ++i) {
      // point: tag x y z n_phys phys...; others: tag min(3) max(3) n_phys phys... n_bound bound...
      const std::size_t first_phys = dim == 0 ? 4 : 7;
      const std::vector<double> v = cursor.next_numbers(first_phys + 1, "an entity");
      const std::int64_t tag = whole_number(v[0], cursor, "an entity tag", -max_tag);
      const std::int64_t n_phys = whole_number(v[first_phys], cursor, "the number of physical tags");
      if (v.size() < first_phys + 1 + static_cast<std::size_t>(n_phys)) throw cursor.error_here("the entity's physical tags are missing");
      std::vector<std::int64_t> physicals;
      for (std::int64_t k = 0; k < n_phys; ++k)
        physicals.push_back(
            std::abs(whole_number(v[first_phys + 1 + static_cast<std::size_t>(k)], cursor, "a physical tag", -max_tag)));
      if (dim == 3 && n_phys > 0) throw cursor.error_here("volume entities are not supported: mmale meshes are 2D");
      if (dim == 2 && physicals.size() > 1) {
        throw cursor.error_here("surface " + std::to_string(tag) + " belongs to " + std::to_string(physicals.size()) +
                                " physical surfaces: an element can be in one material group only");
      }
      file.entity_physicals[{dim, tag}] = physicals;
      file.entity_lines[{dim, tag}] = cursor.line_number();
    }
  }
}

void read_nodes(LineCursor& cursor, GmshFile& file) {
  const std::vector<double> header = cursor.next_numbers(4, "'numEntityBlocks numNodes minNodeTag maxNodeTag'");
  const std::int64_t n_blocks = whole_number(header[0], cursor, "numEntityBlocks");
  for (std::int64_t b = 0; b < n_blocks; ++b) {
    const std::vector<double> block = cursor.next_numbers(4, "'entityDim entityTag parametric numNodesInBlock'");
    const std::int64_t n = whole_number(block[3], cursor, "numNodesInBlock");
    std::vector<std::int64_t> tags;
    for (std::int64_t i = 0; i < n; ++i) tags.push_back(whole_number(cursor.next_numbers(1, "a node tag")[0], cursor, "a node tag"));
    for (std::int64_t i = 0; i < n; ++i) {
      const std::vector<double> xyz = cursor.next_numbers(3, "node coordinates 'x y z'");
      if (xyz[2] != 0.0) throw cursor.error_here("node " + std::to_string(tags[static_cast<std::size_t>(i)]) + " has z != 0: mmale meshes lie in the x-y plane");
      if (!file.nodes.emplace(tags[static_cast<std::size_t>(i)], std::array<double, 2>{xyz[0], xyz[1]}).second) {
        throw cursor.error_here("node tag " + std::to_string(tags[static_cast<std::size_t>(i)]) + " appears twice");
      }
    }
  }
}

void read_elements(LineCursor& cursor, GmshFile& file) {
  const std::vector<double> header = cursor.next_numbers(4, "'numEntityBlocks numElements minElementTag maxElementTag'");
  const std::int64_t n_blocks = whole_number(header[0], cursor, "numEntityBlocks");
  for (std::int64_t b = 0; b < n_blocks; ++b) {
    const std::vector<double> block = cursor.next_numbers(4, "'entityDim entityTag elementType numElementsInBlock'");
    const std::int64_t dimension = whole_number(block[0], cursor, "entityDim");
    if (dimension > 3) throw cursor.error_here("entityDim must be 0, 1, 2 or 3, not " + std::to_string(dimension));
    const int dim = static_cast<int>(dimension);
    const std::int64_t entity = whole_number(block[1], cursor, "entityTag", -max_tag);
    const std::int64_t type = whole_number(block[2], cursor, "elementType");
    const std::int64_t n = whole_number(block[3], cursor, "numElementsInBlock");
    std::size_t n_nodes = 0;
    switch (type) {
      case gmsh_point: n_nodes = 1; break;
      case gmsh_line: n_nodes = 2; break;
      case gmsh_triangle: n_nodes = 3; break;
      case gmsh_quadrangle: n_nodes = 4; break;
      default:
        throw cursor.error_here("element type " + std::to_string(type) +
                                " is not supported: only points (15), 2-node lines (1), 3-node triangles (2) and "
                                "4-node quadrangles (3)");
    }
    for (std::int64_t i = 0; i < n; ++i) {
      const std::vector<double> v = cursor.next_numbers(1, "an element 'tag node...'");
      const std::int64_t element = whole_number(v[0], cursor, "an element tag");
      if (v.size() != 1 + n_nodes) throw cursor.error_here("element " + std::to_string(element) + " needs exactly " + std::to_string(n_nodes) + " nodes");
      std::vector<std::int64_t> node_tags;
      for (std::size_t k = 1; k < v.size(); ++k) {
        const std::int64_t tag = whole_number(v[k], cursor, "a node tag");
        if (!file.nodes.count(tag)) throw cursor.error_here("element " + std::to_string(element) + " refers to unknown node " + std::to_string(tag));
        node_tags.push_back(tag);
      }
      if (type == gmsh_triangle || type == gmsh_quadrangle) {
        file.elements.push_back({node_tags, entity, cursor.line_number()});
      } else {
        file.lower.push_back({dim, node_tags, entity, cursor.line_number()});
      }
    }
  }
}

void skip_section(LineCursor& cursor, const std::string& name) {
  const std::string end = "$End" + name.substr(1);
  while (cursor.next_line(end.c_str()) != end) {
  }
}

GmshFile parse(const std::string& path) {
  LineCursor cursor(path);
  GmshFile file;
  bool has_nodes = false, has_elements = false;
  while (!cursor.done()) {
    std::string section = cursor.next_line("a section");
    section.erase(section.find_last_not_of(" \t") + 1);
    if (section.empty()) continue;
    if (section[0] != '$') throw cursor.error_here("expected a section header such as $MeshFormat, found '" + section + "'");
    if (!file.has_format && section != "$MeshFormat") throw cursor.error_here("the file must begin with $MeshFormat: not a Gmsh MSH file");
    if (section == "$MeshFormat") read_format(cursor, file);
    else if (section == "$PhysicalNames") read_physical_names(cursor, file);
    else if (section == "$Entities") read_entities(cursor, file);
    else if (section == "$Nodes") { read_nodes(cursor, file); has_nodes = true; }
    else if (section == "$Elements") { read_elements(cursor, file); has_elements = true; }
    else { skip_section(cursor, section); continue; }
    const std::string end = "$End" + section.substr(1);
    if (cursor.next_line(end.c_str()) != end) throw cursor.error_here("expected " + end);
  }
  if (!file.has_format) throw CaseError(path + ": empty file: not a Gmsh MSH file");
  if (!has_nodes || !has_elements) throw CaseError(path + ": the mesh needs both $Nodes and $Elements sections");
  if (file.elements.empty()) throw CaseError(path + ": the mesh has no triangles or quadrangles");
  return file;
}

std::string physical_name(const GmshFile& file, int dim, std::int64_t tag) {
  const auto it = file.physical_names.find({dim, tag});
  return it != file.physical_names.end() ? it->second : std::to_string(tag);
}

}  // namespace

GmshMesh read_gmsh(const std::string& path) {
  const GmshFile file = parse(path);
  GmshMesh result;
  Mesh2D& mesh = result.mesh;

  // Nodes of the 2D elements, in tag order.
  std::set<std::int64_t> used;
  for (const Element2D& e : file.elements) used.insert(e.node_tags.begin(), e.node_tags.end());
  std::map<std::int64_t, std::int64_t> index;
  for (std::int64_t tag : used) {
    index[tag] = mesh.n_nodes();
    mesh.node_xy.push_back(file.nodes.at(tag)[0]);
    mesh.node_xy.push_back(file.nodes.at(tag)[1]);
  }

  auto physicals_of = [&file](int dim, std::int64_t entity) {
    const auto it = file.entity_physicals.find({dim, entity});
    return it != file.entity_physicals.end() ? it->second : std::vector<std::int64_t>{};
  };
  std::map<std::string, std::set<std::int64_t>> node_sets;
  mesh.element_offsets.push_back(0);
  for (const Element2D& e : file.elements) {
    for (std::int64_t tag : e.node_tags) mesh.element_nodes.push_back(index.at(tag));
    mesh.element_offsets.push_back(static_cast<std::int64_t>(mesh.element_nodes.size()));
    const std::vector<std::int64_t> physicals = physicals_of(2, e.entity);
    mesh.element_groups.push_back(physicals.empty() ? "" : physical_name(file, 2, physicals[0]));
    if (!physicals.empty()) {
      for (std::int64_t tag : e.node_tags) node_sets[mesh.element_groups.back()].insert(index.at(tag));
    }
    result.element_lines.push_back(e.line);
  }

  // Element edges by their (unordered) node pair, for the edge sets.
  std::map<std::pair<std::int64_t, std::int64_t>, std::vector<std::pair<std::int64_t, int>>> edges;
  for (std::int64_t e = 0; e < mesh.n_elements(); ++e) {
    const std::int64_t begin = mesh.element_offsets[static_cast<std::size_t>(e)];
    const int n = static_cast<int>(mesh.element_offsets[static_cast<std::size_t>(e) + 1] - begin);
    for (int i = 0; i < n; ++i) {
      const std::int64_t a = mesh.element_nodes[static_cast<std::size_t>(begin + i)];
      const std::int64_t b = mesh.element_nodes[static_cast<std::size_t>(begin + (i + 1) % n)];
      edges[{std::min(a, b), std::max(a, b)}].emplace_back(e, i);
    }
  }
  std::map<std::string, std::vector<std::pair<std::int64_t, int>>> edge_sets;
  std::set<std::string> interior_curves;
  for (const LowerElement& l : file.lower) {
    for (std::int64_t physical : physicals_of(l.dim, l.entity)) {
      const std::string name = physical_name(file, l.dim, physical);
      std::vector<std::int64_t> nodes;
      for (std::int64_t tag : l.node_tags) {
        const auto it = index.find(tag);
        if (it == index.end()) {
          throw CaseError(path + ":" + std::to_string(l.line) + ": node " + std::to_string(tag) + " of physical group '" + name +
                          "' is not a node of any triangle or quadrangle");
        }
        nodes.push_back(it->second);
        node_sets[name].insert(it->second);
      }
      if (l.dim != 1) continue;
      const auto edge = edges.find({std::min(nodes[0], nodes[1]), std::max(nodes[0], nodes[1])});
      if (edge == edges.end()) {
        throw CaseError(path + ":" + std::to_string(l.line) + ": the line of physical group '" + name + "' is not an element edge");
      }
      if (edge->second.size() == 1) edge_sets[name].push_back(edge->second[0]);
      else interior_curves.insert(name);
    }
  }
  for (auto& [name, set] : node_sets) mesh.node_sets[name].assign(set.begin(), set.end());
  for (auto& [name, set] : edge_sets) {
    if (interior_curves.count(name)) continue;  // only a node set: not all on the boundary
    std::sort(set.begin(), set.end());
    mesh.edge_sets[name] = set;
  }
  return result;
}

}  // namespace mmale
