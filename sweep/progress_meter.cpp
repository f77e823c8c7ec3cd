#include "sweep/progress_meter.hpp"

#include <cmath>
#include <cstdio>
#include <ostream>

namespace storesep::sweep {

ProgressMeter::ProgressMeter(std::ostream& out, bool terminal, std::size_t total, std::size_t already_done,
                             double plain_interval_s)
    : out_(out),
      terminal_(terminal),
      total_(total),
      done_(already_done),
      interval_s_(terminal ? 0.2 : plain_interval_s),
      start_(std::chrono::steady_clock::now()),
      last_print_(start_) {}

std::string ProgressMeter::Line() const {
  const double elapsed = std::chrono::duration<double>(std::chrono::steady_clock::now() - start_).count();
  const double rate = elapsed > 0.0 ? static_cast<double>(done_here_) / elapsed : 0.0;
  char text[200];
  const double percent = total_ ? 100.0 * static_cast<double>(done_) / static_cast<double>(total_) : 100.0;
  std::string eta = "ETA --";
  if (rate > 0.0) {
    const double seconds = static_cast<double>(total_ - done_) / rate;
    char buffer[64];
    if (seconds < 120) std::snprintf(buffer, sizeof buffer, "ETA %.0f s", seconds);
    else if (seconds < 7200) std::snprintf(buffer, sizeof buffer, "ETA %.0f min", seconds / 60);
    else std::snprintf(buffer, sizeof buffer, "ETA %.1f h", seconds / 3600);
    eta = buffer;
  }
  std::snprintf(text, sizeof text, "%zu/%zu runs (%.1f %%), %.3g runs/s, %s, %zu failed", done_, total_, percent, rate,
                eta.c_str(), failed_);
  return text;
}

void ProgressMeter::Print(bool final) {
  if (terminal_) {
    out_ << '\r' << Line() << "\x1b[K" << (final ? "\n" : "") << std::flush;
  } else {
    out_ << Line() << '\n' << std::flush;
  }
  last_print_ = std::chrono::steady_clock::now();
}

void ProgressMeter::RunFinished(bool failed) {
  ++done_;
  ++done_here_;
  if (failed) ++failed_;
  const double since = std::chrono::duration<double>(std::chrono::steady_clock::now() - last_print_).count();
  if (since >= interval_s_) Print(false);
}

void ProgressMeter::Finish() { Print(true); }

}  // namespace storesep::sweep
