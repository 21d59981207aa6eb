#pragma once
// Live progress of a run on the terminal: a progress bar with ETA and a line of agglomerate
// statistics, or (with --json) one JSON object per stats frame for scripts.

#include <cstdio>
#include <string>

#include "hotbed/sim/run.h"

namespace hotbed::cli {

class ProgressPrinter : public sim::Observer {
 public:
  ProgressPrinter(bool json, std::FILE* out);
  void on_frame(const stats::FrameStats& frame, const sim::Progress& progress) override;
  void on_log(const std::string& line) override;
  void on_alarm(const sim::Alarm& alarm) override;
  /// Ends the live line so later output starts on a fresh one.
  void close();

 private:
  bool json_;
  bool live_;  ///< rewrite one line in place (a terminal) instead of printing a line per frame
  std::FILE* out_;
  bool line_open_ = false;
};

/// "1h02m", "3m05s", "42s".
std::string format_duration(double seconds);

}  // namespace hotbed::cli
