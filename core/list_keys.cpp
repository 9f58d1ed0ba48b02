#include "core/list_keys.h"

#include <set>

#include "core/json_values.h"
#include "core/nominal_kinds.h"

namespace fpi {

namespace {

using json::describeJson;
using json::fieldFromJson;
using json::fail;
using json::Json;
using json::listOf;
using json::refuseOtherKeys;
using json::toJson;
using json::valueFromJson;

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


void checkNumber(const std::string& key, double v, Rule r) {
  if (!satisfies(v, r)) throw ScenarioError(key, ruleText(r), formatNumber(v));
}

// ---- disturbance ----------------------------------------------------------------------------

void readDisturbance(Scenario& s, const Json& value, const std::string& key) { s.disturbance = disturbanceFromJson(value, key); }

Json writeDisturbance(const Scenario& s) {
  Json out = Json::array();
  for (const Disturbance& d : s.disturbance) {
    Json e = Json::object();
    e["kind"] = std::string(toString(d.kind));
    for (const FieldRow& f : disturbanceFields())
      if (hasField(d.kind, f)) e[f.name] = disturbanceField(d, f.name);
    out.push_back(std::move(e));
  }
  return out;
}

void checkDisturbance(const Scenario& s) {
  if (s.disturbance.size() > kMaxListEntries || s.events.size() > kMaxListEntries)
    fail("at most " + std::to_string(kMaxListEntries) + " disturbance terms and events are supported");
  for (std::size_t i = 0; i < s.disturbance.size(); ++i) {
    const Disturbance& d = s.disturbance[i];
    const std::string where = "disturbance[" + std::to_string(i) + "].";
    for (const FieldRow& f : disturbanceFields())
      if (hasField(d.kind, f)) checkNumber(where + f.name, disturbanceField(d, f.name), f.rule);
  }
}

// ---- events ---------------------------------------------------------------------------------

void readEvents(Scenario& s, const Json& value, const std::string& key) { s.events = eventsFromJson(value, key, s); }

Json writeEvents(const Scenario& s) {
  Json out = Json::array();
  for (const Event& ev : s.events) {
    Json set = Json::object();
    for (const Assignment& a : ev.set) set[a.key] = toJson(a.value);
    out.push_back(Json{{"t_s", ev.t_s}, {"set", std::move(set)}});
  }
  return out;
}

void checkEvents(const Scenario& s) {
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
}

// ---- nominal.terms --------------------------------------------------------------------------

void readTerms(Scenario& s, const Json& value, const std::string& key) { s.nominal.terms = termsFromJson(value, key); }

Json writeTerms(const Scenario& s) {
  Json out = Json::array();
  for (const MultisineTerm& t : s.nominal.terms)
    out.push_back(Json{{"amplitude", t.amplitude}, {"omega_rad_per_s", t.omega_rad_per_s}, {"phase_rad", t.phase_rad}});
  return out;
}

void checkTerms(const Scenario& s) {
  if (nominalKind(s.nominal.kind).termsHelp) {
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
}

}  // namespace

const ListCodec kDisturbanceList{readDisturbance, writeDisturbance, checkDisturbance};
const ListCodec kEventsList{readEvents, writeEvents, checkEvents};
const ListCodec kNominalTermsList{readTerms, writeTerms, checkTerms};

}  // namespace fpi
