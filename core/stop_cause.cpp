#include "core/stop_cause.h"

#include "core/channels.h"

namespace fpi {

namespace {
constexpr std::string_view kNonFinitePrefix = "non-finite value of ";
}

std::string stopCauseText(StopCause cause, int channel) {
  switch (cause) {
    case StopCause::None: return {};
    case StopCause::QLimit: return "|q| > 1e6";
    case StopCause::BufferNorm: return "buffer norm ≥ R";
    case StopCause::NonFinite:
      if (channel >= 0 && static_cast<std::size_t>(channel) < kChannelCount)
        return std::string(kNonFinitePrefix) + std::string(kChannels[static_cast<std::size_t>(channel)].csvName);
      return "non-finite value";
    case StopCause::StoppedByUser: return "stopped by the user";
    case StopCause::Interrupted: return "interrupted";
  }
  return {};
}

StopCause stopCauseOf(std::string_view reason, int* channel) {
  if (channel) *channel = -1;
  for (StopCause c : {StopCause::QLimit, StopCause::BufferNorm, StopCause::StoppedByUser, StopCause::Interrupted})
    if (reason == stopCauseText(c)) return c;
  if (reason == "non-finite value") return StopCause::NonFinite;
  if (reason.starts_with(kNonFinitePrefix)) {
    const std::string_view name = reason.substr(kNonFinitePrefix.size());
    for (std::size_t c = 0; c < kChannelCount; ++c)
      if (kChannels[c].csvName == name) {
        if (channel) *channel = static_cast<int>(c);
        return StopCause::NonFinite;
      }
  }
  return StopCause::None;
}

}  // namespace fpi
