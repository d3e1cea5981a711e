#include "pipeline/progress.h"

#include <unistd.h>

#include <chrono>

namespace sp {

namespace {
double nowSeconds() {
  using namespace std::chrono;
  return duration<double>(steady_clock::now().time_since_epoch()).count();
}
}  // namespace

void StreamProgress::start(const std::string& label, long total) {
  label_ = label;
  total_ = total > 0 ? total : 1;
  done_ = 0;
  lastDecile_ = -1;
  startSeconds_ = nowSeconds();
  update(0);
}

void StreamProgress::update(long done) {
  done_ = done;
  double fraction = static_cast<double>(done_) / static_cast<double>(total_);
  if (terminal_) {
    const int width = 30;
    int filled = static_cast<int>(fraction * width + 0.5);
    double elapsed = nowSeconds() - startSeconds_;
    double eta = fraction > 0 ? elapsed * (1 - fraction) / fraction : 0;
    std::fprintf(stream_, "\r%-10s [%.*s%*s] %ld/%ld  %.0fs left ", label_.c_str(), filled,
                 "==============================", width - filled, "", done_, total_, eta);
    std::fflush(stream_);
  } else {
    int decile = static_cast<int>(fraction * 10);
    if (decile != lastDecile_) {
      lastDecile_ = decile;
      std::fprintf(stream_, "%s: %ld/%ld (%d%%)\n", label_.c_str(), done_, total_, decile * 10);
      std::fflush(stream_);
    }
  }
}

void StreamProgress::finish() {
  if (terminal_) {
    std::fprintf(stream_, "\r%*s\r", 70, "");
    std::fflush(stream_);
  }
}

std::unique_ptr<Progress> makeStderrProgress() {
  return std::make_unique<StreamProgress>(stderr, ::isatty(STDERR_FILENO) != 0);
}

}  // namespace sp
