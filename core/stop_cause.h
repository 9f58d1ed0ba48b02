#pragma once
// Why a run ended before its last cycle, as a value (the window and the report say it in
// their language; core knows no language): the rule of the simulation that stopped it
// (|q| above 1e6, a buffer's norm reaching R, a value that is not finite), or who stopped
// it. RunOutcome::reason keeps the English text that metrics.json and the sweep's CSV write.

#include <string>
#include <string_view>

namespace fpi {

enum class StopCause {
  None,           // the run did not stop early (or has not ended yet)
  QLimit,         // |q| > 1e6
  BufferNorm,     // the abstract rotation does not exist: a buffer's norm reached R
  NonFinite,      // a recorded value is not finite (the channel says which)
  StoppedByUser,  // the window's Stop
  Interrupted,    // Ctrl+C or SIGTERM of the command line
};

// The English text of a cause, as the files write it ("buffer norm ≥ R", "non-finite value
// of qdd_def"); `channel` is the index in kChannels of a NonFinite cause. Empty for None.
std::string stopCauseText(StopCause cause, int channel = -1);

// The cause an English text names (a reason read back from a file) and its channel;
// None with channel −1 for a text that names none.
StopCause stopCauseOf(std::string_view reason, int* channel = nullptr);

}  // namespace fpi
