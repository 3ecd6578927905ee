// [materials.NAME] and [regions] of a case file.
#include <algorithm>

#include "case/case_sections.hpp"
#include "case/material_regions.hpp"
#include "case/material_validation.hpp"

namespace mmale {
namespace {

std::size_t material_index(const CaseTable& table, std::string_view key, const Problem& problem) {
  const std::string name = table.string(key);
  for (std::size_t k = 0; k < problem.materials.size(); ++k) {
    if (problem.materials[k].name == name) return k;
  }
  throw table.error_at(key, "unknown material '" + name + "' (not defined in [materials])");
}

MaterialRegion read_region(const CaseTable& region, const Problem& problem) {
  MaterialRegion r;
  r.label = region.location();
  r.material = material_index(region, "material", problem);
  const std::string shape = region.choice("shape", {"rectangle", "polygon", "circle", "group"});
  if (shape == "rectangle") {
    const std::vector<double> lo = region.numbers("min", 2), hi = region.numbers("max", 2);
    if (!(hi[0] > lo[0] && hi[1] > lo[1])) throw region.error_at("max", "must exceed min in x and y");
    r.shape = MaterialRegion::Shape::polygon;
    r.polygon = rectangle_polygon(lo[0], lo[1], hi[0], hi[1]);
  } else if (shape == "polygon") {
    r.shape = MaterialRegion::Shape::polygon;
    r.polygon = region.points("points", 3);
  } else if (shape == "circle") {
    r.shape = MaterialRegion::Shape::circle;
    const std::vector<double> c = region.numbers("center", 2);
    r.center = {c[0], c[1]};
    r.radius = region.number("radius", 0.0, CaseTable::inf);
    if (r.radius == 0.0) throw region.error_at("radius", "must be > 0");
  } else {
    r.shape = MaterialRegion::Shape::element_group;
    r.group = region.string("group");
    if (r.group.empty()) throw region.error_at("group", "must name a physical surface of the mesh");
  }
  region.reject_unknown_keys();
  return r;
}

}  // namespace

void read_materials_section(const CaseTable& materials, Problem& problem) {
  for (const std::string& name : materials.keys()) {
    const CaseTable m = materials.table(name);
    if (!is_plain_name(name)) {
      throw m.error("a material name must not contain control characters, commas or double quotes (it names VTU "
                    "fields and history columns)");
    }
    MaterialSpec spec;
    spec.name = name;
    spec.model = m.string("model");
    if (spec.model.empty()) throw m.error_at("model", "must name a libmixture model");
    // libmixture: every model but void and the saturated granular material
    // has a constant density parameter; theirs follows from their parameters.
    const bool has_density = spec.model != "void" && !spec.model.starts_with("saturated_granular:");
    if (has_density) spec.density = m.number("density", 0.0, CaseTable::inf);
    else if (m.contains("density")) throw m.error_at("density", "model '" + spec.model + "' takes no density");
    const auto parameters = m.optional_table("parameters");
    if (parameters) {
      for (const std::string& p : parameters->keys()) {
        if (p == "density") throw parameters->error_at(p, "give the density as " + m.path() + ".density");
        spec.parameters.emplace_back(p, parameters->number(p));
      }
    }
    m.reject_unknown_keys();
    try {
      spec.density = validated_density(spec);
    } catch (const CaseError& e) {
      // At the parameter libmixture's message names, if it names one.
      const std::string message = e.what();
      if (parameters)
        for (const auto& parameter : spec.parameters)
          if (message.find("'" + parameter.first + "'") != std::string::npos)
            throw parameters->error_at(parameter.first, message);
      if (m.contains("density") && message.find("'density'") != std::string::npos) throw m.error_at("density", message);
      throw m.error(message);
    }
    problem.materials.push_back(std::move(spec));
  }
  if (problem.materials.empty()) throw materials.error("define at least one material ([materials.NAME])");
  materials.reject_unknown_keys();
}

void read_regions_section(const std::optional<CaseTable>& regions, Problem& problem) {
  std::size_t background = 0;
  std::vector<MaterialRegion> shapes;
  if (regions) {
    if (regions->contains("background") || problem.materials.size() > 1) {
      background = material_index(*regions, "background", problem);
    }
    for (const CaseTable& shape : regions->array_of_tables("shapes")) shapes.push_back(read_region(shape, problem));
    regions->reject_unknown_keys();
  } else if (problem.materials.size() > 1) {
    throw CaseError(problem.case_file + ": [regions] with a background material is required when there are several materials");
  }
  const VofMesh vof(problem.mesh);
  problem.fractions = initial_fractions(problem.mesh, vof, problem.materials.size(), background, shapes);
}

}  // namespace mmale
