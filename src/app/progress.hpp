#pragma once
// Progress of a long run: done/total, rate and time left on stderr; silent when quiet. On a terminal
// one line redrawn at most 10 times a second; otherwise (a log file, a batch job) a line of its own
// at most once a second and at the end, or with line_per_update one for every update (SUMO: every
// finished day, so that a log shows each day of a slow run).
#include <chrono>
#include <mutex>
#include <string>

namespace ergopark::app {

class Progress {
 public:
  Progress(std::string unit, std::size_t total, bool quiet, bool line_per_update = false);
  ~Progress();
  Progress(const Progress&) = delete;
  Progress& operator=(const Progress&) = delete;

  void update(std::size_t done);  // thread-safe
  void finish();                  // ends the progress line, if one was drawn

 private:
  void draw(std::size_t done);

  std::string unit_;
  std::size_t total_;
  bool enabled_;
  bool terminal_;
  bool line_per_update_;
  bool drawn_ = false;
  std::chrono::steady_clock::time_point start_, last_;
  std::mutex mutex_;
};

}  // namespace ergopark::app
