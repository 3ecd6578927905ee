#include "app/command_line.hpp"

#include <filesystem>
#include <vector>

namespace mmale {

const char* usage_text() {
  return "usage: mmale CASE.toml [--output DIR] [--quiet] [--restart CHECKPOINT]\n"
         "       mmale --check CASE.toml\n"
         "       mmale --help | --version\n"
         "\n"
         "Runs the multi-material ALE case CASE.toml (schema: data/cases/README.md) and\n"
         "writes DIR/<case>_NNNN.vtu, DIR/<case>.pvd, DIR/history.csv and DIR/mmale.log.\n"
         "\n"
         "  --output DIR  output directory (default: <case>.out in the working directory)\n"
         "  --quiet       no progress or log lines on the console (errors only)\n"
         "  --restart CHECKPOINT\n"
         "                continue the run saved in CHECKPOINT (DIR/<case>.checkpoint, written\n"
         "                every [output] checkpoint_interval steps and on SIGINT/SIGTERM)\n"
         "  --check       validate the case file and the mesh, run nothing\n"
         "  --help        this text\n"
         "  --version     mmale's version and those of the libvof and libmixture it loaded\n"
         "\n"
         "Exit status: 0 success, 1 invalid case, 2 usage error, 3 the run failed.\n";
}

CommandLine parse_command_line(int argc, const char* const* argv) {
  CommandLine c;
  std::vector<std::string> positional;
  bool check = false;
  for (int i = 1; i < argc; ++i) {
    const std::string arg = argv[i];
    if (arg == "--help" || arg == "-h") return CommandLine{CommandLine::Mode::help, "", "", false, ""};
    if (arg == "--version") return CommandLine{CommandLine::Mode::version, "", "", false, ""};
    if (arg == "--check") {
      check = true;
    } else if (arg == "--quiet" || arg == "-q") {
      c.quiet = true;
    } else if (arg == "--output" || arg == "-o") {
      if (i + 1 >= argc) throw UsageError(arg + " needs a directory");
      c.output_dir = argv[++i];
      if (c.output_dir.empty()) throw UsageError(arg + " needs a non-empty directory name");
    } else if (arg == "--restart") {
      if (i + 1 >= argc) throw UsageError(arg + " needs a checkpoint file");
      c.restart = argv[++i];
      if (c.restart.empty()) throw UsageError(arg + " needs a non-empty file name");
    } else if (!arg.empty() && arg[0] == '-') {
      throw UsageError("unknown option '" + arg + "'");
    } else {
      positional.push_back(arg);
    }
  }
  if (positional.size() != 1) {
    throw UsageError(positional.empty() ? "no case file given" : "more than one case file given ('" + positional[1] + "')");
  }
  c.case_path = positional[0];
  c.mode = check ? CommandLine::Mode::check : CommandLine::Mode::run;
  if (check && !c.output_dir.empty()) throw UsageError("--check writes nothing: --output does not apply");
  if (check && !c.restart.empty()) throw UsageError("--check runs nothing: --restart does not apply");
  if (c.output_dir.empty()) c.output_dir = std::filesystem::path(c.case_path).stem().string() + ".out";
  return c;
}

}  // namespace mmale
