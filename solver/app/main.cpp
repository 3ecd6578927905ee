// mmale: the implicit multi-material ALE solver of Aubram, Savidis &
// Rackwitz (2015) for the case file given on the command line.
#include <cstdio>
#include <exception>
#include <filesystem>
#include <memory>
#include <new>
#include <optional>
#include <string>
#include <unistd.h>

#include "app/checkpoint.hpp"
#include "app/command_line.hpp"
#include "app/interruption.hpp"
#include "app/problem_summary.hpp"
#include "app/run_case.hpp"
#include "app/run_log.hpp"
#include "output/history_plot.hpp"
#include "case/case_error.hpp"
#include "case/case_reader.hpp"
#include "fem/time_text.hpp"
#include "output/output_directory.hpp"
#include "mixture/mixture.h"
#include "vof/vof.h"

namespace {

constexpr int exit_invalid_case = 1, exit_usage = 2, exit_run_failed = 3;

// The message and exit status of an exception in a phase of the run: an
// allocation failure is the machine's limit, not an invalid case (exit 3),
// and says in which phase it happened ("bad_alloc" alone said nothing).
int failed(mmale::RunLog& log, const std::exception& e, int status, const std::string& phase) {
  if (dynamic_cast<const std::bad_alloc*>(&e) != nullptr) {
    log.error("out of memory " + phase + ": the case needs more memory than this process may use");
    return exit_run_failed;
  }
  log.error(e.what());
  return status;
}

std::string mesh_size(const mmale::Problem& problem) {
  return "(" + std::to_string(problem.mesh.n_nodes()) + " nodes, " + std::to_string(problem.mesh.n_elements()) +
         " elements)";
}

// --restart: the checkpoint, checked against the case, restores the
// simulation's state (throws std::exception with the reason if it cannot).
mmale::Checkpoint restore_checkpoint(const std::string& path, const mmale::Problem& problem,
                                     mmale::Simulation& simulation) {
  using namespace mmale;
  Checkpoint checkpoint = read_checkpoint(path);
  check_checkpoint_matches(checkpoint, case_identity(problem, column_names(history_specs(problem))), path);
  if (checkpoint.loop.time >= problem.time.end_time) {
    throw std::runtime_error("the checkpoint '" + path + "' is at t = " + time_text(checkpoint.loop.time) +
                             " s, not before time.end = " + time_text(problem.time.end_time) +
                             " s: nothing to continue (raise time.end to extend the run)");
  }
  simulation.restore(std::move(checkpoint.simulation));
  return checkpoint;
}

// The log's first lines: versions, the problem, what the output directory held.
void log_start(mmale::RunLog& log, const mmale::Problem& problem, const mmale::OutputDirectory& output,
               const std::string& output_dir, const std::optional<mmale::Checkpoint>& restart,
               const std::string& restart_path) {
  using namespace mmale;
  log.info(std::string("mmale ") + MMALE_VERSION + " (libvof " + vof_version_string() + ", libmixture " +
           mixture_version_string() + "), started " + utc_timestamp());
  if (restart) {
    log.info("restarted from " + restart_path + " (" + restart->written_by + ") at t = " +
             time_text(restart->loop.time) + " s after step " +
             std::to_string(restart->loop.summary.accepted_steps));
    int missing = 0;
    for (const PvdDataSet& d : restart->results.datasets)
      missing += std::filesystem::exists(output_dir + "/" + d.file) ? 0 : 1;
    if (missing > 0) {
      log.info(std::to_string(missing) + " result files of the run before the checkpoint are not in " + output_dir +
               "; the collection lists them");
    }
  }
  std::string summary = describe_problem(problem);
  summary.pop_back();  // the log adds the line end
  log.info(summary);
  if (output.removed() > 0)
    log.info("removed " + std::to_string(output.removed()) + " result files and temporaries of an earlier run from " +
             output_dir);
}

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
    return failed(log, e, exit_invalid_case, "reading the case file " + command.case_path);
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
    return failed(log, e, exit_invalid_case, "setting up the problem " + mesh_size(problem));
  }
  std::optional<Checkpoint> restart;
  try {
    if (!command.restart.empty()) restart = restore_checkpoint(command.restart, problem, *simulation);
  } catch (const std::exception& e) {
    return failed(log, e, exit_invalid_case, "reading the checkpoint " + command.restart);
  }
  try {
    const OutputDirectory output(command.output_dir, std::filesystem::path(problem.case_file).stem().string(),
                                 restart ? restart->results.n_outputs : 0);
    log.open_file(command.output_dir + "/mmale.log", restart.has_value());
    log_start(log, problem, output, command.output_dir, restart, command.restart);
    const InterruptionGuard interruptions;
    run_case(problem, *simulation, command.output_dir, log, restart ? &*restart : nullptr);
  } catch (const Interrupted& e) {  // SIGINT, SIGTERM: stopped between steps, files complete
    log.info(e.what());
    return 128 + e.signal();
  } catch (const std::exception& e) {  // StepFailure, I/O errors
    return failed(log, e, exit_run_failed, "during the run " + mesh_size(problem));
  }
  return 0;
}
