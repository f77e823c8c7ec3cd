#pragma once
// A whole study from plan to results file, with crash safety and resume: outcomes go to the
// completion log OUT.log (OUT = the output path, e.g. out.h5.log); when every run is logged the
// HDF5 file is written as OUT.tmp, fsynced and renamed to OUT, and the log removed. Running the
// same spec again on an OUT whose log exists resumes: logged runs are skipped, the others run.
// The scheme: results_schema/hdf5_layout.md, "Crash safety and resume".
//
// Thread safety: one RunStudy per output path at a time; the CLI holds sweep/output_lock.hpp's lock
// for that, RunStudy itself does not lock.

#include <cstddef>
#include <filesystem>
#include <functional>
#include <iosfwd>
#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

#include "sweep/executor.hpp"
#include "sweep/planner.hpp"
#include "sweep/results_file.hpp"

namespace storesep::sweep {

struct StudyOptions {
  int threads = 0;
  RunFunctionFactory make_run;
  FlowBuilder build_flow = CachedFlowBuilder();  ///< one body-fit cache per StudyOptions
  ResultsFileInfo info;
  std::ostream* progress = nullptr;  ///< null: no progress lines
  bool progress_terminal = false;
  /// Stop after this many runs without writing the results file (tests of interruption).
  std::optional<std::size_t> max_runs;
  /// Run only the shard's runs (sweep/shard_partition.hpp): the log and the file hold them alone,
  /// the file is written by WriteShardResultsFile. The log's header carries a hash of the spec and
  /// the shard's runs, so a log of another shard or partition is refused like one of another spec.
  std::optional<ShardRecord> shard;
};

struct StudyOutcome {
  std::size_t runs = 0;          ///< of the study, or of the shard
  std::size_t resumed = 0;       ///< runs found in the log at start
  std::size_t executed = 0;      ///< outcomes recorded by this call
  std::size_t failed = 0;        ///< failed runs of the whole study (logged ones included)
  std::size_t flows_built = 0;   ///< by this call
  std::size_t wing_solutions_built = 0;  ///< by this call
  bool complete = false;         ///< the results file was written
  /// Flows of the whole study (logged ones included) whose peak local Mach number exceeds 1.
  std::vector<FlowOutcome> supercritical_flows;
};

/// A fault of the environment rather than of the input (the CLI exits internal_error for it):
/// e.g. the completion log removed while the study ran, or a full disk.
class StudyEnvironmentError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

/// The completion log and temporary file names of an output path.
std::filesystem::path LogPathOf(const std::filesystem::path& output);
std::filesystem::path TemporaryPathOf(const std::filesystem::path& output);

/// Throws std::runtime_error when OUT exists already (a finished study: remove it to run again)
/// or its log belongs to another spec; StudyEnvironmentError when the log vanished while it ran, or
/// when a write to it failed (a full disk: the workers stop at once and the runs logged are kept),
/// or when the results file cannot be written (every run is logged then).
StudyOutcome RunStudy(const StudyPlan& plan, const std::filesystem::path& output, const StudyOptions& options);

/// A refinement round's completion log and temporary file beside the study's results file
/// (RESULTS.h5.refine.log, RESULTS.h5.refine.tmp).
std::filesystem::path RefinementLogPathOf(const std::filesystem::path& results);
std::filesystem::path RefinementTemporaryPathOf(const std::filesystem::path& results);

struct RefinementTarget {
  RefinementRound round;
  /// Called with the round's finished file (RESULTS.h5.refine.tmp) before it replaces the study's
  /// file, e.g. to record the boundary after the round in it; an exception keeps the log and the
  /// study's file as they are.
  std::function<void(const std::filesystem::path&)> before_replace;
};

/// Runs a refinement round (`round_plan`: PlanStudy with first_run_id = the file's run count) the way
/// RunStudy runs a sweep, with the log RefinementLogPathOf(results) (a resumed round skips what it
/// logged; a log of another round is refused), and when every run is logged writes the study
/// continued by the round (AppendResultsFile) into RefinementTemporaryPathOf(results), fsyncs it and
/// renames it over `results`. Until then `results` is never touched. Throws as RunStudy.
StudyOutcome RunRefinementRound(const StudyPlan& round_plan, const std::filesystem::path& results,
                                const StudyOptions& options, const RefinementTarget& target);

}  // namespace storesep::sweep
