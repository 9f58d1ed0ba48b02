#include "core/keys.h"

#include <cmath>
#include <limits>
#include <set>

#include "core/deformation_kinds.h"
#include "core/list_keys.h"
#include "core/nominal_kinds.h"
#include "core/plant_kinds.h"

namespace fpi {
namespace {

constexpr std::uint64_t kUint64Max = std::numeric_limits<std::uint64_t>::max();

using NumberField = double& (*)(Scenario&);

KeyRow numberRow(std::string key, NumberField field, Rule rule, KeyGroup group, double defaultValue) {
  KeyRow r;
  r.key = std::move(key);
  r.type = ValueType::Number;
  r.rule = rule;
  r.group = group;
  r.get = [field](const Scenario& s) { return KeyValue(field(const_cast<Scenario&>(s))); };
  r.assign = [field](Scenario& s, const KeyValue& v) { field(s) = std::get<double>(v); };
  r.defaultValue = [defaultValue](const Scenario&) { return KeyValue(defaultValue); };
  return r;
}

template <typename T>
KeyRow integerRow(std::string key, T& (*field)(Scenario&), std::uint64_t lo, std::uint64_t hi, KeyGroup group,
                  std::uint64_t defaultValue) {
  KeyRow r;
  r.key = std::move(key);
  r.type = ValueType::Integer;
  r.minimum = lo;
  r.maximum = hi;
  r.group = group;
  r.get = [field](const Scenario& s) {
    return KeyValue(static_cast<std::uint64_t>(field(const_cast<Scenario&>(s))));
  };
  r.assign = [field](Scenario& s, const KeyValue& v) { field(s) = static_cast<T>(std::get<std::uint64_t>(v)); };
  r.defaultValue = [defaultValue](const Scenario&) { return KeyValue(defaultValue); };
  return r;
}

template <typename E>
KeyRow choiceRow(std::string key, E& (*field)(Scenario&), std::vector<E> values, KeyGroup group) {
  KeyRow r;
  r.key = std::move(key);
  r.type = ValueType::Choice;
  for (E e : values) r.choices.emplace_back(toString(e));
  r.group = group;
  r.get = [field](const Scenario& s) { return KeyValue(std::string(toString(field(const_cast<Scenario&>(s))))); };
  r.assign = [field, values](Scenario& s, const KeyValue& v) {
    for (E e : values)
      if (toString(e) == std::get<std::string>(v)) field(s) = e;
  };
  const E first = values.front();
  r.defaultValue = [first](const Scenario&) { return KeyValue(std::string(toString(first))); };
  return r;
}

KeyRow& describeRow(KeyRow& r, std::string unit, std::string symbol, std::string label, std::string help) {
  r.unit = std::move(unit);
  r.symbol = std::move(symbol);
  r.label = std::move(label);
  r.help = std::move(help);
  return r;
}

KeyRow& slider(KeyRow& r, Editor editor, double lo, double hi) {
  r.editor = editor;
  r.sliderMin = lo;
  r.sliderMax = hi;
  return r;
}

// "k̂" from "k", "b̂₁" from "b₁": a combining circumflex after the first character.
std::string hatted(std::string_view symbol) {
  std::size_t end = 1;
  while (end < symbol.size() && (static_cast<unsigned char>(symbol[end]) & 0xC0) == 0x80) ++end;
  return std::string(symbol.substr(0, end)) + "\u0302" + std::string(symbol.substr(end));
}

double& slotOf(PhysicalParams& p, int slot) {
  if (slot == kMassSlot) return p.m;
  if (slot == kDelaySlot) return p.tau_s;
  return p.values[static_cast<std::size_t>(slot)];
}

// One row per kind and parameter: plant.<name> (model = false) or model.<name>.
void addKindRows(std::vector<KeyRow>& t, bool model) {
  for (int k = 0; k < plantKindCount(); ++k) {
    const PlantKindInfo& info = plantKind(k);
    for (const PlantParameter& p : info.parameters) {
      KeyRow r;
      r.key = std::string(model ? "model." : "plant.") + p.name;
      r.type = ValueType::Number;
      r.rule = p.rule;
      r.group = model ? KeyGroup::Model : KeyGroup::Plant;
      r.kindName = info.name;
      r.eventable = p.slot != kDelaySlot;  // the delay line's length is fixed for a run
      r.unit = p.unit;
      r.symbol = model ? hatted(p.symbol) : p.symbol;
      r.label = p.label;
      r.help = std::string(p.help) +
               (model ? " This is the approximate model's value (hatted), which the controller computes its force "
                        "from; the further it is from the plant's, the more the adaptive deformation has to do."
                      : " The controller does not know this value; it uses the model's.");
      const int slot = p.slot;
      r.applies = [model, k](const Scenario& s) { return (model ? s.model.kind : s.plant.kind) == k; };
      r.get = [model, slot](const Scenario& s) {
        auto& pp = const_cast<PhysicalParams&>(model ? static_cast<const PhysicalParams&>(s.model)
                                                     : static_cast<const PhysicalParams&>(s.plant));
        return KeyValue(slotOf(pp, slot));
      };
      r.assign = [model, slot](Scenario& s, const KeyValue& v) {
        slotOf(model ? static_cast<PhysicalParams&>(s.model) : static_cast<PhysicalParams&>(s.plant), slot) =
            std::get<double>(v);
      };
      const double def = model ? p.modelDefault : p.exactDefault;
      r.defaultValue = [def](const Scenario&) { return KeyValue(def); };
      t.push_back(std::move(r));
    }
  }
}

KeyRow kindRow(bool model) {
  KeyRow r;
  r.key = model ? "model.kind" : "plant.kind";
  r.type = ValueType::Choice;
  r.isKind = true;
  for (int k = 0; k < plantKindCount(); ++k) {
    r.choices.emplace_back(plantKind(k).name);
    r.choiceTitles.emplace_back(plantKind(k).title);
  }
  r.group = model ? KeyGroup::Model : KeyGroup::Plant;
  r.get = [model](const Scenario& s) { return KeyValue(std::string(plantKind(model ? s.model.kind : s.plant.kind).name)); };
  r.assign = [model](Scenario& s, const KeyValue& v) {
    const int kind = findPlantKind(std::get<std::string>(v));
    if (model) {
      if (kind != s.model.kind) resetToKind(s.model, kind, true);
      return;
    }
    if (kind == s.plant.kind) return;
    // The model follows the plant's kind while it has the plant's kind (docs/method.md §9.1:
    // model.kind defaults to plant.kind).
    if (s.model.kind == s.plant.kind) resetToKind(s.model, kind, true);
    resetToKind(s.plant, kind, false);
  };
  if (model)
    r.defaultValue = [](const Scenario& s) { return KeyValue(std::string(plantKind(s.plant.kind).name)); };
  else r.defaultValue = [](const Scenario&) { return KeyValue(std::string(plantKind(0).name)); };
  return r;
}

KeyRow listRow(std::string key, KeyGroup group, const ListCodec& list) {
  KeyRow r;
  r.key = std::move(key);
  r.type = ValueType::List;
  r.list = &list;
  r.group = group;
  r.editor = Editor::Hidden;
  return r;
}

KeyRow nominalKindRow() {
  KeyRow r;
  r.key = "nominal.kind";
  r.type = ValueType::Choice;
  r.isKind = true;
  r.group = KeyGroup::Nominal;
  std::string kinds;
  for (int k = 0; k < nominalKindCount(); ++k) {
    r.choices.emplace_back(nominalKind(k).name);
    kinds += std::string(kinds.empty() ? "" : "; ") + nominalKind(k).name + ": " + nominalKind(k).description;
  }
  r.get = [](const Scenario& s) { return KeyValue(std::string(nominalKind(s.nominal.kind).name)); };
  r.assign = [](Scenario& s, const KeyValue& v) {
    const int kind = findNominalKind(std::get<std::string>(v));
    if (kind != s.nominal.kind) resetToNominalKind(s.nominal, kind);  // another kind's keys take its defaults
  };
  r.defaultValue = [](const Scenario&) { return KeyValue(std::string(nominalKind(0).name)); };
  describeRow(r, "", "", "Nominal kind", kinds + ".");
  return r;
}

}  // namespace

std::vector<KeyRow> nominalKeyRows(const NominalKindInfo& info, int k) {
  std::vector<KeyRow> t;
  auto applies = [k](const Scenario& s) { return s.nominal.kind == k; };
  for (const NominalParameter& p : info.parameters) {
    KeyRow r;
    r.key = std::string("nominal.") + p.name;
    r.type = ValueType::Number;
    r.rule = p.rule;
    r.group = KeyGroup::Nominal;
    r.nominalKind = info.name;
    describeRow(r, p.unit, p.symbol, p.label, p.help);
    const auto slot = static_cast<std::size_t>(p.slot);
    r.applies = applies;
    r.get = [slot](const Scenario& s) { return KeyValue(s.nominal.values[slot]); };
    r.assign = [slot](Scenario& s, const KeyValue& v) { s.nominal.values[slot] = std::get<double>(v); };
    const double def = p.defaultValue;
    r.defaultValue = [def](const Scenario&) { return KeyValue(def); };
    t.push_back(std::move(r));
  }
  if (info.termsHelp) {
    KeyRow r = listRow("nominal.terms", KeyGroup::Nominal, kNominalTermsList);
    describeRow(r, "", "", "Terms", info.termsHelp);
    r.applies = applies;
    r.nominalKind = info.name;
    t.push_back(std::move(r));
  }
  return t;
}

std::vector<KeyRow> deformationKeyRows(const DeformationInfo& info, int k) {
  std::vector<KeyRow> t;
  const auto kind = static_cast<std::size_t>(k);
  for (const DeformationParameter& p : info.parameters) {
    KeyRow r;
    r.key = std::string("controller.") + info.name + "." + p.name;
    r.group = KeyGroup::Deformation;
    r.deformationKind = info.name;
    describeRow(r, p.unit, p.symbol, p.label, p.help);
    const auto slot = static_cast<std::size_t>(p.slot);
    if (p.choices.empty()) {
      r.type = ValueType::Number;
      r.rule = p.rule;
      r.eventable = true;
      r.get = [kind, slot](const Scenario& s) { return KeyValue(s.controller.deformations[kind][slot]); };
      r.assign = [kind, slot](Scenario& s, const KeyValue& v) { s.controller.deformations[kind][slot] = std::get<double>(v); };
      const double def = p.defaultValue;
      r.defaultValue = [def](const Scenario&) { return KeyValue(def); };
    } else {
      r.type = ValueType::Choice;
      for (const char* c : p.choices) r.choices.emplace_back(c);
      const std::vector<std::string> names = r.choices;
      r.get = [kind, slot, names](const Scenario& s) {
        return KeyValue(names[static_cast<std::size_t>(s.controller.deformations[kind][slot])]);
      };
      r.assign = [kind, slot, names](Scenario& s, const KeyValue& v) {
        for (std::size_t c = 0; c < names.size(); ++c)
          if (names[c] == std::get<std::string>(v)) s.controller.deformations[kind][slot] = static_cast<double>(c);
      };
      const std::string def = names[static_cast<std::size_t>(p.defaultValue)];
      r.defaultValue = [def](const Scenario&) { return KeyValue(def); };
    }
    t.push_back(std::move(r));
  }
  return t;
}

namespace {

// Keys as a sentence names them: each section's first key in full, the next ones of that
// section by their last part, "or" before the last section ("a, controller.b, c, or
// controller.rfpt.K, B").
std::string keyEnumeration(const std::vector<std::string>& keys) {
  auto sectionOf = [](const std::string& k) {
    const auto dot = k.rfind('.');
    return dot == std::string::npos ? std::string() : k.substr(0, dot);
  };
  std::vector<std::vector<std::string>> groups;
  std::string section;
  for (const std::string& k : keys) {
    if (groups.empty() || sectionOf(k) != section) {
      section = sectionOf(k);
      groups.push_back({k});
    } else {
      groups.back().push_back(k.substr(section.size() + 1));
    }
  }
  std::string out;
  for (std::size_t g = 0; g < groups.size(); ++g) {
    if (g > 0) out += groups.size() > 1 && g + 1 == groups.size() ? ", or " : ", ";
    for (std::size_t i = 0; i < groups[g].size(); ++i) out += (i > 0 ? ", " : "") + groups[g][i];
  }
  return out;
}

std::vector<KeyRow> buildTable() {
  std::vector<KeyRow> t;
  auto add = [&t](KeyRow r) -> KeyRow& {
    t.push_back(std::move(r));
    return t.back();
  };
  using G = KeyGroup;

  // ---- timing, noise, buffer (docs/method.md §2, §4, §6) -------------------------------------
  describeRow(add(numberRow("duration_s", [](Scenario& s) -> double& { return s.duration_s; }, Rule::Positive,
                            G::Timing, 10.0)),
              "s", "T", "Duration T",
              "Simulated time; the run has N = round(T/δt) control cycles and the time axes span it.");
  slider(describeRow(add(numberRow("cycle_time_s", [](Scenario& s) -> double& { return s.cycleTime_s; },
                                   Rule::Positive, G::Timing, 1e-3)),
                     "s", "δt", "Cycle time δt",
                     "The controller measures and sets u once per cycle (and must not exceed T). The accelerations "
                     "are estimated by dividing by δt², so a finer δt amplifies measurement noise into the control "
                     "force; the paper finds δt = 10 ms far calmer than 1 ms with noise."),
         Editor::LogSlider, 1e-4, 1e-1);
  slider(describeRow(add(integerRow<int>("buffer_length", [](Scenario& s) -> int& { return s.bufferLength; }, 3,
                                         kMaxBufferLength, G::Controller, 5)),
                     "samples", "L", "Buffer length L",
                     "How many of the latest measured positions the quadratic least-squares filter fits and the "
                     "deformation works on. A longer buffer smooths noise better but lags behind the motion: the "
                     "paper finds L = 5 good and L = 25 too long. L = 3 means no smoothing."),
         Editor::IntegerSlider, 3, 50);
  {
    KeyRow& r = slider(describeRow(add(numberRow("noise_amplitude",
                                                 [](Scenario& s) -> double& { return s.noiseAmplitude; },
                                                 Rule::NonNegative, G::Timing, 0.0)),
                                   "m", "A_noise", "Noise amplitude",
                                   "The controller sees q̃ = q + A_noise·2(0.5 − r), r uniform in [0, 1): uniform "
                                   "noise in ±A_noise (in the unit of q). The paper uses 0.02. More noise makes the "
                                   "estimated accelerations and the control force fluctuate."),
                       Editor::LinearSlider, 0.0, 0.1);
    r.eventable = true;
  }
  describeRow(add(integerRow<std::uint64_t>("seed", [](Scenario& s) -> std::uint64_t& { return s.seed; }, 0,
                                            kUint64Max, G::Timing, 1)),
              "", "seed", "Seed",
              "SplitMix64 seed of the measurement noise (docs/method.md §4): the same seed gives the same noise on every "
              "machine, and every controller of a comparison gets the same sequence.");
  describeRow(add(numberRow("metrics_from_s", [](Scenario& s) -> double& { return s.metricsFrom_s; },
                            Rule::NonNegative, G::Timing, 0.0)),
              "s", "", "Metrics from",
              "The metrics (rms error, IAE, control effort, …) count only the cycles with t ≥ this time, e.g. to "
              "leave out the initial transient.");

  // ---- the controller (docs/method.md §2, §3, §9.2) ------------------------------------------
  {
    KeyRow r;
    r.key = "controller.adaptive";
    r.type = ValueType::Boolean;
    r.group = G::Controller;
    r.eventable = true;
    r.editor = Editor::Hidden;  // the window's controller selector
    r.get = [](const Scenario& s) { return KeyValue(s.controller.adaptive); };
    r.assign = [](Scenario& s, const KeyValue& v) { s.controller.adaptive = std::get<bool>(v); };
    r.defaultValue = [](const Scenario&) { return KeyValue(true); };
    describeRow(add(std::move(r)), "", "", "Adaptive",
                "true: the deformation adapts the demand to the plant; false: the approximate model gets q̈ᴰᵉˢ "
                "unchanged (the non-adaptive twin).");
  }
  describeRow(add(choiceRow<Kinematic>("controller.kinematic", [](Scenario& s) -> Kinematic& { return s.controller.kinematic; },
                                       {Kinematic::PID, Kinematic::PD}, G::Controller)),
              "", "", "Kinematic block",
              "PID: q̈ᴰᵉˢ = q̈ᴺ + 3Λė + 3Λ²e + Λ³∫e (with the error integral, removes steady errors). PD: q̈ᴰᵉˢ = "
              "q̈ᴺ + 2Λė + Λ²e.");
  {
    KeyRow& r = describeRow(add(numberRow("controller.Lambda_per_s",
                                          [](Scenario& s) -> double& { return s.controller.Lambda_per_s; },
                                          Rule::Positive, G::Controller, 2.0)),
                            "1/s", "Λ", "Λ",
                            "Pole of the kinematic block: the tracking error is prescribed to decay like "
                            "(d/dt + Λ)³∫e = 0 (PID) or (d/dt + Λ)²e = 0 (PD). Larger Λ corrects errors faster but "
                            "asks for larger accelerations and forces.");
    r.eventable = true;
  }
  {
    KeyRow& r = slider(describeRow(add(numberRow("controller.R", [](Scenario& s) -> double& { return s.controller.R; },
                                                 Rule::Positive, G::Controller, 1e4)),
                                   "m", "R", "R",
                                   "The buffers are lifted onto a sphere of radius R in one more dimension, where the "
                                   "abstract rotation works. Larger R makes each rotation smaller and the adaptation "
                                   "gentler; R must exceed the norm of every buffer, or the run stops with \"buffer "
                                   "norm ≥ R\". Unused by RFPT."),
                       Editor::LogSlider, 1.0, 1e6);
    r.eventable = true;
  }
  {
    KeyRow& r = slider(describeRow(add(numberRow("controller.lambda_a",
                                                 [](Scenario& s) -> double& { return s.controller.lambda_a; },
                                                 Rule::UnitInterval, G::Controller, 0.9)),
                                   "", "λₐ", "λₐ",
                                   "Fraction of the angle between the observed and the desired buffer that each "
                                   "cycle's rotation applies. 0 switches the adaptation off; 1 rotates fully. Smaller "
                                   "values converge more slowly but more calmly; the paper uses 0.9. Unused by RFPT."),
                       Editor::LinearSlider, 0.0, 1.0);
    r.eventable = true;
  }
  {
    std::vector<DeformationKind> kinds;
    std::string help;
    for (int k = 0; k < deformationCount(); ++k) {
      const DeformationInfo& d = deformationInfo(static_cast<DeformationKind>(k));
      kinds.push_back(static_cast<DeformationKind>(k));
      help += std::string(help.empty() ? "" : " ") + d.name + ": " + d.description + ".";
    }
    describeRow(add(choiceRow<DeformationKind>(
                    "controller.deformation", [](Scenario& s) -> DeformationKind& { return s.controller.deformation; },
                    kinds, G::Controller)),
                "", "", "Deformation", help)
        .isKind = true;
  }
  for (int k = 0; k < deformationCount(); ++k)
    for (KeyRow& r : deformationKeyRows(deformationInfo(static_cast<DeformationKind>(k)), k)) t.push_back(std::move(r));

  // ---- the exact plant and the approximate model (docs/method.md §1, §9.1) -------------------
  describeRow(add(kindRow(false)), "", "", "Plant kind",
              "The system really controlled: m·q̈ = −g(q(t−τ), q̇(t−τ)) + u + d. Choosing a kind gives its "
              "parameters their defaults; the model follows while it has the plant's kind.");
  addKindRows(t, false);
  describeRow(add(numberRow("plant.q0", [](Scenario& s) -> double& { return s.plant.q0; }, Rule::Finite, G::Plant, 0.0)),
              "m", "q(0)", "Initial position", "The plant's position at t = 0 (and its history before).");
  describeRow(add(numberRow("plant.qdot0", [](Scenario& s) -> double& { return s.plant.qdot0; }, Rule::Finite,
                            G::Plant, 0.0)),
              "m/s", "q̇(0)", "Initial velocity", "The plant's velocity at t = 0 (and its history before).");
  describeRow(add(choiceRow<Integrator>("plant.integrator", [](Scenario& s) -> Integrator& { return s.plant.integrator; },
                                        {Integrator::SemiImplicitEuler, Integrator::ExplicitEuler}, G::Plant)),
              "", "", "Integrator",
              "Semi-implicit Euler (default) updates q̇ first and q with the new q̇; explicit Euler uses the old q̇. "
              "Both hold u constant over a cycle.");
  describeRow(add(integerRow<int>("plant.substeps", [](Scenario& s) -> int& { return s.plant.substeps; }, 1,
                                  kMaxSubsteps, G::Plant, 1)),
              "", "", "Substeps",
              "The plant is integrated with steps h = δt/substeps; more substeps integrate it more accurately (and "
              "resolve its delay on a finer grid) at a higher cost.");
  describeRow(add(kindRow(true)), "", "", "Model kind",
              "The structure the controller believes the plant has; it may differ from the plant's (a structurally "
              "wrong model). By default the plant's kind.");
  addKindRows(t, true);

  // ---- the nominal trajectory (docs/method.md §2, §9.4) --------------------------------------
  add(nominalKindRow());
  for (int k = 0; k < nominalKindCount(); ++k)
    for (KeyRow& r : nominalKeyRows(nominalKind(k), k)) t.push_back(std::move(r));

  // ---- disturbances and events (docs/method.md §9.3) -----------------------------------------
  describeRow(add(listRow("disturbance", G::Disturbance, kDisturbanceList)), "", "d", "Disturbance forces",
              "Force terms d(t) acting on the exact plant, unknown to the model: {\"kind\": \"step\", \"t_s\", "
              "\"amplitude\"}, {\"kind\": \"pulse\", \"t_s\", \"width_s\", \"amplitude\"}, {\"kind\": \"sine\", "
              "\"amplitude\", \"omega_rad_per_s\", \"phase_rad\", \"t_s\"}.");
  // The keys an event may set outside the plant and the model, from the rows' flags.
  std::vector<std::string> others;
  for (const KeyRow& r : t)
    if (r.eventable && r.key.rfind("plant.", 0) != 0 && r.key.rfind("model.", 0) != 0) others.push_back(r.key);
  describeRow(add(listRow("events", G::Events, kEventsList)), "", "", "Events",
              "Changes of parameters during the run: {\"t_s\": T, \"set\": {KEY: VALUE, …}} takes effect at the start "
              "of the first cycle with t ≥ T. KEY is a parameter of the plant or the model (not tau_s), " +
                  keyEnumeration(others) + ".");
  return t;
}

std::string sectionOf(std::string_view key) {
  const auto dot = key.rfind('.');
  return dot == std::string_view::npos ? std::string() : std::string(key.substr(0, dot));
}

}  // namespace

const std::vector<KeyRow>& keyTable() {
  static const std::vector<KeyRow> table = buildTable();
  return table;
}

std::vector<const KeyRow*> keysOf(const Scenario& s) {
  std::vector<const KeyRow*> out;
  for (const KeyRow& r : keyTable())
    if (r.appliesTo(s)) out.push_back(&r);
  return out;
}

const KeyRow* findKey(std::string_view key, const Scenario& s) {
  for (const KeyRow& r : keyTable())
    if (r.key == key && r.appliesTo(s)) return &r;
  return nullptr;
}

bool isScenarioKey(std::string_view key) {
  for (const KeyRow& r : keyTable())
    if (r.key == key) return true;
  return false;
}

const std::vector<std::string>& scenarioKeys() {
  static const std::vector<std::string> keys = [] {
    std::vector<std::string> out;
    std::set<std::string> seen;
    for (const KeyRow& r : keyTable())
      if (seen.insert(r.key).second) out.push_back(r.key);
    return out;
  }();
  return keys;
}

ScenarioError unknownKeyError(std::string_view key, const Scenario& s) {
  const std::string k(key);
  const std::string section = sectionOf(key);
  // A key of another kind: say which kind the scenario has and what its keys are.
  std::string otherKind;
  for (const KeyRow& r : keyTable())
    if (r.key == key && !r.kindName.empty()) otherKind = r.kindName;
  auto keysIn = [&s](const std::string& prefix) {
    std::set<std::string> names;
    for (const KeyRow& r : keyTable()) {
      if (!r.appliesTo(s) || r.key.compare(0, prefix.size(), prefix) != 0) continue;
      const std::string rest = r.key.substr(prefix.size());
      names.insert(rest.substr(0, rest.find('.')));
    }
    std::string out;
    for (const auto& n : names) out += (out.empty() ? "" : ", ") + n;
    return out;
  };
  if (!otherKind.empty() && (section == "plant" || section == "model")) {
    const std::string kind = plantKind(section == "plant" ? s.plant.kind : s.model.kind).name;
    std::string params;
    for (const PlantParameter& p : plantKind(section == "plant" ? s.plant.kind : s.model.kind).parameters)
      params += (params.empty() ? "" : ", ") + std::string(p.name);
    return ScenarioError::about(k, k + " is not a parameter of " + kind + " (its parameters: " + params + ")");
  }
  bool ofAnotherNominal = false;
  for (const KeyRow& r : keyTable())
    if (r.key == key && section == "nominal") ofAnotherNominal = true;
  if (ofAnotherNominal)
    return ScenarioError::about(k, k + " is not a key of the " + std::string(nominalKind(s.nominal.kind).name) +
                                       " nominal (its keys: " + keysIn("nominal.") + ")");
  std::string prefix = section.empty() ? "" : section + ".";
  std::string valid = keysIn(prefix);
  std::string where = section.empty() ? "" : " in " + section;
  if (valid.empty()) {
    valid = keysIn("");
    where.clear();
  }
  return ScenarioError::about(k, "unknown key '" + k + "' (valid keys" + where + ": " + valid + ")");
}

std::string describe(const KeyValue& v, bool quoteStrings) {
  if (const bool* b = std::get_if<bool>(&v)) return *b ? "true" : "false";
  if (const double* d = std::get_if<double>(&v)) return formatNumber(*d);
  if (const auto* u = std::get_if<std::uint64_t>(&v)) return std::to_string(*u);
  const std::string& text = std::get<std::string>(v);
  if (!quoteStrings) return text;
  std::string out = "\"";
  for (char c : text) {
    if (c == '"' || c == '\\') out += '\\';
    out += c;
  }
  out += "\"";
  if (out.size() > 60) out = out.substr(0, 57) + "...";
  return out;
}

namespace {

// Integer bounds print exactly (2^64 − 1 has no exact double).
std::string formatBound(std::uint64_t v) { return std::to_string(v); }

std::string integerRule(const KeyRow& row) { return "an integer >= " + formatBound(row.minimum); }

std::string choiceRule(const KeyRow& row) {
  std::string choices;
  for (const auto& c : row.choices) choices += (choices.empty() ? "\"" : ", \"") + c + "\"";
  return "one of " + choices;
}

}  // namespace

std::string ruleOf(const KeyRow& row) {
  switch (row.type) {
    case ValueType::Number: return ruleText(row.rule);
    case ValueType::Integer: return integerRule(row);
    case ValueType::Boolean: return "true or false";
    case ValueType::Choice: return choiceRule(row);
    case ValueType::List: return "a list (a JSON array)";
  }
  return {};
}

// Brings `v` into the row's own alternative (an integral double for an integer key, an
// integer for a number key) and checks the row's rule; `name` is the key as the message
// names it ("events[0].set.plant.m").
KeyValue checkedValue(const KeyRow& row, const KeyValue& v, const std::string& givenName) {
  const std::string& name = givenName.empty() ? row.key : givenName;
  switch (row.type) {
    case ValueType::Number: {
      double x;
      if (const double* d = std::get_if<double>(&v)) x = *d;
      else if (const auto* u = std::get_if<std::uint64_t>(&v)) x = static_cast<double>(*u);
      else throw ScenarioError(name, ruleText(row.rule), describe(v));
      if (!satisfies(x, row.rule)) throw ScenarioError(name, ruleText(row.rule), formatNumber(x));
      return x;
    }
    case ValueType::Integer: {
      std::uint64_t x = 0;
      if (const auto* u = std::get_if<std::uint64_t>(&v)) x = *u;
      else if (const double* d = std::get_if<double>(&v)) {
        if (!std::isfinite(*d) || std::floor(*d) != *d) throw ScenarioError(name, integerRule(row), describe(v));
        if (*d < static_cast<double>(row.minimum)) throw ScenarioError(name, integerRule(row), formatNumber(*d));
        if (*d >= 18446744073709551616.0 || static_cast<std::uint64_t>(*d) > row.maximum)
          throw ScenarioError(name, "an integer <= " + formatBound(row.maximum), formatNumber(*d));
        x = static_cast<std::uint64_t>(*d);
      } else throw ScenarioError(name, integerRule(row), describe(v));
      if (x < row.minimum) throw ScenarioError(name, integerRule(row), std::to_string(x));
      if (x > row.maximum) throw ScenarioError(name, "an integer <= " + formatBound(row.maximum), std::to_string(x));
      return x;
    }
    case ValueType::Boolean:
      if (!std::holds_alternative<bool>(v)) throw ScenarioError(name, "true or false", describe(v));
      return v;
    case ValueType::Choice:
      if (const auto* text = std::get_if<std::string>(&v)) {
        for (const auto& c : row.choices)
          if (c == *text) return v;
      }
      throw ScenarioError(name, choiceRule(row), describe(v));
    case ValueType::List: break;
  }
  throw ScenarioError::about(name, name + " is a list: give it as a JSON array");
}

double numberOf(const KeyValue& v) {
  if (const double* d = std::get_if<double>(&v)) return *d;
  if (const auto* u = std::get_if<std::uint64_t>(&v)) return static_cast<double>(*u);
  if (const bool* b = std::get_if<bool>(&v)) return *b ? 1.0 : 0.0;
  return std::numeric_limits<double>::quiet_NaN();
}

void setKey(Scenario& s, std::string_view key, const KeyValue& v) {
  const KeyRow* row = findKey(key, s);
  if (!row) throw unknownKeyError(key, s);
  row->assign(s, checkedValue(*row, v));
}

KeyValue getKey(const Scenario& s, std::string_view key) {
  const KeyRow* row = findKey(key, s);
  if (!row || !row->get) throw unknownKeyError(key, s);
  return row->get(s);
}

std::optional<std::vector<Assignment>> eventableChanges(const Scenario& from, const Scenario& to) {
  if (from.plant.kind != to.plant.kind || from.model.kind != to.model.kind || from.nominal.kind != to.nominal.kind ||
      from.disturbance != to.disturbance || from.events != to.events || from.nominal.terms != to.nominal.terms)
    return std::nullopt;
  std::vector<Assignment> changes;
  for (const KeyRow* row : keysOf(from)) {
    if (row->type == ValueType::List) continue;  // compared above
    const KeyValue a = row->get(from), b = row->get(to);
    if (a == b) continue;
    if (!row->eventable) return std::nullopt;
    changes.push_back(Assignment{row->key, b});
  }
  return changes;
}

std::string eventableKeys(const Scenario& s) {
  std::string out;
  for (const KeyRow* r : keysOf(s))
    if (r->eventable) out += (out.empty() ? "" : ", ") + r->key;
  return out;
}

// ---- fields of list entries -----------------------------------------------------------

const std::vector<FieldRow>& disturbanceFields() {
  using D = DisturbanceKind;
  static const std::vector<FieldRow> rows = {
      {"t_s", Rule::NonNegative, false, 0.0, "s", "Onset t_s", "When the term starts acting (≥ 0).",
       {D::Step, D::Pulse, D::Sine}},
      {"amplitude", Rule::Finite, true, 50.0, "N", "Amplitude F", "The force (the peak force of a sine).",
       {D::Step, D::Pulse, D::Sine}},
      {"width_s", Rule::Positive, true, 0.05, "s", "Width W", "How long the pulse lasts (> 0).", {D::Pulse}},
      {"omega_rad_per_s", Rule::Finite, true, 5.0, "rad/s", "Frequency ω", "Angular frequency of the sine.", {D::Sine}},
      {"phase_rad", Rule::Finite, false, 0.0, "rad", "Phase φ₀", "Phase of the sine at its onset.", {D::Sine}},
  };
  return rows;
}

const std::vector<FieldRow>& multisineFields() {
  static const std::vector<FieldRow> rows = {
      {"amplitude", Rule::Finite, true, 0.5, "m", "Amplitude A", "Amplitude of the term.", {}},
      {"omega_rad_per_s", Rule::Finite, true, 2.0, "rad/s", "Frequency ω", "Angular frequency of the term.", {}},
      {"phase_rad", Rule::Finite, false, 0.0, "rad", "Phase φ", "Phase of the term at t = 0.", {}},
  };
  return rows;
}

bool hasField(DisturbanceKind kind, const FieldRow& f) {
  for (DisturbanceKind k : f.kinds)
    if (k == kind) return true;
  return false;
}

double& disturbanceField(Disturbance& d, std::string_view name) {
  if (name == "t_s") return d.t_s;
  if (name == "amplitude") return d.amplitude;
  if (name == "width_s") return d.width_s;
  if (name == "omega_rad_per_s") return d.omega_rad_per_s;
  return d.phase_rad;
}

double disturbanceField(const Disturbance& d, std::string_view name) {
  return disturbanceField(const_cast<Disturbance&>(d), name);
}

std::string keyListing() {
  std::string out;
  std::string lastKey;
  const Scenario defaults;
  for (const KeyRow& r : keyTable()) {
    std::string what;
    switch (r.type) {
      case ValueType::Number: what = ruleText(r.rule); break;
      case ValueType::Integer: what = "an integer from " + std::to_string(r.minimum) + " to " + std::to_string(r.maximum); break;
      case ValueType::Boolean: what = "true or false"; break;
      case ValueType::Choice: {
        for (const auto& c : r.choices) what += (what.empty() ? "" : " | ") + c;
        break;
      }
      case ValueType::List: what = "a list"; break;
    }
    std::string line = "  " + r.key;
    if (!r.kindName.empty()) line += " (" + r.kindName + ")";
    if (!r.nominalKind.empty()) line += " (" + r.nominalKind + ")";
    if (!r.unit.empty()) line += " [" + r.unit + "]";
    line += ": " + what;
    if (r.defaultValue) {
      Scenario ofKind = defaults;
      if (!r.kindName.empty()) {
        const int kind = findPlantKind(r.kindName);
        resetToKind(ofKind.plant, kind, false);
        resetToKind(ofKind.model, kind, true);
      }
      line += ", default " + describe(r.defaultValue(ofKind), false);
    }
    if (r.eventable) line += ", events may set it";
    out += line + "\n";
    lastKey = r.key;
  }
  return out;
}

}  // namespace fpi
