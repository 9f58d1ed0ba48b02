#pragma once
// How a run ended, in the language of the window, the figures and the report: core gives
// the cause as a value (RunOutcome::cause, fpi::StopCause); the files keep core's English
// reason (metrics.json, the sweep's CSV), the people read this.

#include <QString>

#include "core/simulation.h"

namespace fpi::ui {

// The cause of `o`'s end in the current language ("puffernorma ≥ R", "a felhasználó
// leállította"); empty when it has none. An outcome with a reason but no cause (read from a
// file this program did not write) gives that reason as it is.
QString reasonText(const RunOutcome& o);
// The same for a cause and the channel of a NonFinite one.
QString reasonText(StopCause cause, int channel = -1);

// `message` with every word longer than 60 characters cut to its ends around "…": a
// refusal names the value as it was typed, and a pasted megabyte would otherwise make the
// label that shows it, and the window around it, a megabyte wide.
QString withShortWords(const QString& message);

}  // namespace fpi::ui
