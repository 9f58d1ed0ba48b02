#include "app/output_size.h"

#include <QCoreApplication>
#include <QString>

#include <cstdio>
#include <system_error>

#include <sys/statvfs.h>

namespace fpi::app {

std::string formatBytes(std::uint64_t bytes) {
  if (bytes < 1000) return std::to_string(bytes) + " bytes";
  static const char* const kUnits[] = {"kB", "MB", "GB", "TB", "PB", "EB"};
  double v = static_cast<double>(bytes) / 1000;
  int unit = 0;
  while (v >= 999.5 && unit < 5) {
    v /= 1000;
    ++unit;
  }
  char buf[32];
  std::snprintf(buf, sizeof buf, v < 9.995 ? "%.2f %s" : v < 99.95 ? "%.1f %s" : "%.0f %s", v, kUnits[unit]);
  return buf;
}

std::optional<std::uint64_t> freeBytesFor(const std::filesystem::path& dir) {
  std::filesystem::path probe = std::filesystem::absolute(dir).lexically_normal();
  std::error_code ec;
  while (!std::filesystem::exists(probe, ec) && probe.has_parent_path() && probe != probe.parent_path())
    probe = probe.parent_path();
  struct statvfs fs {};
  // Pseudo file systems (/proc, /sys) report no blocks at all: no figure to check against.
  if (::statvfs(probe.c_str(), &fs) != 0 || fs.f_blocks == 0) return std::nullopt;
  return static_cast<std::uint64_t>(fs.f_bavail) * fs.f_frsize;
}

std::optional<std::string> csvSizeRefusal(const CsvEstimate& estimate, bool yes, std::optional<std::uint64_t> freeBytes,
                                          const std::filesystem::path& dir) {
  // lupdate files these under "fpi::app", as the command line's other messages.
  auto tr = [](const char* text) { return QCoreApplication::translate("fpi::app", text); };
  if (estimate.files == 0) return std::nullopt;
  const QString size = QString::fromStdString(formatBytes(estimate.bytes));
  const QString what = estimate.files == 1
                           ? tr("trajectory.csv would be about %1 (%2 rows)").arg(size).arg(estimate.rows)
                           : tr("the %1 trajectory.csv files would be about %2 (%3 rows in all)")
                                 .arg(estimate.files)
                                 .arg(size)
                                 .arg(estimate.rows);
  const QString fewerRows =
      tr("--csv-stride N (every N-th cycle) or --csv-window START:STOP (only the rows with START <= t <= STOP)");
  if (freeBytes && estimate.bytes > *freeBytes)
    return tr("%1, more than the %2 free on the file system of '%3'; write fewer rows with %4, or leave csv out of "
              "--formats")
        .arg(what, QString::fromStdString(formatBytes(*freeBytes)), QString::fromStdString(dir.string()), fewerRows)
        .toStdString();
  if (estimate.bytes > kCsvConfirmBytes && !yes)
    return tr("%1; above %2 write fewer rows with %3, leave csv out of --formats, or add --yes")
        .arg(what, QString::fromStdString(formatBytes(kCsvConfirmBytes)), fewerRows)
        .toStdString();
  return std::nullopt;
}

}  // namespace fpi::app
