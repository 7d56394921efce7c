// ProgressLine implementation.
#include "app/progress_line.h"

#include <cstdio>
#include <unistd.h>

namespace terranaut::app {

std::string formatProgress(long done, long total, double elapsed) {
  char buf[128];
  const double fps = elapsed > 0.0 ? static_cast<double>(done) / elapsed : 0.0;
  if (done <= 0 || fps <= 0.0) {
    std::snprintf(buf, sizeof(buf), "frame %ld/%ld", done, total);
  } else {
    const double eta = static_cast<double>(total - done) / fps;
    std::snprintf(buf, sizeof(buf), "frame %ld/%ld  %.1f fps  ETA %.0f s", done, total, fps, eta);
  }
  return buf;
}

ProgressLine::ProgressLine(long total, bool enabled)
    : total_(total), enabled_(enabled), start_(std::chrono::steady_clock::now()), last_(start_) {}

ProgressLine::~ProgressLine() {
  if (drawn_)
    std::fputc('\n', stderr);
}

bool ProgressLine::stderrIsTerminal() {
  return ::isatty(STDERR_FILENO) == 1;
}

void ProgressLine::update(long done) {
  if (!enabled_)
    return;
  const auto now = std::chrono::steady_clock::now();
  if (done < total_ && now - last_ < std::chrono::milliseconds(250))
    return;
  last_ = now;
  const double elapsed = std::chrono::duration<double>(now - start_).count();
  // \033[K clears what a longer previous line left behind.
  std::fprintf(stderr, "\rterranaut: %s\033[K", formatProgress(done, total_, elapsed).c_str());
  std::fflush(stderr);
  drawn_ = true;
}

} // namespace terranaut::app
