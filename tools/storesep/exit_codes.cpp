#include "tools/storesep/exit_codes.hpp"

namespace storesep::cli {
namespace {

constexpr ExitCodeDefinition kExitCodes[] = {
    {kExitOk, "ok", "the command did its job (for run and sweep: every trajectory finished, whatever its verdict; for envelope: "
     "the envelope was computed, whatever its cells' verdicts; for refine: the round's runs were appended, or "
     "there was nothing to refine; for merge and status: every run of the study is there)",
     "all"},
    {kExitInternalError, "internal_error",
     "an environment fault or a bug: a file that cannot be written, an output another sweep is writing, an "
     "exception nothing expected, for report a missing Python interpreter or a failing page generator (its "
     "stderr is passed on); the message says what",
     "all"},
    {kExitInvalidInput, "invalid_input",
     "bad input: a configuration, spec or results file that breaks a rule (the message names the file, the JSON "
     "pointer and the rule), a command line that is rejected (an unknown or missing option or argument, a value that "
     "does not convert; the usage message says which), an unusable option or output path, a file that is not a study "
     "results file or an envelope axis it does not have, a refine axis that is not a numeric sweep axis of a grid or "
     "zip study, a refine log left by another round, shard files that do not merge (another spec, build or partition, "
     "a run in two of them, runs missing without --allow-partial: the message names the runs); nothing already computed "
     "is lost",
     "all"},
    {kExitRunsFailed, "runs_failed",
     "the trajectory (run) or at least one run of the study (sweep) failed: it went non-finite, its integrator "
     "gave up or its case could not be built; its verdict is undetermined and the results record its status and "
     "message; for merge --allow-partial: the merged file lacks the runs it lists, and for status: runs of the "
     "study are not done yet (missing from every file given)",
     "run, sweep, merge, status"},
    {kExitNotReproduced, "not_reproduced",
     "the recomputed run differs from the stored one (the output says where)", "rerun"},
};

}  // namespace

std::span<const ExitCodeDefinition> ExitCodeDefinitions() { return kExitCodes; }

}  // namespace storesep::cli
