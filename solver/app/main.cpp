// mmale: the implicit multi-material ALE solver of Aubram, Savidis &
// Rackwitz (2015) for the case file given on the command line.
#include <cstdio>
#include <exception>
#include <filesystem>
#include <memory>
#include <string>
#include <unistd.h>

#include "app/command_line.hpp"
#include "app/interruption.hpp"
#include "app/problem_summary.hpp"
#include "app/run_case.hpp"
#include "app/run_log.hpp"
#include "output/history_plot.hpp"
#include "case/case_error.hpp"
#include "case/case_reader.hpp"
#include "output/output_directory.hpp"
#include "mixture/mixture.h"
#include "vof/vof.h"

namespace {

constexpr int exit_invalid_case = 1, exit_usage = 2, exit_run_failed = 3;

}  // namespace

int main(int argc, char** argv) {
  using namespace mmale;
  CommandLine command;
  try {
    command = parse_command_line(argc, argv);
  } catch (const UsageError& e) {
    std::fprintf(stderr, "mmale: %s\n%s", e.what(), usage_text());
    return exit_usage;
  }
  if (command.mode == CommandLine::Mode::help) {
    std::fputs(usage_text(), stdout);
    return 0;
  }
  if (command.mode == CommandLine::Mode::version) {
    std::printf("mmale %s\nlibvof %s\nlibmixture %s\n", MMALE_VERSION, vof_version_string(), mixture_version_string());
    return 0;
  }
  RunLog log(isatty(fileno(stdout)) != 0, command.quiet);
  Problem problem;
  try {
    problem = read_case(command.case_path);
  } catch (const std::exception& e) {
    log.error(e.what());
    return exit_invalid_case;
  }
  if (command.mode == CommandLine::Mode::check) {
    std::printf("%s: valid\n%s", command.case_path.c_str(), describe_problem(problem).c_str());
    return 0;
  }
  // The core's set-up (materials, initial state, supports) rejects what the
  // case reader cannot see: an invalid case, exit 1.
  std::unique_ptr<Simulation> simulation;
  try {
    simulation = std::make_unique<Simulation>(problem);
    // History columns the reader cannot check (the fields of an
    // element_field column are known once the materials are): each is
    // evaluated once on the initial state.
    for (const HistorySpec& spec : problem.output.history) simulation->history_value(spec);
    if (problem.output.plot && !gnuplot_available())
      throw std::runtime_error("output.plot = true needs gnuplot on the PATH (Debian package gnuplot-nox)");
  } catch (const std::exception& e) {
    log.error(e.what());
    return exit_invalid_case;
  }
  try {
    const OutputDirectory output(command.output_dir, std::filesystem::path(problem.case_file).stem().string());
    log.open_file(command.output_dir + "/mmale.log");
    log.info(std::string("mmale ") + MMALE_VERSION + " (libvof " + vof_version_string() + ", libmixture " +
             mixture_version_string() + ")");
    std::string summary = describe_problem(problem);
    summary.pop_back();  // the log adds the line end
    log.info(summary);
    if (output.removed() > 0)
      log.info("removed " + std::to_string(output.removed()) + " result files and temporaries of an earlier run from " +
               command.output_dir);
    const InterruptionGuard interruptions;
    run_case(problem, *simulation, command.output_dir, log);
  } catch (const Interrupted& e) {  // SIGINT, SIGTERM: stopped between steps, files complete
    log.info(e.what());
    return 128 + e.signal();
  } catch (const std::exception& e) {  // StepFailure, I/O errors
    log.error(e.what());
    return exit_run_failed;
  }
  return 0;
}
