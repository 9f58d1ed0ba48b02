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
