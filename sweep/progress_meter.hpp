#pragma once
// Progress of a long study on stderr: runs done/total, rate, ETA and failures so far. On a
// terminal one line is rewritten in place (at most 5 times a second); otherwise a plain line is
// printed every `plain_interval_s`, so logs of overnight batch jobs stay short.
//
// Thread safety: not thread-safe; the executor calls it from its writer thread only.

#include <chrono>
#include <cstddef>
#include <iosfwd>
#include <string>

namespace storesep::sweep {

class ProgressMeter {
 public:
  /// `already_done` runs (from a resumed log) count as done but not in the rate.
  ProgressMeter(std::ostream& out, bool terminal, std::size_t total, std::size_t already_done,
                double plain_interval_s = 10.0);
  void RunFinished(bool failed);
  /// Prints the final line.
  void Finish();
  /// The current line, e.g. "1200/5000 runs (24.0 %), 310 runs/s, ETA 12 s, 3 failed".
  std::string Line() const;

 private:
  void Print(bool final);
  std::ostream& out_;
  bool terminal_;
  std::size_t total_, done_, failed_ = 0, done_here_ = 0;
  double interval_s_;
  std::chrono::steady_clock::time_point start_, last_print_;
};

}  // namespace storesep::sweep
