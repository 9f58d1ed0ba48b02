#include "core/trajectory_csv.h"

#include <charconv>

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

}  // namespace fpi

#include "core/output_file.h"

namespace fpi {

namespace {
constexpr std::size_t kFlushBytes = 1 << 20;
}

TrajectoryCsvWriter::TrajectoryCsvWriter(const std::filesystem::path& path)
    : file_(std::make_unique<OutputFile>(path)) {
  buffer_.reserve(kFlushBytes + 1024);
  buffer_.append(csvHeader());
  buffer_ += '\n';
}

TrajectoryCsvWriter::~TrajectoryCsvWriter() = default;

void TrajectoryCsvWriter::append(const Sample& row) {
  appendCsvRow(buffer_, row);
  if (buffer_.size() >= kFlushBytes) {
    file_->write(buffer_);
    buffer_.clear();
  }
}

void TrajectoryCsvWriter::commit() {
  file_->write(buffer_);
  buffer_.clear();
  file_->commit();
}

}  // namespace fpi
