#include "core/channels.h"

#include <string>

namespace fpi {

const ChannelInfo& info(Channel c) { return kChannels[static_cast<std::size_t>(c)]; }

std::string_view csvHeader() {
  static const std::string header = [] {
    std::string h;
    for (const auto& ch : kChannels) {
      if (!h.empty()) h += ',';
      h += ch.csvName;
    }
    return h;
  }();
  return header;
}

}  // namespace fpi
