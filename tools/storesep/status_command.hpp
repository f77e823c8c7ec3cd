#pragma once
// `storesep status OUT*.h5 [--json]`: how far a study is, per results file, shard file or study in
// progress (OUT.log), and for the shards of one study together (sweep/study_status.hpp).

#include <iosfwd>
#include <string>
#include <vector>

namespace storesep::cli {

struct StatusRequest {
  std::vector<std::string> files;  ///< OUT, OUT.log, OUT.tmp, OUT.lock or OUT.progress.json
  bool json = false;
};

/// Exit status (exit_codes.hpp): ok when every run of the study is done (failed ones included) and
/// written; incomplete when runs are missing or still running; invalid_input for an argument that
/// is neither a results file nor a log.
int RunStatus(const StatusRequest& request, std::ostream& out, std::ostream& err);

}  // namespace storesep::cli
