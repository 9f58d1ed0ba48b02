#include "core/rules.h"

#include <charconv>
#include <cmath>

namespace fpi {

std::string ruleText(Rule r) {
  switch (r) {
    case Rule::Finite: return "a finite number";
    case Rule::Positive: return "a finite number > 0";
    case Rule::NonNegative: return "a finite number >= 0";
    case Rule::UnitInterval: return "a number from 0 to 1";
    case Rule::NonZero: return "a finite number other than 0";
    case Rule::SignedUnitNonZero: return "a number from -1 to 1 other than 0";
  }
  return {};
}

bool satisfies(double v, Rule r) {
  if (!std::isfinite(v)) return false;
  switch (r) {
    case Rule::Finite: return true;
    case Rule::Positive: return v > 0.0;
    case Rule::NonNegative: return v >= 0.0;
    case Rule::UnitInterval: return v >= 0.0 && v <= 1.0;
    case Rule::NonZero: return v != 0.0;
    case Rule::SignedUnitNonZero: return v >= -1.0 && v <= 1.0 && v != 0.0;
  }
  return false;
}

std::string formatNumber(double v) {
  if (std::isnan(v)) return "NaN";
  if (std::isinf(v)) return v > 0 ? "Infinity" : "-Infinity";
  char buf[64];
  if (std::floor(v) == v && std::abs(v) < 1e16) {  // integral values as integers ("100000", not "1e+05")
    auto res = std::to_chars(buf, buf + sizeof buf, static_cast<long long>(v));
    return std::string(buf, res.ptr);
  }
  auto res = std::to_chars(buf, buf + sizeof buf, v);
  return std::string(buf, res.ptr);
}

}  // namespace fpi
