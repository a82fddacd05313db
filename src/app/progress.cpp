#include "app/progress.hpp"

#include <fmt/format.h>

#include <cstdio>
#include <unistd.h>

namespace ergopark::app {

Progress::Progress(std::string unit, std::size_t total, bool quiet, bool line_per_update)
    : unit_(std::move(unit)), total_(total), enabled_(!quiet), terminal_(::isatty(STDERR_FILENO) != 0),
      line_per_update_(line_per_update && !terminal_),
      start_(std::chrono::steady_clock::now()), last_(start_) {}

Progress::~Progress() { finish(); }

void Progress::finish() {
  std::lock_guard lock(mutex_);
  if (drawn_) std::fputs("\n", stderr);
  drawn_ = false;
}

void Progress::update(std::size_t done) {
  if (!enabled_) return;
  std::lock_guard lock(mutex_);
  const auto now = std::chrono::steady_clock::now();
  if (done < total_ && !line_per_update_ &&
      now - last_ < (terminal_ ? std::chrono::milliseconds(100) : std::chrono::seconds(1)))
    return;
  last_ = now;
  draw(done);
}

void Progress::draw(std::size_t done) {
  const double elapsed = std::chrono::duration<double>(std::chrono::steady_clock::now() - start_).count();
  const double rate = elapsed > 0.0 ? static_cast<double>(done) / elapsed : 0.0;
  const double left = rate > 0.0 ? static_cast<double>(total_ - done) / rate : 0.0;
  if (!terminal_) {
    fmt::print(stderr, "progress: {}/{} {}, {:.1f} {}/s, {:.0f} s left\n", done, total_, unit_, rate, unit_, left);
    return;
  }
  fmt::print(stderr, "\r{}/{} {}  {:.1f} {}/s  {:.0f} s left   ", done, total_, unit_, rate, unit_, left);
  std::fflush(stderr);
  drawn_ = true;
}

}  // namespace ergopark::app
