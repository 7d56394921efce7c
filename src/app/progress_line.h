// ProgressLine: "frame i/N, fps, ETA" on stderr for long --frames runs, redrawn in place (\r) at
// most a few times a second and only when stderr is a terminal, so logs and tests stay clean.
#pragma once

#include <chrono>
#include <string>

namespace terranaut::app {

// The line's text (no \r): "frame 37/240  4.1 fps  ETA 49 s"; ETA from the mean rate so far.
std::string formatProgress(long done, long total, double elapsedSeconds);

class ProgressLine {
public:
  // enabled: normally isatty(stderr) && total > 1 (see stderrIsTerminal()).
  ProgressLine(long total, bool enabled);
  ~ProgressLine();        // ends the line so later messages start on their own
  void update(long done); // frames finished so far
  static bool stderrIsTerminal();

private:
  long total_;
  bool enabled_, drawn_ = false;
  std::chrono::steady_clock::time_point start_, last_;
};

} // namespace terranaut::app
