#include "core/scenario.h"

#include <cmath>
#include <filesystem>
#include <fstream>
#include <set>
#include <sstream>
#include <system_error>

#include <nlohmann/json.hpp>

#include "core/keys.h"
#include "core/plant_kinds.h"

namespace fpi {

// ---- errors --------------------------------------------------------------------------

ScenarioError::ScenarioError(std::string key, std::string rule, std::string got, std::string detail,
                             std::string context)
    : std::runtime_error(context.empty() ? detail : context + ": " + detail),
      key_(std::move(key)),
      rule_(std::move(rule)),
      got_(std::move(got)),
      detail_(std::move(detail)),
      context_(std::move(context)) {}

ScenarioError::ScenarioError(const std::string& message) : ScenarioError({}, {}, {}, message, {}) {}

ScenarioError::ScenarioError(std::string key, std::string rule, std::string got)
    : ScenarioError(key, rule, got, key + " must be " + rule + ", got " + got, {}) {}

ScenarioError ScenarioError::about(std::string key, const std::string& message) {
  return ScenarioError(std::move(key), {}, {}, message, {});
}

ScenarioError ScenarioError::within(const std::string& context) const {
  return ScenarioError(key_, rule_, got_, detail_, context_.empty() ? context : context + ": " + context_);
}

// ---- kinds and names -----------------------------------------------------------------

void resetToKind(PhysicalParams& p, int kind, bool model) {
  p = PhysicalParams{};
  p.kind = kind;
  for (const PlantParameter& row : plantKind(kind).parameters) {
    const double v = model ? row.modelDefault : row.exactDefault;
    if (row.slot == kMassSlot) p.m = v;
    else if (row.slot == kDelaySlot) p.tau_s = v;
    else p.values[static_cast<std::size_t>(row.slot)] = v;
  }
}

PlantParams::PlantParams() { resetToKind(*this, 0, false); }
ModelParams::ModelParams() { resetToKind(*this, 0, true); }

std::string_view toString(Integrator i) {
  return i == Integrator::ExplicitEuler ? "explicit-euler" : "semi-implicit-euler";
}
std::string_view toString(Kinematic k) { return k == Kinematic::PD ? "PD" : "PID"; }
std::string_view toString(DeformationKind d) { return d == DeformationKind::Rfpt ? "rfpt" : "abstract-rotation"; }
std::string_view toString(Sigmoid s) { return s == Sigmoid::Algebraic ? "algebraic" : "tanh"; }
std::string_view toString(NominalKind n) {
  switch (n) {
    case NominalKind::Sine: return "sine";
    case NominalKind::Multisine: return "multisine";
    case NominalKind::SmoothStep: return "smooth-step";
  }
  return {};
}
std::string_view toString(DisturbanceKind d) {
  switch (d) {
    case DisturbanceKind::Step: return "step";
    case DisturbanceKind::Pulse: return "pulse";
    case DisturbanceKind::Sine: return "sine";
  }
  return {};
}

std::int64_t Scenario::cycleCount() const {
  const double n = std::round(duration_s / cycleTime_s);
  if (!(n >= 0.0)) return 0;
  if (n > static_cast<double>(kMaxCycles)) return kMaxCycles + 1;
  return static_cast<std::int64_t>(n);
}

namespace {

using Json = nlohmann::ordered_json;

[[noreturn]] void fail(const std::string& message) { throw ScenarioError(message); }

std::string describeJson(const Json& v) {
  if (v.is_number_float()) return formatNumber(v.get<double>());
  // replace: a value given on the command line may hold bytes that are not UTF-8.
  std::string text = v.dump(-1, ' ', false, Json::error_handler_t::replace);
  if (text.size() > 60) text = text.substr(0, 57) + "...";
  return text;
}

// A JSON scalar as the value of `row`, checked; `name` is the key as messages say it.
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

// A number field of a list entry: present (when required) and within its rule.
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

std::vector<Disturbance> disturbanceFromJson(const Json& value, const std::string& key) {
  std::vector<Disturbance> out;
  const Json& list = listOf(value, key);
  for (std::size_t i = 0; i < list.size(); ++i) {
    const std::string where = key + "[" + std::to_string(i) + "]";
    const Json& e = list[i];
    if (!e.is_object()) throw ScenarioError(where, "an object", describeJson(e));
    if (!e.contains("kind")) throw ScenarioError::about(where + ".kind", where + ".kind is required (step, pulse or sine)");
    Disturbance d;
    const Json& kind = e.at("kind");
    bool known = false;
    for (DisturbanceKind k : {DisturbanceKind::Step, DisturbanceKind::Pulse, DisturbanceKind::Sine})
      if (kind.is_string() && kind.get<std::string>() == toString(k)) {
        d.kind = k;
        known = true;
      }
    if (!known) throw ScenarioError(where + ".kind", "one of \"step\", \"pulse\", \"sine\"", describeJson(kind));
    std::set<std::string> allowed{"kind"};
    for (const FieldRow& f : disturbanceFields())
      if (hasField(d.kind, f)) allowed.insert(f.name);
    refuseOtherKeys(e, where, allowed, "a " + std::string(toString(d.kind)) + " disturbance");
    for (const FieldRow& f : disturbanceFields())
      if (hasField(d.kind, f)) disturbanceField(d, f.name) = fieldFromJson(e, f, where);
    out.push_back(d);
  }
  return out;
}

std::vector<MultisineTerm> termsFromJson(const Json& value, const std::string& key) {
  std::vector<MultisineTerm> out;
  const Json& list = listOf(value, key);
  std::set<std::string> allowed;
  for (const FieldRow& f : multisineFields()) allowed.insert(f.name);
  for (std::size_t i = 0; i < list.size(); ++i) {
    const std::string where = key + "[" + std::to_string(i) + "]";
    const Json& e = list[i];
    if (!e.is_object()) throw ScenarioError(where, "an object", describeJson(e));
    refuseOtherKeys(e, where, allowed, "a multisine term");
    MultisineTerm t;
    t.amplitude = fieldFromJson(e, multisineFields()[0], where);
    t.omega_rad_per_s = fieldFromJson(e, multisineFields()[1], where);
    t.phase_rad = fieldFromJson(e, multisineFields()[2], where);
    out.push_back(t);
  }
  return out;
}

// An event's assignment: a key an event may set under the scenario's kinds, and its value.
const KeyRow& eventRow(const Scenario& s, const std::string& key, const std::string& where) {
  const KeyRow* row = findKey(key, s);
  if (!row) throw ScenarioError::about(where, where + ": " + unknownKeyError(key, s).detail());
  if (!row->eventable)
    throw ScenarioError::about(where, where + ": " + key + " cannot be changed by an event (an event may set " +
                                          eventableKeys(s) + ")");
  return *row;
}

std::vector<Event> eventsFromJson(const Json& value, const std::string& key, const Scenario& s) {
  std::vector<Event> out;
  const Json& list = listOf(value, key);
  for (std::size_t i = 0; i < list.size(); ++i) {
    const std::string where = key + "[" + std::to_string(i) + "]";
    const Json& e = list[i];
    if (!e.is_object()) throw ScenarioError(where, "an object {\"t_s\": T, \"set\": {KEY: VALUE, ...}}", describeJson(e));
    refuseOtherKeys(e, where, {"t_s", "set"}, "an event");
    Event ev;
    ev.t_s = fieldFromJson(e, FieldRow{"t_s", Rule::NonNegative, true, 0.0, "s", "", "", {}}, where);
    if (!e.contains("set")) throw ScenarioError::about(where + ".set", where + ".set is required");
    const Json& set = e.at("set");
    if (!set.is_object() || set.empty())
      throw ScenarioError(where + ".set", "an object of one or more KEY: VALUE", describeJson(set));
    for (auto it = set.begin(); it != set.end(); ++it) {
      const std::string name = where + ".set." + it.key();
      const KeyRow& row = eventRow(s, it.key(), name);
      ev.set.push_back(Assignment{it.key(), valueFromJson(row, it.value(), name)});
    }
    out.push_back(std::move(ev));
  }
  return out;
}

void readList(Scenario& s, const KeyRow& row, const Json& value) {
  if (row.key == "disturbance") s.disturbance = disturbanceFromJson(value, row.key);
  else if (row.key == "events") s.events = eventsFromJson(value, row.key, s);
  else if (row.key == "nominal.terms") s.nominal.terms = termsFromJson(value, row.key);
}

Json listToJson(const Scenario& s, const KeyRow& row) {
  Json out = Json::array();
  if (row.key == "disturbance") {
    for (const Disturbance& d : s.disturbance) {
      Json e = Json::object();
      e["kind"] = std::string(toString(d.kind));
      for (const FieldRow& f : disturbanceFields())
        if (hasField(d.kind, f)) e[f.name] = disturbanceField(d, f.name);
      out.push_back(std::move(e));
    }
  } else if (row.key == "events") {
    for (const Event& ev : s.events) {
      Json set = Json::object();
      for (const Assignment& a : ev.set) set[a.key] = toJson(a.value);
      out.push_back(Json{{"t_s", ev.t_s}, {"set", std::move(set)}});
    }
  } else if (row.key == "nominal.terms") {
    for (const MultisineTerm& t : s.nominal.terms)
      out.push_back(Json{{"amplitude", t.amplitude}, {"omega_rad_per_s", t.omega_rad_per_s}, {"phase_rad", t.phase_rad}});
  }
  return out;
}

bool isSection(const std::string& key) {
  for (const KeyRow& r : keyTable())
    if (r.key.size() > key.size() && r.key.compare(0, key.size(), key) == 0 && r.key[key.size()] == '.') return true;
  return false;
}

// The kinds decide which keys exist and what the others default to: they are read first,
// whatever their place in the file. The model's kind follows the plant's unless given.
void readKinds(Scenario& s, const Json& root) {
  for (const char* section : {"plant", "model", "nominal"}) {
    if (!root.contains(section) || !root.at(section).is_object() || !root.at(section).contains("kind")) continue;
    const std::string key = std::string(section) + ".kind";
    const KeyRow& row = *findKey(key, s);
    row.assign(s, valueFromJson(row, root.at(section).at("kind"), key));
  }
}

void readObject(Scenario& s, const Json& obj, const std::string& prefix) {
  for (auto it = obj.begin(); it != obj.end(); ++it) {
    const std::string key = prefix + it.key();
    if (key == "plant.kind" || key == "model.kind" || key == "nominal.kind") continue;  // readKinds
    if (const KeyRow* row = findKey(key, s)) {
      if (row->type == ValueType::List) readList(s, *row, it.value());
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
    (*node)[std::string(key)] = row->type == ValueType::List ? listToJson(s, *row) : toJson(row->get(s));
  }
  return root;
}

void checkNumber(const std::string& key, double v, Rule r) {
  if (!satisfies(v, r)) throw ScenarioError(key, ruleText(r), formatNumber(v));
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

void validate(const Scenario& s) {
  if (s.plant.kind < 0 || s.plant.kind >= plantKindCount() || s.model.kind < 0 || s.model.kind >= plantKindCount())
    fail("plant.kind and model.kind must be one of " + std::string(plantKindNames()));
  for (const KeyRow* row : keysOf(s))
    if (row->type != ValueType::List) checkedValue(*row, row->get(s));
  if (s.cycleTime_s > s.duration_s)
    throw ScenarioError::about("cycle_time_s", "cycle_time_s must be <= duration_s (" + formatNumber(s.duration_s) +
                                                   "), got " + formatNumber(s.cycleTime_s));

  if (s.nominal.kind == NominalKind::Multisine) {
    if (s.nominal.terms.empty() || s.nominal.terms.size() > kMaxMultisineTerms)
      throw ScenarioError::about("nominal.terms", "nominal.terms must have 1 to " + std::to_string(kMaxMultisineTerms) +
                                                      " terms, got " + std::to_string(s.nominal.terms.size()));
    for (std::size_t i = 0; i < s.nominal.terms.size(); ++i) {
      const std::string where = "nominal.terms[" + std::to_string(i) + "].";
      checkNumber(where + "amplitude", s.nominal.terms[i].amplitude, Rule::Finite);
      checkNumber(where + "omega_rad_per_s", s.nominal.terms[i].omega_rad_per_s, Rule::Finite);
      checkNumber(where + "phase_rad", s.nominal.terms[i].phase_rad, Rule::Finite);
    }
  } else if (!s.nominal.terms.empty()) {
    throw ScenarioError::about("nominal.terms", unknownKeyError("nominal.terms", s).detail());
  }
  if (s.disturbance.size() > kMaxListEntries || s.events.size() > kMaxListEntries)
    fail("at most " + std::to_string(kMaxListEntries) + " disturbance terms and events are supported");
  for (std::size_t i = 0; i < s.disturbance.size(); ++i) {
    const Disturbance& d = s.disturbance[i];
    const std::string where = "disturbance[" + std::to_string(i) + "].";
    for (const FieldRow& f : disturbanceFields())
      if (hasField(d.kind, f)) checkNumber(where + f.name, disturbanceField(d, f.name), f.rule);
  }
  for (std::size_t i = 0; i < s.events.size(); ++i) {
    const Event& e = s.events[i];
    const std::string where = "events[" + std::to_string(i) + "]";
    checkNumber(where + ".t_s", e.t_s, Rule::NonNegative);
    if (e.set.empty()) throw ScenarioError::about(where + ".set", where + ".set must set one or more keys");
    for (const Assignment& a : e.set) {
      const std::string name = where + ".set." + a.key;
      checkedValue(eventRow(s, a.key, name), a.value, name);
    }
  }

  const double cycles = std::round(s.duration_s / s.cycleTime_s);
  if (!(cycles <= static_cast<double>(kMaxCycles)))
    fail("duration_s / cycle_time_s would need " + formatNumber(cycles) + " control cycles; at most " +
         formatNumber(static_cast<double>(kMaxCycles)) + " are supported");
  const double h = s.cycleTime_s / s.plant.substeps;
  const double plantDelay = std::round(s.plant.tau_s / h);
  if (!(plantDelay <= static_cast<double>(kMaxDelaySteps)))
    fail("plant.tau_s needs a delay line of " + formatNumber(plantDelay) + " integration steps; at most " +
         formatNumber(static_cast<double>(kMaxDelaySteps)) + " are supported");
  const double modelDelay = std::round(s.model.tau_s / s.cycleTime_s);
  if (!(modelDelay <= static_cast<double>(kMaxDelaySteps)))
    fail("model.tau_s needs a delay line of " + formatNumber(modelDelay) + " control cycles; at most " +
         formatNumber(static_cast<double>(kMaxDelaySteps)) + " are supported");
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

Override parseOverride(std::string_view spec) {
  const auto eq = spec.find('=');
  if (eq == std::string_view::npos) fail("--set expects KEY=VALUE, got '" + std::string(spec) + "'");
  Override o{std::string(spec.substr(0, eq)), std::string(spec.substr(eq + 1))};
  if (o.key.empty()) fail("--set expects KEY=VALUE with a non-empty KEY, got '" + std::string(spec) + "'");
  return o;
}

namespace {

void applyOverride(Scenario& s, const Override& o) {
  const KeyRow* row = findKey(o.key, s);
  if (!row) throw unknownKeyError(o.key, s).within("--set " + o.key);
  try {
    if (row->type == ValueType::List) {
      Json value;
      try {
        value = Json::parse(o.value);
      } catch (const Json::exception&) {
        throw ScenarioError(o.key, "a list (a JSON array)", "'" + o.value + "'");
      }
      readList(s, *row, value);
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

Scenario twinOf(const Scenario& s) {
  Scenario twin = s;
  twin.controller.adaptive = !s.controller.adaptive;
  for (Event& e : twin.events)
    for (Assignment& a : e.set)
      if (a.key == "controller.adaptive") a.value = !std::get<bool>(a.value);
  return twin;
}

}  // namespace fpi
