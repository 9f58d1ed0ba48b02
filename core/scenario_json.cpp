#include "core/scenario.h"

// The scenario file: JSON read against the key table (every key, the kinds first), written
// from it in the table's order, and --set's overrides.

#include <filesystem>
#include <fstream>
#include <set>
#include <sstream>
#include <system_error>

#include "core/json_values.h"
#include "core/keys.h"
#include "core/list_keys.h"

namespace fpi {

namespace {

using json::describeJson;
using json::fail;
using json::Json;
using json::toJson;
using json::valueFromJson;

bool isSection(const std::string& key) {
  for (const KeyRow& r : keyTable())
    if (r.key.size() > key.size() && r.key.compare(0, key.size(), key) == 0 && r.key[key.size()] == '.') return true;
  return false;
}

// The kinds (the rows marked isKind) decide which keys exist and what the others default
// to: they are read first, whatever their place in the file. The model's kind follows the
// plant's unless given.
void readKinds(Scenario& s, const Json& root) {
  std::set<std::string> read;
  for (const KeyRow& kindRow : keyTable()) {  // the rows marked as kinds, in the table's order (plant before model)
    if (!kindRow.isKind || !read.insert(kindRow.key).second) continue;
    const Json* node = &root;
    std::string_view rest = kindRow.key;
    for (std::size_t dot; node && (dot = rest.find('.')) != std::string_view::npos; rest.remove_prefix(dot + 1)) {
      const std::string part(rest.substr(0, dot));
      node = node->is_object() && node->contains(part) ? &node->at(part) : nullptr;
    }
    const std::string leaf(rest);
    if (!node || !node->is_object() || !node->contains(leaf)) continue;
    const KeyRow& row = *findKey(kindRow.key, s);
    row.assign(s, valueFromJson(row, node->at(leaf), kindRow.key));
  }
}

void readObject(Scenario& s, const Json& obj, const std::string& prefix) {
  for (auto it = obj.begin(); it != obj.end(); ++it) {
    const std::string key = prefix + it.key();
    if (const KeyRow* row = findKey(key, s)) {
      if (row->isKind) continue;  // readKinds
      if (row->list) row->list->read(s, it.value(), row->key);
      else row->assign(s, valueFromJson(*row, it.value(), key));
      continue;
    }
    if (!isSection(key)) throw unknownKeyError(key, s);
    if (!it.value().is_object()) throw ScenarioError(key, "an object", describeJson(it.value()));
    readObject(s, it.value(), key + ".");
  }
}

// Reads every key; the scenario as a whole is validated by the caller.
Scenario readScenario(const Json& root) {
  if (!root.is_object()) throw ScenarioError("the scenario", "a JSON object", describeJson(root));
  Scenario s;
  readKinds(s, root);
  readObject(s, root, "");
  return s;
}

// Parses JSON text, refusing duplicate keys (which JSON parsers otherwise resolve silently).
Json parseJson(std::string_view text, const std::string& what) {
  std::vector<std::set<std::string>> keysPerLevel;
  std::string duplicate;
  auto callback = [&](int /*depth*/, Json::parse_event_t event, Json& parsed) {
    switch (event) {
      case Json::parse_event_t::object_start: keysPerLevel.emplace_back(); break;
      case Json::parse_event_t::object_end:
        if (!keysPerLevel.empty()) keysPerLevel.pop_back();
        break;
      case Json::parse_event_t::key:
        if (!keysPerLevel.empty() && !keysPerLevel.back().insert(parsed.get<std::string>()).second && duplicate.empty())
          duplicate = parsed.get<std::string>();
        break;
      default: break;
    }
    return true;
  };
  try {
    Json j = Json::parse(text.begin(), text.end(), callback, /*allow_exceptions=*/true, /*ignore_comments=*/false);
    if (!duplicate.empty()) fail(what + ": duplicate key '" + duplicate + "'");
    return j;
  } catch (const Json::exception& e) {  // parse_error, or out_of_range for a number overflow
    std::string msg = e.what();
    // "[json.exception.parse_error.101] parse error at line 2, column 5: ..." → "line 2, column 5: ..."
    if (auto pos = msg.find("at line "); pos != std::string::npos) msg = msg.substr(pos + 3);
    else if (auto p2 = msg.find("] "); p2 != std::string::npos) msg = msg.substr(p2 + 2);
    fail(what + " is not valid JSON: " + msg);
  }
}

Json scenarioToValue(const Scenario& s) {
  Json root = Json::object();
  for (const KeyRow* row : keysOf(s)) {
    Json* node = &root;
    std::string_view key = row->key;
    std::size_t dot;
    while ((dot = key.find('.')) != std::string_view::npos) {
      node = &(*node)[std::string(key.substr(0, dot))];
      key.remove_prefix(dot + 1);
    }
    (*node)[std::string(key)] = row->list ? row->list->write(s) : toJson(row->get(s));
  }
  return root;
}

}  // namespace

KeyValue parseValue(const KeyRow& row, std::string_view text) {
  KeyValue v;
  try {
    const Json j = Json::parse(text);
    if (j.is_boolean()) v = j.get<bool>();
    else if (j.is_number_unsigned()) v = j.get<std::uint64_t>();
    else if (j.is_number_integer()) v = static_cast<double>(j.get<std::int64_t>());
    else if (j.is_number_float()) v = j.get<double>();
    else if (j.is_string()) v = j.get<std::string>();
    else throw ScenarioError(row.key, ruleOf(row), describeJson(j));
  } catch (const Json::exception&) {  // not JSON (or a number overflow): taken as a string
    v = std::string(text);
  }
  return checkedValue(row, v);
}

Scenario scenarioFromJson(std::string_view jsonText) {
  Scenario s = readScenario(parseJson(jsonText, "the scenario"));
  validate(s);
  return s;
}

std::string scenarioToJson(const Scenario& s) { return scenarioToValue(s).dump(2) + "\n"; }

Scenario loadScenarioFile(const std::string& path) {
  std::error_code ec;
  if (std::filesystem::is_directory(path, ec)) fail("cannot read scenario file '" + path + "': it is a directory");
  const auto size = std::filesystem::file_size(path, ec);
  if (!ec && size > kMaxScenarioFileBytes)
    fail("scenario file '" + path + "' is " + std::to_string(size) + " bytes; at most " +
         std::to_string(kMaxScenarioFileBytes) + " are read");
  std::ifstream in(path, std::ios::binary);
  if (!in) fail("cannot read scenario file '" + path + "'");
  std::ostringstream text;
  text << in.rdbuf();
  if (in.bad() || (in.fail() && !in.eof())) fail("cannot read scenario file '" + path + "' (is it a directory?)");
  const Json root = parseJson(text.str(), "scenario file '" + path + "'");  // its errors name the file
  try {
    Scenario s = readScenario(root);
    validate(s);
    return s;
  } catch (const ScenarioError& e) {
    throw e.within("scenario file '" + path + "'");
  }
}

namespace {

void applyOverride(Scenario& s, const Override& o) {
  const KeyRow* row = findKey(o.key, s);
  if (!row) throw unknownKeyError(o.key, s).within("--set " + o.key);
  try {
    if (row->list) {
      Json value;
      try {
        value = Json::parse(o.value);
      } catch (const Json::exception&) {
        throw ScenarioError(o.key, "a list (a JSON array)", "'" + o.value + "'");
      }
      row->list->read(s, value, row->key);
    } else {
      row->assign(s, parseValue(*row, o.value));
    }
  } catch (const ScenarioError& e) {
    throw e.within("--set " + o.key + "=" + o.value);
  }
}

Scenario withOverrides(Scenario s, const std::vector<Override>& overrides) {
  for (const auto& o : overrides) applyOverride(s, o);
  try {
    validate(s);
  } catch (const ScenarioError& e) {
    // Name the override when the refused key is one of them.
    for (const auto& o : overrides)
      if (!e.key().empty() && e.key() == o.key) throw e.within("--set " + o.key + "=" + o.value);
    throw;
  }
  return s;
}

}  // namespace

Scenario applyOverrides(const Scenario& base, const std::vector<Override>& overrides) {
  return withOverrides(base, overrides);
}

Scenario scenarioWithOverrides(std::string_view baseJson, const std::vector<Override>& overrides) {
  return withOverrides(readScenario(parseJson(baseJson, "the scenario")), overrides);
}

}  // namespace fpi
