#pragma once
// `storesep merge OUT.shard-*.h5 -o OUT.h5 [--allow-partial]`: the shard files of one study joined
// into the file a single machine's sweep writes (sweep/shard_merge.hpp).

#include <iosfwd>
#include <string>
#include <vector>

namespace storesep::cli {

struct MergeRequest {
  std::vector<std::string> shard_files;
  std::string output;
  bool allow_partial = false;
};

/// Exit status (exit_codes.hpp): ok when complete; invalid_input when shards are missing (without
/// --allow-partial), duplicated or mismatched, each problem named with its runs; incomplete when
/// --allow-partial wrote the runs present; internal_error when a file cannot be read or written.
int RunMerge(const MergeRequest& request, std::ostream& out, std::ostream& err);

}  // namespace storesep::cli
