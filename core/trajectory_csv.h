#pragma once
// trajectory.csv rows (SPEC.md §7): comma separated, 17 significant digits.

#include <string>

#include "core/channels.h"

namespace fpi {

// Appends one row (with '\n') to `out`; shortest exact formatting is not used on
// purpose: the contract is 17 significant digits, as printf's %.17g writes them.
void appendCsvRow(std::string& out, const Sample& row);

}  // namespace fpi
