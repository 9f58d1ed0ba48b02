#pragma once
// How large the trajectory.csv files of a headless command will be, checked before any
// cycle is computed: a long run's CSV should never fill a disk by accident.

#include <cstdint>
#include <filesystem>
#include <optional>
#include <string>

namespace fpi::app {

// Beyond this a trajectory CSV needs --yes (or fewer rows).
inline constexpr std::uint64_t kCsvConfirmBytes = 2'000'000'000;

// "29.8 GB", "3.00 MB", "512 bytes": decimal units, three significant digits.
std::string formatBytes(std::uint64_t bytes);

// The bytes an unprivileged writer may still use on the file system that holds (or will
// hold) `dir`: statvfs of its nearest existing ancestor; nothing when that fails or the
// file system reports no size.
std::optional<std::uint64_t> freeBytesFor(const std::filesystem::path& dir);

struct CsvEstimate {
  std::uint64_t files = 0;  // trajectory.csv files the command writes
  std::uint64_t rows = 0;   // their rows, in all
  std::uint64_t bytes = 0;  // their size, in all
};

// Why the command must not start (one line, without the program's name), or nothing:
// above kCsvConfirmBytes without `yes`, or above the free space of `dir`'s file system.
std::optional<std::string> csvSizeRefusal(const CsvEstimate& estimate, bool yes, std::optional<std::uint64_t> freeBytes,
                                          const std::filesystem::path& dir);

}  // namespace fpi::app
