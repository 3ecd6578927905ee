// Fuzz target: the case reader (solver/case/case_reader.hpp), TOML text to
// a validated Problem, with every section's validation and the material
// checks through libmixture.
//
// Its contract: a Problem, or a CaseError whose message starts with the
// case file's path (then line, column and key path). Any other exception
// escapes and libFuzzer reports it (uncaught exception: abort); sanitizer
// reports, out-of-memory and time-outs are failures too.
//
// The text is written to cases/fuzz.toml in a scratch directory that
// mirrors data/ (links to its entries, data/cases entry by entry), so the
// relative mesh paths of the seed cases ("strip_footing.msh",
// "../meshes/two_materials.msh") resolve as in data/cases.
#include <cstdint>
#include <filesystem>
#include <string>
#include <string_view>
#include <utility>

#include <toml++/toml.h>

#include "case/case_error.hpp"
#include "case/case_reader.hpp"
#include "fuzz_support.hpp"

namespace {

namespace fs = std::filesystem;

// Rectangle meshes of more cells are skipped: they are valid (the reader
// allows 2e7 elements), and reading them takes time and memory in
// proportion, which libFuzzer would report as slow units or out-of-memory.
constexpr std::int64_t max_rectangle_cells = 4096;

fs::path mirror_data_directory(const fs::path& root) {
  const fs::path data = MMALE_DATA_DIR;
  for (const fs::directory_entry& entry : fs::directory_iterator(data)) {
    if (entry.path().filename() != "cases") fs::create_directory_symlink(entry.path(), root / entry.path().filename());
  }
  fs::create_directory(root / "cases");
  for (const fs::directory_entry& entry : fs::directory_iterator(data / "cases")) {
    fs::create_symlink(entry.path(), root / "cases" / entry.path().filename());
  }
  return root / "cases" / "fuzz.toml";
}

// The cells of one direction of [mesh]: n<axis>, or the count of the
// explicit node lines <axis>_lines less one; 0 if neither is given.
std::int64_t cells(const toml::node_view<const toml::node>& mesh, const std::string& axis) {
  if (const auto n = mesh["n" + axis].value<std::int64_t>()) return *n;
  if (const toml::array* lines = mesh[axis + "_lines"].as_array()) return static_cast<std::int64_t>(lines->size()) - 1;
  return 0;
}

bool large_rectangle(std::string_view text) {
  toml::table root;
  try {
    root = toml::parse(text);
  } catch (const toml::parse_error&) {
    return false;  // the reader's own error
  }
  const toml::node_view<const toml::node> mesh = std::as_const(root)["mesh"];
  const std::int64_t nx = cells(mesh, "x"), ny = cells(mesh, "y");
  return nx > 0 && ny > 0 && nx > max_rectangle_cells / ny;
}

// A path through a device or /proc (/dev/zero, /proc/self/fd/0) would be
// read without end: such inputs are skipped.
bool names_a_device(std::string_view text) {
  return text.find("/dev/") != std::string_view::npos || text.find("/proc/") != std::string_view::npos;
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  static const fuzz::ScratchDirectory scratch;
  static const std::string path = mirror_data_directory(scratch.path()).string();
  const std::string_view text(reinterpret_cast<const char*>(data), size);
  if (names_a_device(text) || large_rectangle(text)) return -1;  // -1: not added to the corpus
  fuzz::write_file(path, data, size);
  try {
    mmale::read_case(path);
  } catch (const mmale::CaseError& e) {
    fuzz::require(std::string(e.what()).starts_with(path + ":"), std::string("error without the path: ") + e.what());
  }
  return 0;
}
