#pragma once
// The table of scenario keys: every key declared once, with its type, rule, default (per
// kind where it depends on one), unit, symbol, label, help text, choices, and whether an
// event may change it during a run. The JSON reader and writer, validation, --set,
// --sweep, the events' checks, the window's parameter panel, the help's glossary and
// --help's key list all walk this table; none keeps a list of its own.
//
// A dotted key may have one row per kind: "plant.k" of van der Pol and "plant.k" of the
// Duffing oscillator are two rows (their defaults and help differ). findKey picks the one
// that applies to a scenario.

#include <cstdint>
#include <functional>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "core/rules.h"
#include "core/scenario.h"

namespace fpi {

struct ListCodec;  // core/list_keys.h

enum class ValueType {
  Number,   // a finite double under `rule`
  Integer,  // a whole number in [minimum, maximum]
  Boolean,
  Choice,   // one of `choices`
  List      // a JSON array of objects (disturbance, events, nominal.terms): its own editor
};

// Where a key belongs in the window and the glossary.
enum class KeyGroup { Controller, Deformation, Timing, Plant, Model, Nominal, Disturbance, Events };

// How the window edits a number: a slider with a spin box over the usual range, or a spin
// box alone (Spin). The spin box always takes the whole valid range of the rule.
enum class Editor { Spin, LinearSlider, LogSlider, IntegerSlider, Hidden };

struct KeyRow {
  std::string key;  // dotted: "controller.lambda_a"
  ValueType type = ValueType::Number;
  Rule rule = Rule::Finite;          // Number
  std::uint64_t minimum = 0;         // Integer
  std::uint64_t maximum = 0;
  std::vector<std::string> choices;  // Choice
  std::vector<std::string> choiceTitles;  // Choice: how texts name each choice ("Duffing oscillator"); empty: by itself
  std::string unit;                  // "s", "N/m"; empty when dimensionless
  std::string symbol;                // "λₐ"
  std::string label;                 // "Rotation fraction λₐ"
  std::string help;                  // tooltip and glossary text
  KeyGroup group = KeyGroup::Controller;
  bool eventable = false;            // an event (and a live change) may set it
  bool isKind = false;               // a kind: its value decides which other rows apply or are shown
                                     // (the panel rebuilds them, undo names the change of kind)
  Editor editor = Editor::Spin;
  double sliderMin = 0.0, sliderMax = 0.0;  // the slider's usual range
  std::string kindName;              // the plant kind this row belongs to ("duffing"); empty: every kind
  std::string nominalKind;           // the nominal kind this row belongs to ("smooth-step"); empty: every kind
  std::string deformationKind;       // Deformation: the deformation whose parameter it is ("rfpt")

  std::function<bool(const Scenario&)> applies;  // empty: always
  std::function<KeyValue(const Scenario&)> get;   // not for lists
  std::function<void(Scenario&, const KeyValue&)> assign;  // stores a checked value (kinds: resets defaults)
  std::function<KeyValue(const Scenario&)> defaultValue;    // under the scenario's kinds
  const ListCodec* list = nullptr;  // List: how it is read, written and checked (core/list_keys.h)

  bool appliesTo(const Scenario& s) const { return !applies || applies(s); }
};

// Every row, in the order of the JSON file.
const std::vector<KeyRow>& keyTable();
// The rows of the nominal kind at `index` of its list, as keyTable holds them for each kind
// of NominalKinds (core/nominal_kinds.h): one per parameter, then nominal.terms where the
// kind takes terms.
std::vector<KeyRow> nominalKeyRows(const NominalKindInfo& info, int index);
// The rows of the deformation at `index` of its list, as keyTable holds them for each
// deformation of DeformationKinds (core/deformation_kinds.h): controller.<name>.<parameter>,
// in the order of its parameters.
std::vector<KeyRow> deformationKeyRows(const DeformationInfo& info, int index);
// The rows that apply to `s` (its kinds), in order.
std::vector<const KeyRow*> keysOf(const Scenario& s);
// The row of `key` that applies to `s`; nullptr when there is none.
const KeyRow* findKey(std::string_view key, const Scenario& s);
// Whether `key` is a key of some kind (or of every kind).
bool isScenarioKey(std::string_view key);
// Every dotted key once, in table order.
const std::vector<std::string>& scenarioKeys();
// Why `key` is not a key of `s`: "unknown key 'x' (valid keys: …)" or "plant.k3 is not a
// parameter of van-der-pol (…)".
ScenarioError unknownKeyError(std::string_view key, const Scenario& s);

// Checks `v` against the row's type and rule and returns it as the row stores it (an
// integral number for an integer key becomes an integer); throws ScenarioError naming the
// key, or `name` when given ("events[0].set.plant.m").
KeyValue checkedValue(const KeyRow& row, const KeyValue& v, const std::string& name = {});
// What a value of the row must be, as messages say it ("an integer >= 3", "true or false").
std::string ruleOf(const KeyRow& row);
// Parses a value as --set takes it: JSON, or else the text as a string; then checks it.
KeyValue parseValue(const KeyRow& row, std::string_view text);
// Sets a key of `s` (checked; not the whole scenario: call validate()). Throws ScenarioError.
void setKey(Scenario& s, std::string_view key, const KeyValue& v);
// The value of a key of `s`; throws ScenarioError when `s` has no such key.
KeyValue getKey(const Scenario& s, std::string_view key);
// A key's value as a number (Number, Integer and Boolean keys).
double numberOf(const KeyValue& v);
// "0.5", "true", "\"pendulum\"" as messages show values; "pendulum" without quotes when bare.
std::string describe(const KeyValue& v, bool quoteStrings = true);

// What changed from `from` to `to` as the keys of an event: each key an event may set whose
// value differs, with its value in `to` (in table order). nullopt when anything else
// differs too (a kind, L, δt, the lists of events or disturbances, …): such a change needs
// a new run from t = 0.
std::optional<std::vector<Assignment>> eventableChanges(const Scenario& from, const Scenario& to);

// The keys an event may set, under the scenario's kinds, comma separated (for messages).
std::string eventableKeys(const Scenario& s);

// One field of a list entry (a disturbance term, a multisine term), for editors and help.
struct FieldRow {
  std::string name;       // "width_s"
  Rule rule;
  bool required;
  double defaultValue;    // of an optional field; for a required one, what an editor starts a new entry with
  std::string unit, label, help;
  std::vector<DisturbanceKind> kinds;  // disturbance fields: the kinds that have it
};
const std::vector<FieldRow>& disturbanceFields();
const std::vector<FieldRow>& multisineFields();
double& disturbanceField(Disturbance& d, std::string_view name);
double disturbanceField(const Disturbance& d, std::string_view name);
bool hasField(DisturbanceKind kind, const FieldRow& f);

// The glossary of every key as plain text, for --help ("KEY  type, rule, default  help").
std::string keyListing();

}  // namespace fpi
