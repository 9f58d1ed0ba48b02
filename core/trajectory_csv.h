#pragma once
// trajectory.csv rows (SPEC.md §7): comma separated, 17 significant digits.

#include <string>

#include "core/channels.h"

namespace fpi {

// Appends one row (with '\n') to `out`; shortest exact formatting is not used on
// purpose: the contract is 17 significant digits, as printf's %.17g writes them.
void appendCsvRow(std::string& out, const Sample& row);

}  // namespace fpi

#include <filesystem>
#include <memory>

namespace fpi {

class OutputFile;

// Streams trajectory.csv to disk in blocks (memory stays bounded for any run length);
// the file appears under its name only on commit().
class TrajectoryCsvWriter {
 public:
  explicit TrajectoryCsvWriter(const std::filesystem::path& path);  // writes the header
  ~TrajectoryCsvWriter();
  void append(const Sample& row);
  void commit();

 private:
  std::unique_ptr<OutputFile> file_;
  std::string buffer_;
};

}  // namespace fpi
