#pragma once
// The values of the scenario file's JSON, read against the key table's rules: shared by the
// file's reader and writer (core/scenario_json.cpp) and the list keys (core/list_keys.cpp).
// Internal to core.

#include <set>
#include <string>

#include <nlohmann/json.hpp>

#include "core/keys.h"

namespace fpi::json {

using Json = nlohmann::ordered_json;

[[noreturn]] inline void fail(const std::string& message) { throw ScenarioError(message); }

// A value as messages show it: a double as formatNumber writes it, long values cut at 60 bytes.
std::string describeJson(const Json& v);
// A JSON scalar as the value of `row`, checked; `name` is the key as messages say it.
KeyValue valueFromJson(const KeyRow& row, const Json& v, const std::string& name);
Json toJson(const KeyValue& v);
// A number field of a list entry: present (when required) and within its rule.
double fieldFromJson(const Json& obj, const FieldRow& f, const std::string& where);
// `v` as the JSON array of the list key `key`, refused when it is none or too long.
const Json& listOf(const Json& v, const std::string& key);
// Refuses a key of `obj` (at `where`) that is not one of `allowed`, naming those of `what`.
void refuseOtherKeys(const Json& obj, const std::string& where, const std::set<std::string>& allowed,
                     const std::string& what);

}  // namespace fpi::json
