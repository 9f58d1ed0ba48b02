#pragma once
// How the tune dialog (ui/tune_dialog.h) names a key and a value, in its form's refusals and
// in the undo step of Apply.

#include <QString>

#include "core/keys.h"

namespace fpi::ui::tune_names {

// "λₐ", or the label when the key has no symbol, as undo names a step.
QString shortName(const KeyRow& row);
// A value as the dialog shows it: six significant digits.
QString number(double v);

}  // namespace fpi::ui::tune_names
