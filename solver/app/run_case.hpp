// A run of a validated problem: the Simulation (the Lagrangian core) driven
// by the time loop, with the result files, the log and the checkpoints
// (app/checkpoint.hpp), from the start or from a checkpoint.
#pragma once

#include <string>
#include <vector>

#include "app/run_log.hpp"
#include "fem/simulation.hpp"
#include "model/problem.hpp"

namespace mmale {

struct Checkpoint;

/// The history columns of a run: the case's, then standard_history's.
std::vector<HistorySpec> history_specs(const Problem& problem);
std::vector<std::string> column_names(const std::vector<HistorySpec>& history);
/// DIR/STEM.checkpoint, where a run writes its checkpoints.
std::string checkpoint_path(const Problem& problem, const std::string& output_dir);

/// Runs the problem from the state of `simulation` (set up from it, or
/// restored from `restart`, whose record of the result files the run then
/// continues), writing into output_dir; throws StepFailure when dt falls
/// below dt_min, Interrupted after SIGINT/SIGTERM (with a checkpoint
/// written) and std::exception on I/O failures.
void run_case(const Problem& problem, Simulation& simulation, const std::string& output_dir, RunLog& log,
              const Checkpoint* restart);

}  // namespace mmale
