#include "pilepick/core/progress.h"

#include <cstdio>

namespace pilepick {

Progress::Progress(std::string what, std::size_t total, bool quiet)
    : what_(std::move(what)), total_(total), quiet_(quiet), start_(std::chrono::steady_clock::now()), last_draw_(start_) {}

double Progress::elapsed() const {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - start_).count();
}

void Progress::tick(std::size_t n) {
  std::lock_guard<std::mutex> lock(mutex_);
  done_ += n;
  const auto now = std::chrono::steady_clock::now();
  if (!quiet_ && now - last_draw_ > std::chrono::milliseconds(250)) {
    last_draw_ = now;
    draw(false);
  }
}

void Progress::finish() {
  std::lock_guard<std::mutex> lock(mutex_);
  draw(true);
}

void Progress::draw(bool last) {
  const double t = elapsed();
  const double rate = t > 0 ? done_ / t : 0;
  const double left = rate > 0 ? (total_ - done_) / rate : 0;
  constexpr int kWidth = 24;
  const int filled = total_ ? static_cast<int>(kWidth * done_ / total_) : kWidth;
  std::string bar(filled, '#');
  bar.resize(kWidth, '.');
  std::fprintf(stderr, "\r[%s] %zu/%zu %s  %.2f %s/s  %s %.0f s%s", bar.c_str(), done_, total_, what_.c_str(), rate,
               what_.c_str(), last ? "took" : "ETA", last ? t : left, last ? "\n" : "   ");
  std::fflush(stderr);
}

}  // namespace pilepick
