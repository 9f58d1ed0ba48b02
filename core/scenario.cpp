#include "core/scenario.h"

#include <charconv>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <functional>
#include <limits>
#include <set>
#include <sstream>
#include <system_error>

#include <nlohmann/json.hpp>

namespace fpi {
namespace {

using Json = nlohmann::ordered_json;

// Shortest text that reads back to the same double.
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

std::string describe(const Json& v) {
  if (v.is_number_float()) return formatNumber(v.get<double>());
  // replace: a value given on the command line may hold bytes that are not UTF-8.
  std::string text = v.dump(-1, ' ', false, Json::error_handler_t::replace);
  if (text.size() > 60) text = text.substr(0, 57) + "...";
  return text;
}

[[noreturn]] void fail(const std::string& message) { throw ScenarioError(message); }

enum class Rule { Finite, Positive, NonNegative, UnitInterval };

std::string ruleText(Rule r) {
  switch (r) {
    case Rule::Finite: return "a finite number";
    case Rule::Positive: return "a finite number > 0";
    case Rule::NonNegative: return "a finite number >= 0";
    case Rule::UnitInterval: return "a number from 0 to 1";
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
  }
  return false;
}

void checkNumber(std::string_view key, double v, Rule r) {
  if (!satisfies(v, r))
    fail(std::string(key) + " must be " + ruleText(r) + ", got " + formatNumber(v));
}

// Integer bounds print exactly (2^64 − 1 has no exact double).
std::string formatBound(long double v) {
  if (v == 18446744073709551615.0L) return std::to_string(std::numeric_limits<std::uint64_t>::max());
  return formatNumber(static_cast<double>(v));
}

void checkInteger(std::string_view key, long double v, long double lo, long double hi) {
  if (v < lo)
    fail(std::string(key) + " must be an integer >= " + formatBound(lo) + ", got " + formatNumber(static_cast<double>(v)));
  if (v > hi)
    fail(std::string(key) + " must be an integer <= " + formatBound(hi) + ", got " + formatNumber(static_cast<double>(v)));
}

// One settable key of the scenario: its dotted name, how to read it from JSON into the
// struct, and how to write it back.
struct KeyDesc {
  std::string key;
  std::function<void(Scenario&, const Json&)> read;
  std::function<Json(const Scenario&)> write;
};

KeyDesc numberKey(std::string key, double& (*field)(Scenario&), Rule rule) {
  return KeyDesc{
      key,
      [key, field, rule](Scenario& s, const Json& v) {
        if (!v.is_number() || v.is_boolean())
          fail(key + " must be " + ruleText(rule) + ", got " + describe(v));
        double x = v.get<double>();
        if (!std::isfinite(x)) fail(key + " must be " + ruleText(rule) + ", got a value too large for a double");
        checkNumber(key, x, rule);
        field(s) = x;
      },
      [field](const Scenario& s) { return Json(field(const_cast<Scenario&>(s))); }};
}

// An integer key: JSON integers, or numbers with no fractional part, within [lo, hi].
template <typename T>
KeyDesc integerKey(std::string key, T& (*field)(Scenario&), long double lo, long double hi) {
  return KeyDesc{
      key,
      [key, field, lo, hi](Scenario& s, const Json& v) {
        const std::string rule = "an integer >= " + formatNumber(static_cast<double>(lo));
        if (!v.is_number() || v.is_boolean()) fail(key + " must be " + rule + ", got " + describe(v));
        if (v.is_number_unsigned()) {
          auto x = v.get<std::uint64_t>();
          checkInteger(key, static_cast<long double>(x), lo, hi);
          field(s) = static_cast<T>(x);
        } else if (v.is_number_integer()) {
          auto x = v.get<std::int64_t>();
          checkInteger(key, static_cast<long double>(x), lo, hi);
          field(s) = static_cast<T>(x);
        } else {
          double x = v.get<double>();
          if (!std::isfinite(x) || std::floor(x) != x) fail(key + " must be " + rule + ", got " + describe(v));
          checkInteger(key, x, lo, hi);
          field(s) = static_cast<T>(x);
        }
      },
      [field](const Scenario& s) { return Json(field(const_cast<Scenario&>(s))); }};
}

KeyDesc boolKey(std::string key, bool& (*field)(Scenario&)) {
  return KeyDesc{key,
                 [key, field](Scenario& s, const Json& v) {
                   if (!v.is_boolean()) fail(key + " must be true or false, got " + describe(v));
                   field(s) = v.get<bool>();
                 },
                 [field](const Scenario& s) { return Json(field(const_cast<Scenario&>(s))); }};
}

template <typename E>
KeyDesc enumKey(std::string key, E& (*field)(Scenario&), std::vector<E> values) {
  return KeyDesc{key,
                 [key, field, values](Scenario& s, const Json& v) {
                   std::string choices;
                   for (E e : values) choices += (choices.empty() ? "\"" : ", \"") + std::string(toString(e)) + "\"";
                   if (!v.is_string()) fail(key + " must be one of " + choices + ", got " + describe(v));
                   const auto text = v.get<std::string>();
                   for (E e : values)
                     if (text == toString(e)) {
                       field(s) = e;
                       return;
                     }
                   fail(key + " must be one of " + choices + ", got " + describe(v));
                 },
                 [field](const Scenario& s) { return Json(std::string(toString(field(const_cast<Scenario&>(s))))); }};
}

constexpr long double kUint64Max = 18446744073709551615.0L;

const std::vector<KeyDesc>& keyTable() {
  static const std::vector<KeyDesc> table = [] {
    std::vector<KeyDesc> t;
    // Captureless lambdas decay to the field accessor function pointers.
    t.push_back(numberKey("duration_s", [](Scenario& s) -> double& { return s.duration_s; }, Rule::Positive));
    t.push_back(numberKey("cycle_time_s", [](Scenario& s) -> double& { return s.cycleTime_s; }, Rule::Positive));
    t.push_back(integerKey<int>("buffer_length", [](Scenario& s) -> int& { return s.bufferLength; }, 3, kMaxBufferLength));
    t.push_back(numberKey("noise_amplitude", [](Scenario& s) -> double& { return s.noiseAmplitude; }, Rule::NonNegative));
    t.push_back(integerKey<std::uint64_t>("seed", [](Scenario& s) -> std::uint64_t& { return s.seed; }, 0, kUint64Max));
    t.push_back(numberKey("metrics_from_s", [](Scenario& s) -> double& { return s.metricsFrom_s; }, Rule::NonNegative));
    t.push_back(boolKey("controller.adaptive", [](Scenario& s) -> bool& { return s.controller.adaptive; }));
    t.push_back(enumKey<Kinematic>("controller.kinematic", [](Scenario& s) -> Kinematic& { return s.controller.kinematic; },
                                   {Kinematic::PID, Kinematic::PD}));
    t.push_back(numberKey("controller.Lambda_per_s", [](Scenario& s) -> double& { return s.controller.Lambda_per_s; }, Rule::Positive));
    t.push_back(numberKey("controller.R", [](Scenario& s) -> double& { return s.controller.R; }, Rule::Positive));
    t.push_back(numberKey("controller.lambda_a", [](Scenario& s) -> double& { return s.controller.lambda_a; }, Rule::UnitInterval));
    t.push_back(numberKey("plant.k", [](Scenario& s) -> double& { return s.plant.k; }, Rule::Finite));
    t.push_back(numberKey("plant.m", [](Scenario& s) -> double& { return s.plant.m; }, Rule::Positive));
    t.push_back(numberKey("plant.tau_s", [](Scenario& s) -> double& { return s.plant.tau_s; }, Rule::NonNegative));
    t.push_back(numberKey("plant.a", [](Scenario& s) -> double& { return s.plant.a; }, Rule::Finite));
    t.push_back(numberKey("plant.b1", [](Scenario& s) -> double& { return s.plant.b1; }, Rule::Finite));
    t.push_back(numberKey("plant.b2", [](Scenario& s) -> double& { return s.plant.b2; }, Rule::Finite));
    t.push_back(numberKey("plant.q0", [](Scenario& s) -> double& { return s.plant.q0; }, Rule::Finite));
    t.push_back(numberKey("plant.qdot0", [](Scenario& s) -> double& { return s.plant.qdot0; }, Rule::Finite));
    t.push_back(enumKey<Integrator>("plant.integrator", [](Scenario& s) -> Integrator& { return s.plant.integrator; },
                                    {Integrator::SemiImplicitEuler, Integrator::ExplicitEuler}));
    t.push_back(integerKey<int>("plant.substeps", [](Scenario& s) -> int& { return s.plant.substeps; }, 1, kMaxSubsteps));
    t.push_back(numberKey("model.k", [](Scenario& s) -> double& { return s.model.k; }, Rule::Finite));
    t.push_back(numberKey("model.m", [](Scenario& s) -> double& { return s.model.m; }, Rule::Positive));
    t.push_back(numberKey("model.tau_s", [](Scenario& s) -> double& { return s.model.tau_s; }, Rule::NonNegative));
    t.push_back(numberKey("model.a", [](Scenario& s) -> double& { return s.model.a; }, Rule::Finite));
    t.push_back(numberKey("model.b1", [](Scenario& s) -> double& { return s.model.b1; }, Rule::Finite));
    t.push_back(numberKey("model.b2", [](Scenario& s) -> double& { return s.model.b2; }, Rule::Finite));
    t.push_back(enumKey<NominalKind>("nominal.kind", [](Scenario& s) -> NominalKind& { return s.nominal.kind; }, {NominalKind::Sine}));
    t.push_back(numberKey("nominal.amplitude", [](Scenario& s) -> double& { return s.nominal.amplitude; }, Rule::Finite));
    t.push_back(numberKey("nominal.omega_rad_per_s", [](Scenario& s) -> double& { return s.nominal.omega_rad_per_s; }, Rule::Finite));
    t.push_back(numberKey("nominal.offset", [](Scenario& s) -> double& { return s.nominal.offset; }, Rule::Finite));
    return t;
  }();
  return table;
}

const KeyDesc* findKey(std::string_view key) {
  for (const auto& d : keyTable())
    if (d.key == key) return &d;
  return nullptr;
}

// Names the keys that may stand inside the object at `prefix` ("" for the top level).
std::string validKeysAt(const std::string& prefix) {
  std::set<std::string> names;
  std::string seen;
  for (const auto& d : keyTable()) {
    if (d.key.compare(0, prefix.size(), prefix) != 0) continue;
    std::string rest = d.key.substr(prefix.size());
    names.insert(rest.substr(0, rest.find('.')));
  }
  std::string out;
  for (const auto& n : names) out += (out.empty() ? "" : ", ") + n;
  return out;
}

void readObject(Scenario& s, const Json& obj, const std::string& prefix) {
  for (auto it = obj.begin(); it != obj.end(); ++it) {
    const std::string key = prefix + it.key();
    if (const KeyDesc* d = findKey(key)) {
      d->read(s, it.value());
      continue;
    }
    bool isSection = false;
    for (const auto& desc : keyTable())
      if (desc.key.rfind(key + ".", 0) == 0) isSection = true;
    if (!isSection) {
      const std::string where = prefix.empty() ? "" : " in " + prefix.substr(0, prefix.size() - 1);
      fail("unknown key '" + key + "' (valid keys" + where + ": " + validKeysAt(prefix) + ")");
    }
    if (!it.value().is_object()) fail(key + " must be an object, got " + describe(it.value()));
    readObject(s, it.value(), key + ".");
  }
}

Scenario scenarioFromValue(const Json& root) {
  if (!root.is_object()) fail("the scenario must be a JSON object, got " + describe(root));
  Scenario s;
  readObject(s, root, "");
  validate(s);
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
  for (const auto& d : keyTable()) {
    Json* node = &root;
    std::string_view key = d.key;
    std::size_t dot;
    while ((dot = key.find('.')) != std::string_view::npos) {
      node = &(*node)[std::string(key.substr(0, dot))];
      key.remove_prefix(dot + 1);
    }
    (*node)[std::string(key)] = d.write(s);
  }
  return root;
}

}  // namespace

std::string_view toString(Integrator i) {
  return i == Integrator::ExplicitEuler ? "explicit-euler" : "semi-implicit-euler";
}
std::string_view toString(Kinematic k) { return k == Kinematic::PD ? "PD" : "PID"; }
std::string_view toString(NominalKind) { return "sine"; }

std::int64_t Scenario::cycleCount() const {
  const double n = std::round(duration_s / cycleTime_s);
  if (!(n >= 0.0)) return 0;
  if (n > static_cast<double>(kMaxCycles)) return kMaxCycles + 1;
  return static_cast<std::int64_t>(n);
}

void validate(const Scenario& s) {
  checkNumber("duration_s", s.duration_s, Rule::Positive);
  checkNumber("cycle_time_s", s.cycleTime_s, Rule::Positive);
  if (s.cycleTime_s > s.duration_s)
    fail("cycle_time_s must be <= duration_s (" + formatNumber(s.duration_s) + "), got " + formatNumber(s.cycleTime_s));
  checkInteger("buffer_length", s.bufferLength, 3, kMaxBufferLength);
  checkNumber("noise_amplitude", s.noiseAmplitude, Rule::NonNegative);
  checkNumber("metrics_from_s", s.metricsFrom_s, Rule::NonNegative);
  checkNumber("controller.Lambda_per_s", s.controller.Lambda_per_s, Rule::Positive);
  checkNumber("controller.R", s.controller.R, Rule::Positive);
  checkNumber("controller.lambda_a", s.controller.lambda_a, Rule::UnitInterval);
  checkNumber("plant.k", s.plant.k, Rule::Finite);
  checkNumber("plant.m", s.plant.m, Rule::Positive);
  checkNumber("plant.tau_s", s.plant.tau_s, Rule::NonNegative);
  checkNumber("plant.a", s.plant.a, Rule::Finite);
  checkNumber("plant.b1", s.plant.b1, Rule::Finite);
  checkNumber("plant.b2", s.plant.b2, Rule::Finite);
  checkNumber("plant.q0", s.plant.q0, Rule::Finite);
  checkNumber("plant.qdot0", s.plant.qdot0, Rule::Finite);
  checkInteger("plant.substeps", s.plant.substeps, 1, kMaxSubsteps);
  checkNumber("model.k", s.model.k, Rule::Finite);
  checkNumber("model.m", s.model.m, Rule::Positive);
  checkNumber("model.tau_s", s.model.tau_s, Rule::NonNegative);
  checkNumber("model.a", s.model.a, Rule::Finite);
  checkNumber("model.b1", s.model.b1, Rule::Finite);
  checkNumber("model.b2", s.model.b2, Rule::Finite);
  checkNumber("nominal.amplitude", s.nominal.amplitude, Rule::Finite);
  checkNumber("nominal.omega_rad_per_s", s.nominal.omega_rad_per_s, Rule::Finite);
  checkNumber("nominal.offset", s.nominal.offset, Rule::Finite);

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

Scenario scenarioFromJson(std::string_view jsonText) { return scenarioFromValue(parseJson(jsonText, "the scenario")); }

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
  const std::string content = text.str();
  try {
    return scenarioFromValue(parseJson(content, "scenario file '" + path + "'"));
  } catch (const ScenarioError& e) {
    const std::string msg = e.what();
    if (msg.rfind("scenario file", 0) == 0) throw;
    fail("scenario file '" + path + "': " + msg);
  }
}

Override parseOverride(std::string_view spec) {
  const auto eq = spec.find('=');
  if (eq == std::string_view::npos) fail("--set expects KEY=VALUE, got '" + std::string(spec) + "'");
  Override o{std::string(spec.substr(0, eq)), std::string(spec.substr(eq + 1))};
  if (o.key.empty()) fail("--set expects KEY=VALUE with a non-empty KEY, got '" + std::string(spec) + "'");
  return o;
}

Scenario scenarioWithOverrides(std::string_view baseJson, const std::vector<Override>& overrides) {
  Json root = parseJson(baseJson, "the scenario");
  if (!root.is_object()) fail("the scenario must be a JSON object, got " + describe(root));
  for (const auto& o : overrides) {
    if (!findKey(o.key)) {
      std::string prefix;
      if (auto dot = o.key.rfind('.'); dot != std::string::npos) prefix = o.key.substr(0, dot + 1);
      fail("--set " + o.key + ": unknown key '" + o.key + "' (valid keys" +
           (prefix.empty() ? std::string() : " in " + prefix.substr(0, prefix.size() - 1)) + ": " +
           (validKeysAt(prefix).empty() ? validKeysAt("") : validKeysAt(prefix)) + ")");
    }
    Json value;
    try {
      value = Json::parse(o.value);
    } catch (const Json::exception&) {  // parse_error, or out_of_range for a number overflow
      value = o.value;  // not JSON: taken as a string, validated like any other value
    }
    Json* node = &root;
    std::string_view key = o.key;
    std::size_t dot;
    while ((dot = key.find('.')) != std::string_view::npos) {
      const std::string section(key.substr(0, dot));
      if (!node->contains(section)) (*node)[section] = Json::object();
      node = &(*node)[section];
      if (!node->is_object()) fail("--set " + o.key + ": " + section + " is not an object in the scenario");
      key.remove_prefix(dot + 1);
    }
    (*node)[std::string(key)] = value;
  }
  try {
    return scenarioFromValue(root);
  } catch (const ScenarioError& e) {
    if (overrides.empty()) throw;
    // Name the override when the refused key is one of them.
    const std::string msg = e.what();
    for (const auto& o : overrides)
      if (msg.rfind(o.key + " ", 0) == 0) fail("--set " + o.key + "=" + o.value + ": " + msg);
    throw;
  }
}

Scenario applyOverrides(const Scenario& base, const std::vector<Override>& overrides) {
  return scenarioWithOverrides(scenarioToJson(base), overrides);
}

const std::vector<std::string>& scenarioKeys() {
  static const std::vector<std::string> keys = [] {
    std::vector<std::string> k;
    for (const auto& d : keyTable()) k.push_back(d.key);
    return k;
  }();
  return keys;
}

}  // namespace fpi
