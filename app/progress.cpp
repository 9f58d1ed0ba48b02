#include "app/progress.h"

#include <algorithm>
#include <chrono>
#include <cmath>

#include <unistd.h>

namespace fpi::app {

std::string formatDuration(double seconds) {
  const auto s = static_cast<long long>(std::llround(std::max(0.0, seconds)));
  char buf[64];
  if (s < 60) std::snprintf(buf, sizeof buf, "%lld s", s);
  else if (s < 3600) std::snprintf(buf, sizeof buf, "%lld min %lld s", s / 60, s % 60);
  else std::snprintf(buf, sizeof buf, "%lld h %02lld min", s / 3600, s % 3600 / 60);
  return buf;
}

std::string formatRate(double perSecond, const std::string& unit) {
  static const struct {
    double factor;
    const char* prefix;
  } kScales[] = {{1e9, " G "}, {1e6, " M "}, {1e3, " k "}, {1.0, " "}};
  for (const auto& scale : kScales)
    if (perSecond >= scale.factor || scale.factor == 1.0) {
      const double v = perSecond / scale.factor;
      char buf[64];
      std::snprintf(buf, sizeof buf, v < 10 ? "%.1f%s%s/s" : "%.0f%s%s/s", v, scale.prefix, unit.c_str());
      return buf;
    }
  return {};
}

std::string progressLine(std::uint64_t done, std::uint64_t total, const std::string& unit, double elapsed_s) {
  const std::uint64_t percent = total ? done * 100 / total : 100;  // 100 % only when all is done
  std::string line = std::to_string(percent) + "% (" + std::to_string(done) + " of " + std::to_string(total) + " " +
                     unit + ")";
  if (done == 0 || elapsed_s <= 0) return line + ", time left unknown";
  const double rate = static_cast<double>(done) / elapsed_s;
  line += ", " + formatRate(rate, unit);
  if (done < total) line += ", " + formatDuration(static_cast<double>(total - done) / rate) + " left";
  return line;
}

namespace {

Progress::Clock steadyClock() {
  const auto start = std::chrono::steady_clock::now();
  return [start] { return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count(); };
}

}  // namespace

Progress::Progress(std::uint64_t total, std::string unit, std::string label)
    : Progress(total, std::move(unit), stderr, ::isatty(STDERR_FILENO) == 1, steadyClock(), std::move(label)) {}

Progress::Progress(std::uint64_t total, std::string unit, std::FILE* out, bool terminal, Clock clock, std::string label)
    : total_(total),
      unit_(std::move(unit)),
      prefix_(label.empty() ? std::string() : label + ": "),
      out_(out),
      terminal_(terminal),
      clock_(std::move(clock)) {}

Progress::~Progress() { finish(); }

void Progress::update(std::uint64_t done) {
  done_ = std::min(done, total_);
  if (finished_) return;
  const double now = clock_();
  if (now < kQuietStart_s) return;
  const double interval = terminal_ ? kBarInterval_s : kLineInterval_s;
  if (shown_ && now - lastShown_s_ < interval) return;
  shown_ = true;
  lastShown_s_ = now;
  if (terminal_) {
    drawBar(done_, now);
  } else {
    std::fprintf(out_, "%s%s%s\n", prefix_.c_str(), progressLine(done_, total_, unit_, now).c_str(), note_.c_str());
    std::fflush(out_);
  }
}

void Progress::drawBar(std::uint64_t done, double now_s) {
  constexpr int kWidth = 30;
  const int filled = total_ ? static_cast<int>(kWidth * done / total_) : kWidth;
  // \r returns to the line's start, \033[K erases what a longer earlier bar left.
  std::fprintf(out_, "\r%s[%s%s] %s%s\033[K", prefix_.c_str(), std::string(filled, '#').c_str(),
               std::string(kWidth - filled, '.').c_str(), progressLine(done, total_, unit_, now_s).c_str(),
               note_.c_str());
  std::fflush(out_);
  barOnScreen_ = true;
}

void Progress::clear() {
  if (!barOnScreen_) return;
  std::fputs("\r\033[K", out_);
  std::fflush(out_);
  barOnScreen_ = false;
  lastShown_s_ = -kBarInterval_s;  // drawn again at the next update
}

void Progress::finish() {
  if (finished_) return;
  finished_ = true;
  if (terminal_ && shown_) {
    drawBar(done_, clock_());
    std::fputc('\n', out_);
    std::fflush(out_);
  }
}

}  // namespace fpi::app
