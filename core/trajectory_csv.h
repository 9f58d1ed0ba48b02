#pragma once
// trajectory.csv rows (docs/method.md §7): comma separated, 17 significant digits.

#include <cstdint>
#include <limits>
#include <string>

#include "core/channels.h"

namespace fpi {

// Appends one row (with '\n') to `out`; shortest exact formatting is not used on
// purpose: the contract is 17 significant digits, as printf's %.17g writes them.
void appendCsvRow(std::string& out, const Sample& row);

// Which cycles trajectory.csv keeps (--csv-stride, --csv-window); by default every one.
// The run itself and its metrics always use every cycle.
struct CsvRowSelection {
  std::int64_t stride = 1;  // cycles i = 0, stride, 2·stride, …, and the last row in the window
  double windowStart_s = -std::numeric_limits<double>::infinity();
  double windowStop_s = std::numeric_limits<double>::infinity();

  bool everyRow() const;
  // START ≤ t ≤ STOP within 1e-9·δt, so that a bound typed as a decimal keeps the cycle it names.
  bool inWindow(double t_s, double cycleTime_s) const;
};

// The rows of trajectory.csv for a run of `cycles` cycles of δt that runs to its end.
std::int64_t csvRowCount(const CsvRowSelection& selection, std::int64_t cycles, double cycleTime_s);

// Bytes per row of trajectory.csv, measured: 297.6 (paper-L5-adaptive), 296.7 (…-noise-adaptive),
// 280.6 (…-nonadaptive, φ = 0 prints as "0") over the 10 000 rows of each preset, 298.2 over
// 10⁶ rows of paper-L5-adaptive and 298 over 10⁸ (a 29.8 GB file); the largest mean, rounded up.
inline constexpr std::uint64_t kCsvBytesPerRow = 300;

// The size of a trajectory.csv of `rows` rows: the header line and kCsvBytesPerRow a row.
std::uint64_t csvSizeEstimate(std::int64_t rows);

}  // namespace fpi

#include <filesystem>
#include <memory>
#include <optional>

#include "core/output_file.h"

namespace fpi {

// Streams trajectory.csv to disk in blocks (memory stays bounded for any run length);
// the file appears under its name only on commit(). Every computed row is appended, in
// order; the selection decides which of them are written.
class TrajectoryCsvWriter {
 public:
  // Writes the header; `cycleTime_s` places the rows in the selection's window.
  explicit TrajectoryCsvWriter(const std::filesystem::path& path, const CsvRowSelection& selection = {},
                               double cycleTime_s = 0.0, const FileOpener& open = {});
  ~TrajectoryCsvWriter();
  void append(const Sample& row);  // throws OutputError
  void commit();                   // writes the last row in the window if the stride skipped it

 private:
  std::unique_ptr<OutputFile> file_;
  std::string buffer_;
  CsvRowSelection selection_;
  double cycleTime_s_;
  std::int64_t cycle_ = 0;
  std::optional<Sample> skipped_;  // the last row in the window, when the stride left it out
};

}  // namespace fpi
