#pragma once
// The rules a scenario value must satisfy (docs/method.md §6, §9), shared by the table of keys,
// the plant kinds and the event checks.

#include <string>
#include <string_view>

namespace fpi {

enum class Rule {
  Finite,            // any finite number
  Positive,          // > 0
  NonNegative,       // >= 0
  UnitInterval,      // 0 … 1
  NonZero,           // finite and != 0 (RFPT K)
  SignedUnitNonZero  // −1 … 1 and != 0 (RFPT B)
};

// "a finite number > 0", as messages say it.
std::string ruleText(Rule r);
bool satisfies(double v, Rule r);

// Shortest text that reads back to the same double; integral values as integers
// ("100000", not "1e+05").
std::string formatNumber(double v);

}  // namespace fpi
