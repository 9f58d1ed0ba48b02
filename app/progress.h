#pragma once
// Progress of a long headless job on stderr — a run, a comparison, a sweep, the paper
// report: on a terminal a bar with the count, the rate and the time left, redrawn in
// place; otherwise plain lines, at most one a second; nothing for a job that ends within
// about a second.

#include <cstdint>
#include <cstdio>
#include <functional>
#include <string>

namespace fpi::app {

// "45 s", "2 min 52 s", "3 h 05 min".
std::string formatDuration(double seconds);

// "5.1 M cycles/s", "850 k cycles/s", "12 runs/s", "0.4 runs/s".
std::string formatRate(double perSecond, const std::string& unit);

// "12% (120000000 of 1000000000 cycles), 5.1 M cycles/s, 2 min 52 s left".
std::string progressLine(std::uint64_t done, std::uint64_t total, const std::string& unit, double elapsed_s);

class Progress {
 public:
  using Clock = std::function<double()>;  // seconds since the job started

  // `unit` is what is counted, in the plural ("cycles", "runs"); writes to stderr, as a
  // bar when stderr is a terminal. A `label` ("presets") goes before each line.
  explicit Progress(std::uint64_t total, std::string unit, std::string label = {});
  Progress(std::uint64_t total, std::string unit, std::FILE* out, bool terminal, Clock clock, std::string label = {});
  ~Progress();  // finish()
  Progress(const Progress&) = delete;
  Progress& operator=(const Progress&) = delete;

  // `done` of the total so far. Cheap enough to call every few thousand cycles; not
  // thread-safe (a sweep calls it under its lock).
  void update(std::uint64_t done);
  // A text after the count, rate and time left of every line from now on (", best
  // rms_error 0.0123"); empty: none.
  void setNote(std::string note) { note_ = std::move(note); }
  // Erases the bar so that a line can be printed; the next update draws it again.
  void clear();
  // Draws the bar's final state and ends its line; lines need no end.
  void finish();

  static constexpr double kQuietStart_s = 1.0;     // nothing is shown before this
  static constexpr double kLineInterval_s = 1.0;   // plain lines, at most one per interval
  static constexpr double kBarInterval_s = 0.1;    // the bar, redrawn at most this often

 private:
  void drawBar(std::uint64_t done, double now_s);

  std::uint64_t total_;
  std::string unit_;
  std::string prefix_;  // "label: ", or nothing
  std::string note_;    // after the line, or nothing
  std::FILE* out_;
  bool terminal_;
  Clock clock_;
  std::uint64_t done_ = 0;
  bool shown_ = false;         // anything shown yet
  double lastShown_s_ = 0.0;   // when it was last shown
  bool barOnScreen_ = false;
  bool finished_ = false;
};

}  // namespace fpi::app
