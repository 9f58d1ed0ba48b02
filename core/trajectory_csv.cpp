#include "core/trajectory_csv.h"

#include <algorithm>
#include <charconv>
#include <cmath>

namespace fpi {

void appendCsvRow(std::string& out, const Sample& row) {
  char buf[kChannelCount * 32];
  char* p = buf;
  for (std::size_t c = 0; c < kChannelCount; ++c) {
    if (c) *p++ = ',';
    p = std::to_chars(p, buf + sizeof buf, row.data()[c], std::chars_format::general, 17).ptr;
  }
  *p++ = '\n';
  out.append(buf, p);
}

namespace {

double windowTolerance(double cycleTime_s) { return 1e-9 * cycleTime_s; }

}  // namespace

bool CsvRowSelection::everyRow() const {
  return stride == 1 && windowStart_s == -std::numeric_limits<double>::infinity() &&
         windowStop_s == std::numeric_limits<double>::infinity();
}

bool CsvRowSelection::inWindow(double t_s, double cycleTime_s) const {
  const double tolerance = windowTolerance(cycleTime_s);
  return t_s >= windowStart_s - tolerance && t_s <= windowStop_s + tolerance;
}

std::int64_t csvRowCount(const CsvRowSelection& selection, std::int64_t cycles, double cycleTime_s) {
  if (cycles <= 0) return 0;
  const double tolerance = windowTolerance(cycleTime_s);
  auto t = [cycleTime_s](std::int64_t i) { return static_cast<double>(i) * cycleTime_s; };  // as the simulation's t_i
  auto index = [cycles](double rounded) {  // clamped before the conversion: a bound may be far beyond the run
    return static_cast<std::int64_t>(std::clamp(rounded, -1.0, static_cast<double>(cycles)));
  };
  // The first and the last cycle in the window: a guess from the division, then exact by t_i itself.
  std::int64_t first = 0, last = cycles - 1;
  if (std::isfinite(selection.windowStart_s)) {
    const double start = selection.windowStart_s - tolerance;
    first = std::max<std::int64_t>(0, index(std::ceil(start / cycleTime_s)));
    while (first > 0 && t(first - 1) >= start) --first;
    while (first < cycles && t(first) < start) ++first;
  }
  if (std::isfinite(selection.windowStop_s)) {
    const double stop = selection.windowStop_s + tolerance;
    last = std::min(cycles - 1, index(std::floor(stop / cycleTime_s)));
    while (last + 1 < cycles && t(last + 1) <= stop) ++last;
    while (last >= 0 && t(last) > stop) --last;
  }
  if (first > last) return 0;
  const std::int64_t stride = std::max<std::int64_t>(1, selection.stride);
  const std::int64_t firstMultiple = (first + stride - 1) / stride * stride;
  const std::int64_t multiples = firstMultiple <= last ? (last - firstMultiple) / stride + 1 : 0;
  return multiples + (last % stride != 0 ? 1 : 0);
}

std::uint64_t csvSizeEstimate(std::int64_t rows) {
  return csvHeader().size() + 1 + static_cast<std::uint64_t>(std::max<std::int64_t>(rows, 0)) * kCsvBytesPerRow;
}

namespace {
constexpr std::size_t kFlushBytes = 1 << 20;
}

TrajectoryCsvWriter::TrajectoryCsvWriter(const std::filesystem::path& path, const CsvRowSelection& selection,
                                         double cycleTime_s, const FileOpener& open)
    : file_(std::make_unique<OutputFile>(path, open)), selection_(selection), cycleTime_s_(cycleTime_s) {
  selection_.stride = std::max<std::int64_t>(1, selection_.stride);
  buffer_.reserve(kFlushBytes + 1024);
  buffer_.append(csvHeader());
  buffer_ += '\n';
}

TrajectoryCsvWriter::~TrajectoryCsvWriter() = default;

void TrajectoryCsvWriter::append(const Sample& row) {
  const std::int64_t cycle = cycle_++;
  if (!selection_.inWindow(row[Channel::t], cycleTime_s_)) return;
  if (cycle % selection_.stride != 0) {
    skipped_ = row;
    return;
  }
  skipped_.reset();
  appendCsvRow(buffer_, row);
  if (buffer_.size() >= kFlushBytes) {
    file_->write(buffer_);
    buffer_.clear();
  }
}

void TrajectoryCsvWriter::commit() {
  if (skipped_) appendCsvRow(buffer_, *skipped_);
  skipped_.reset();
  file_->write(buffer_);
  buffer_.clear();
  file_->commit();
}

}  // namespace fpi
