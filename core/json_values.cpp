#include "core/json_values.h"

#include <cmath>

namespace fpi::json {

std::string describeJson(const Json& v) {
  if (v.is_number_float()) return formatNumber(v.get<double>());
  // replace: a value given on the command line may hold bytes that are not UTF-8.
  std::string text = v.dump(-1, ' ', false, Json::error_handler_t::replace);
  if (text.size() > 60) text = text.substr(0, 57) + "...";
  return text;
}

KeyValue valueFromJson(const KeyRow& row, const Json& v, const std::string& name) {
  if (v.is_boolean()) return checkedValue(row, v.get<bool>(), name);
  if (v.is_number_unsigned()) return checkedValue(row, v.get<std::uint64_t>(), name);
  if (v.is_number_integer()) return checkedValue(row, static_cast<double>(v.get<std::int64_t>()), name);
  if (v.is_number_float()) {
    const double x = v.get<double>();
    if (!std::isfinite(x)) throw ScenarioError(name, ruleOf(row), "a value too large for a double");
    return checkedValue(row, x, name);
  }
  if (v.is_string()) return checkedValue(row, v.get<std::string>(), name);
  throw ScenarioError(name, ruleOf(row), describeJson(v));
}

Json toJson(const KeyValue& v) {
  if (const bool* b = std::get_if<bool>(&v)) return *b;
  if (const double* d = std::get_if<double>(&v)) return *d;
  if (const auto* u = std::get_if<std::uint64_t>(&v)) return *u;
  return std::get<std::string>(v);
}

double fieldFromJson(const Json& obj, const FieldRow& f, const std::string& where) {
  const std::string name = where + "." + f.name;
  if (!obj.contains(f.name)) {
    if (f.required) throw ScenarioError::about(name, name + " is required");
    return f.defaultValue;
  }
  const Json& v = obj.at(f.name);
  if (!v.is_number() || v.is_boolean()) throw ScenarioError(name, ruleText(f.rule), describeJson(v));
  const double x = v.get<double>();
  if (!satisfies(x, f.rule)) throw ScenarioError(name, ruleText(f.rule), formatNumber(x));
  return x;
}

const Json& listOf(const Json& v, const std::string& key) {
  if (!v.is_array()) throw ScenarioError(key, "a list (a JSON array)", describeJson(v));
  if (v.size() > kMaxListEntries)
    throw ScenarioError::about(key, key + " has " + std::to_string(v.size()) + " entries; at most " +
                                        std::to_string(kMaxListEntries) + " are supported");
  return v;
}

void refuseOtherKeys(const Json& obj, const std::string& where, const std::set<std::string>& allowed,
                     const std::string& what) {
  for (auto it = obj.begin(); it != obj.end(); ++it)
    if (!allowed.count(it.key())) {
      std::string keys;
      for (const auto& k : allowed) keys += (keys.empty() ? "" : ", ") + k;
      throw ScenarioError::about(where + "." + it.key(), "unknown key '" + where + "." + it.key() + "' (valid keys of " +
                                                             what + ": " + keys + ")");
    }
}

}  // namespace fpi::json
