#pragma once
// Output files that appear complete or not at all: written under a temporary name in
// the target's directory and renamed onto the target when complete, so that a killed
// or failing export never leaves a truncated file behind (and an earlier file of the
// same name stays intact until the new one is whole).

#include <cstdio>
#include <filesystem>
#include <functional>
#include <stdexcept>
#include <string>
#include <string_view>

namespace fpi {

class OutputError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

// Opens the temporary file for writing (std::fopen "wb" by default); tests inject one
// whose writes fail, as a full disk's do.
using FileOpener = std::function<std::FILE*(const std::filesystem::path& temporary)>;

class OutputFile {
 public:
  // Opens the temporary file; throws OutputError naming the path on failure.
  explicit OutputFile(std::filesystem::path target, const FileOpener& open = {});
  ~OutputFile();  // removes the temporary file unless commit() succeeded
  OutputFile(const OutputFile&) = delete;
  OutputFile& operator=(const OutputFile&) = delete;

  // Both throw OutputError naming the target and the cause ("No space left on device"),
  // after removing the temporary file.
  void write(std::string_view data);
  void commit();  // flush, close, rename

  const std::filesystem::path& target() const { return target_; }
  const std::filesystem::path& temporary() const { return temp_; }

 private:
  [[noreturn]] void fail(const std::string& what);
  std::filesystem::path target_, temp_;
  std::FILE* file_ = nullptr;
  bool committed_ = false;
};

// A temporary name next to `target`, hidden and unique to this process:
// "dir/.name.<pid>.<n>.part<ext>" — the extension is kept for writers that pick the
// format from it.
std::filesystem::path temporaryNameFor(const std::filesystem::path& target);

// Writes a whole file atomically; throws OutputError naming the path.
void writeFileAtomically(const std::filesystem::path& target, std::string_view content);

}  // namespace fpi
