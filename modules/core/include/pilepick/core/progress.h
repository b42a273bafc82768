#pragma once
/// \file
/// \brief A progress line for long work: done / total, rate and time left, redrawn on
/// stderr at most a few times a second. Safe to tick from several threads.
#include <chrono>
#include <cstddef>
#include <mutex>
#include <string>

namespace pilepick {

class Progress {
public:
  /// \brief `what` names the unit ("scenes"); `quiet` prints only the closing line.
  Progress(std::string what, std::size_t total, bool quiet = false);
  /// \brief Counts `n` more done and redraws when due.
  void tick(std::size_t n = 1);
  /// \brief Draws the last line and ends it.
  void finish();
  /// \brief Seconds since construction.
  double elapsed() const;

private:
  void draw(bool last);

  std::string what_;
  std::size_t total_, done_ = 0;
  bool quiet_;
  std::chrono::steady_clock::time_point start_, last_draw_;
  std::mutex mutex_;
};

}  // namespace pilepick
