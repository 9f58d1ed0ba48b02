#include "core/output_file.h"

#include <atomic>
#include <cerrno>
#include <cstring>
#include <system_error>

#include <unistd.h>

namespace fpi {

std::filesystem::path temporaryNameFor(const std::filesystem::path& target) {
  static std::atomic<unsigned> counter{0};
  std::string name = ".";
  name += target.stem().string();
  name += '.';
  name += std::to_string(::getpid());
  name += '.';
  name += std::to_string(counter.fetch_add(1));
  name += ".part";
  name += target.extension().string();
  return target.parent_path() / name;
}

OutputFile::OutputFile(std::filesystem::path target, const FileOpener& open)
    : target_(std::move(target)), temp_(temporaryNameFor(target_)) {
  file_ = open ? open(temp_) : std::fopen(temp_.c_str(), "wb");
  if (!file_) {
    const std::string why = std::strerror(errno);
    throw OutputError("cannot write '" + target_.string() + "': " + why);
  }
}

OutputFile::~OutputFile() {
  if (file_) std::fclose(file_);
  if (!committed_) {
    std::error_code ec;
    std::filesystem::remove(temp_, ec);
  }
}

void OutputFile::fail(const std::string& what) {
  const int error = errno;
  const std::string why = error ? std::strerror(error) : "";
  if (file_) std::fclose(file_);
  file_ = nullptr;
  std::error_code ec;
  std::filesystem::remove(temp_, ec);
  throw OutputError("cannot write '" + target_.string() + "': " + what + (why.empty() ? "" : ": " + why));
}

void OutputFile::write(std::string_view data) {
  if (!file_) throw OutputError("cannot write '" + target_.string() + "': file is closed");
  errno = 0;  // so that a failure without a cause of its own is not blamed on an older one
  if (!data.empty() && std::fwrite(data.data(), 1, data.size(), file_) != data.size()) fail("write failed");
}

void OutputFile::commit() {
  if (!file_) throw OutputError("cannot write '" + target_.string() + "': file is closed");
  errno = 0;
  if (std::fflush(file_) != 0) fail("flush failed");
  const int closed = std::fclose(file_);
  file_ = nullptr;
  if (closed != 0) fail("close failed");
  if (std::rename(temp_.c_str(), target_.c_str()) != 0) fail("rename failed");
  committed_ = true;
}

void writeFileAtomically(const std::filesystem::path& target, std::string_view content) {
  OutputFile f(target);
  f.write(content);
  f.commit();
}

}  // namespace fpi
