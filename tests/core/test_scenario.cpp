#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>

#include "core/keys.h"
#include "core/scenario.h"
#include "test_support.h"

namespace fpi {
namespace {

std::string errorOf(const std::string& json) {
  try {
    scenarioFromJson(json);
  } catch (const ScenarioError& e) {
    return e.what();
  }
  return "";
}

double valueOf(const Scenario& s, const char* key) { return numberOf(getKey(s, key)); }

std::string overrideError(const std::vector<Override>& o) {
  try {
    applyOverrides(Scenario{}, o);
  } catch (const ScenarioError& e) {
    return e.what();
  }
  return "";
}

}  // namespace

TEST(Scenario, EmptyObjectGivesTheDefaultsOfTheSpec) {
  const Scenario s = scenarioFromJson("{}");
  EXPECT_EQ(s.duration_s, 10.0);
  EXPECT_EQ(s.cycleTime_s, 1e-3);
  EXPECT_EQ(s.bufferLength, 5);
  EXPECT_EQ(s.noiseAmplitude, 0.0);
  EXPECT_EQ(s.seed, 1u);
  EXPECT_TRUE(s.controller.adaptive);
  EXPECT_EQ(s.controller.kinematic, Kinematic::PID);
  EXPECT_EQ(s.controller.Lambda_per_s, 2.0);
  EXPECT_EQ(s.controller.R, 1e4);
  EXPECT_EQ(s.controller.lambda_a, 0.9);
  EXPECT_EQ(valueOf(s, "plant.k"), 150.0);
  EXPECT_EQ(s.plant.m, 1.5);
  EXPECT_EQ(s.plant.tau_s, 6e-3);
  EXPECT_EQ(valueOf(s, "plant.a"), 1.2);
  EXPECT_EQ(valueOf(s, "plant.b1"), 1.5);
  EXPECT_EQ(valueOf(s, "plant.b2"), 2.5);
  EXPECT_EQ(s.plant.integrator, Integrator::SemiImplicitEuler);
  EXPECT_EQ(s.plant.substeps, 1);
  EXPECT_EQ(valueOf(s, "model.k"), 100.0);
  EXPECT_EQ(s.model.m, 1.0);
  EXPECT_EQ(s.model.tau_s, 10e-3);
  EXPECT_EQ(valueOf(s, "model.a"), 1.0);
  EXPECT_EQ(valueOf(s, "model.b1"), 1.0);
  EXPECT_EQ(valueOf(s, "model.b2"), 2.0);
  EXPECT_EQ(valueOf(s, "nominal.amplitude"), 1.0);
  EXPECT_EQ(valueOf(s, "nominal.omega_rad_per_s"), 2.0);
  EXPECT_EQ(valueOf(s, "nominal.offset"), 0.0);
  EXPECT_EQ(s.cycleCount(), 10000);
}

TEST(Scenario, SavedFileLoadsBackToTheSameScenario) {
  Scenario s;
  s.duration_s = 3.3;
  s.cycleTime_s = 0.1 / 7.0;  // not a short decimal
  s.bufferLength = 17;
  s.seed = 18446744073709551615ULL;
  s.controller.adaptive = false;
  s.controller.kinematic = Kinematic::PD;
  s.plant.integrator = Integrator::ExplicitEuler;
  s.plant.substeps = 4;
  setKey(s, "model.b2", -0.1);
  setKey(s, "nominal.offset", 1.0 / 3.0);
  const std::string json = scenarioToJson(s);
  EXPECT_EQ(scenarioFromJson(json), s);
  EXPECT_NE(json.find("\"seed\": 18446744073709551615"), std::string::npos);
}

TEST(Scenario, RefusalsNameTheKeyAndTheRule) {
  EXPECT_EQ(errorOf(R"({"buffer_length": 2})"), "buffer_length must be an integer >= 3, got 2");
  EXPECT_EQ(errorOf(R"({"buffer_length": 5.5})"), "buffer_length must be an integer >= 3, got 5.5");
  EXPECT_EQ(errorOf(R"({"buffer_length": 1e30})"), "buffer_length must be an integer <= 100000, got 1e+30");
  EXPECT_EQ(errorOf(R"({"buffer_length": "5"})"), "buffer_length must be an integer >= 3, got \"5\"");
  EXPECT_EQ(errorOf(R"({"duration_s": 0})"), "duration_s must be a finite number > 0, got 0");
  EXPECT_EQ(errorOf(R"({"cycle_time_s": 20})"), "cycle_time_s must be <= duration_s (10), got 20");
  EXPECT_EQ(errorOf(R"({"noise_amplitude": -0.1})"), "noise_amplitude must be a finite number >= 0, got -0.1");
  EXPECT_EQ(errorOf(R"({"seed": -1})"), "seed must be an integer >= 0, got -1");
  EXPECT_EQ(errorOf(R"({"seed": 18446744073709551616})"),
            "seed must be an integer <= 18446744073709551615, got 18446744073709551616");
  EXPECT_EQ(errorOf(R"({"controller": {"lambda_a": 1.5}})"), "controller.lambda_a must be a number from 0 to 1, got 1.5");
  EXPECT_EQ(errorOf(R"({"controller": {"R": 0}})"), "controller.R must be a finite number > 0, got 0");
  EXPECT_EQ(errorOf(R"({"controller": {"adaptive": 1}})"), "controller.adaptive must be true or false, got 1");
  EXPECT_EQ(errorOf(R"({"controller": {"kinematic": "PI"}})"),
            "controller.kinematic must be one of \"PID\", \"PD\", got \"PI\"");
  EXPECT_EQ(errorOf(R"({"plant": {"m": 0}})"), "plant.m must be a finite number > 0, got 0");
  EXPECT_EQ(errorOf(R"({"plant": {"tau_s": -1e-3}})"), "plant.tau_s must be a finite number >= 0, got -0.001");
  EXPECT_EQ(errorOf(R"({"plant": {"substeps": 0}})"), "plant.substeps must be an integer >= 1, got 0");
  EXPECT_EQ(errorOf(R"({"plant": {"integrator": "rk4"}})"),
            "plant.integrator must be one of \"semi-implicit-euler\", \"explicit-euler\", got \"rk4\"");
  EXPECT_EQ(errorOf(R"({"model": {"m": -1}})"), "model.m must be a finite number > 0, got -1");
  EXPECT_EQ(errorOf(R"({"plant": 3})"), "plant must be an object, got 3");
  EXPECT_EQ(errorOf(R"([1, 2])"), "the scenario must be a JSON object, got [1,2]");
  EXPECT_EQ(errorOf(R"({"plant": {"k": 1e999}})"), "the scenario is not valid JSON: number overflow parsing '1e999'");
}

TEST(Scenario, UnknownKeysAreRefusedByName) {
  EXPECT_EQ(errorOf(R"({"bufer_length": 5})").rfind("unknown key 'bufer_length' (valid keys: ", 0), 0u);
  EXPECT_EQ(errorOf(R"({"controller": {"lambda": 0.5}})"),
            "unknown key 'controller.lambda' (valid keys in controller: Lambda_per_s, R, adaptive, deformation, "
            "kinematic, lambda_a, rfpt)");
}

TEST(Scenario, MalformedJsonNamesLineAndColumn) {
  const std::string e = errorOf("{\n  \"seed\": 1,\n  \"duration_s\": ,\n}");
  EXPECT_NE(e.find("the scenario is not valid JSON: line 3, column"), std::string::npos) << e;
  EXPECT_NE(errorOf(R"({"duration_s": NaN})").find("not valid JSON: line 1, column"), std::string::npos);
  EXPECT_NE(errorOf(R"({"duration_s": Infinity})").find("not valid JSON"), std::string::npos);
  EXPECT_NE(errorOf("").find("not valid JSON"), std::string::npos);
}

TEST(Scenario, DuplicateKeysAreRefused) {
  EXPECT_EQ(errorOf(R"({"seed": 1, "seed": 2})"), "the scenario: duplicate key 'seed'");
}

TEST(Scenario, IntegralFloatsAreAcceptedForIntegerKeys) {
  EXPECT_EQ(scenarioFromJson(R"({"buffer_length": 7.0})").bufferLength, 7);
  EXPECT_EQ(scenarioFromJson(R"({"seed": 18446744073709551615})").seed, 18446744073709551615ULL);
}

TEST(Scenario, OverridesTakeDottedKeysAndJsonValues) {
  const Scenario s = applyOverrides(Scenario{}, {{"controller.lambda_a", "0.5"},
                                                 {"plant.integrator", "explicit-euler"},
                                                 {"buffer_length", "12"},
                                                 {"controller.adaptive", "false"}});
  EXPECT_EQ(s.controller.lambda_a, 0.5);
  EXPECT_EQ(s.plant.integrator, Integrator::ExplicitEuler);
  EXPECT_EQ(s.bufferLength, 12);
  EXPECT_FALSE(s.controller.adaptive);
}

TEST(Scenario, BadOverridesAreRefusedByName) {
  EXPECT_EQ(overrideError({{"controller.lambda_a", "2"}}),
            "--set controller.lambda_a=2: controller.lambda_a must be a number from 0 to 1, got 2");
  EXPECT_EQ(overrideError({{"duration_s", "NaN"}}),
            "--set duration_s=NaN: duration_s must be a finite number > 0, got \"NaN\"");
  EXPECT_EQ(overrideError({{"controller.foo", "1"}}).rfind("--set controller.foo: unknown key 'controller.foo'", 0), 0u);
  EXPECT_EQ(overrideError({{"controller", "1"}}).rfind("--set controller: unknown key 'controller'", 0), 0u);
  try {
    parseOverride("lambda_a");
    ADD_FAILURE() << "accepted a --set without '='";
  } catch (const ScenarioError& e) {
    EXPECT_STREQ(e.what(), "--set expects KEY=VALUE, got 'lambda_a'");
  }
}

TEST(Scenario, LimitsThatKeepARunBounded) {
  EXPECT_EQ(errorOf(R"({"duration_s": 1e300, "cycle_time_s": 1e-300})"),
            "duration_s / cycle_time_s would need Infinity control cycles; at most 1000000000000 are supported");
  EXPECT_NE(errorOf(R"({"duration_s": 1e300, "cycle_time_s": 1e-3})").find("control cycles; at most"), std::string::npos);
  EXPECT_NE(errorOf(R"({"plant": {"tau_s": 1e300}})").find("plant.tau_s needs a delay line"), std::string::npos);
  EXPECT_NE(errorOf(R"({"model": {"tau_s": 1e6}})").find("model.tau_s needs a delay line"), std::string::npos);
}

TEST(Scenario, FilesThatCannotBeReadAreNamed) {
  const auto dir = std::filesystem::temp_directory_path();
  try {
    loadScenarioFile(dir.string());
    ADD_FAILURE() << "a directory was accepted";
  } catch (const ScenarioError& e) {
    EXPECT_NE(std::string(e.what()).find(dir.string()), std::string::npos) << e.what();
  }
  try {
    loadScenarioFile("/nonexistent/run.json");
    ADD_FAILURE() << "a missing file was accepted";
  } catch (const ScenarioError& e) {
    EXPECT_STREQ(e.what(), "cannot read scenario file '/nonexistent/run.json'");
  }
  const auto path = dir / "fpi-scenario-test-bad.json";
  std::ofstream(path) << "{\"buffer_length\": 2}";
  try {
    loadScenarioFile(path.string());
    ADD_FAILURE();
  } catch (const ScenarioError& e) {
    EXPECT_EQ(std::string(e.what()), "scenario file '" + path.string() + "': buffer_length must be an integer >= 3, got 2");
  }
  std::filesystem::remove(path);
}

}  // namespace fpi

namespace fpi {

// Found by fuzzing: a --set value that is not UTF-8 was taken as a string and then made
// the error message's JSON serialisation throw.
TEST(Scenario, ValuesThatAreNotUtf8AreRefusedNotThrown) {
  try {
    applyOverrides(Scenario{}, {{"plant.k", std::string("\xff\xfe", 2)}});
    ADD_FAILURE();
  } catch (const ScenarioError& e) {
    EXPECT_EQ(std::string(e.what()).rfind("--set plant.k=", 0), 0u) << e.what();
    EXPECT_NE(std::string(e.what()).find("plant.k must be a finite number, got \""), std::string::npos) << e.what();
  }
  EXPECT_THROW(scenarioFromJson("{\"plant\": {\"integrator\": \"\xff\"}}"), ScenarioError);
}

// Found by fuzzing: a --set number too large for a double made the JSON parser throw an
// exception of another kind than a parse error.
TEST(Scenario, OverrideNumberOverflowIsRefusedByName) {
  try {
    applyOverrides(Scenario{}, {{"plant.k", "1e999"}});
    ADD_FAILURE();
  } catch (const ScenarioError& e) {
    EXPECT_STREQ(e.what(), "--set plant.k=1e999: plant.k must be a finite number, got \"1e999\"");
  }
}



// docs/method.md §9: every refusal names the key (with its list index) and the rule.
TEST(Scenario, RefusalsBeyondThePaperNameTheKey) {
  struct Case {
    const char* json;
    const char* message;  // the whole message, or its start when it ends in "…"
  };
  const Case cases[] = {
      {R"({"plant": {"k3": 1}})", "plant.k3 is not a parameter of van-der-pol (its parameters: k, m, tau_s, a, b1, b2)"},
      {R"({"plant": {"kind": "duffing", "a": 1}})", "plant.a is not a parameter of duffing (its parameters: k, k3, b, m, tau_s)"},
      {R"({"model": {"kind": "pendulum", "k": 1}})", "model.k is not a parameter of pendulum (its parameters: G, b, m, tau_s)"},
      {R"({"plant": {"kind": "rocket"}})",
       "plant.kind must be one of \"van-der-pol\", \"duffing\", \"pendulum\", \"mass-spring-damper\", got \"rocket\""},
      {R"({"model": {"kind": "pendulum", "G": "x"}})", "model.G must be a finite number, got \"x\""},
      {R"({"plant": {"kind": "duffing", "m": 0}})", "plant.m must be a finite number > 0, got 0"},
      {R"({"controller": {"deformation": "rotation"}})",
       "controller.deformation must be one of \"abstract-rotation\", \"rfpt\", got \"rotation\""},
      {R"({"controller": {"rfpt": {"K": 0}}})", "controller.rfpt.K must be a finite number other than 0, got 0"},
      {R"({"controller": {"rfpt": {"B": 1.5}}})", "controller.rfpt.B must be a number from -1 to 1 other than 0, got 1.5"},
      {R"({"controller": {"rfpt": {"B": 0}}})", "controller.rfpt.B must be a number from -1 to 1 other than 0, got 0"},
      {R"({"controller": {"rfpt": {"A": -1e-5}}})", "controller.rfpt.A must be a finite number > 0, got -1e-05"},
      {R"({"controller": {"rfpt": {"sigmoid": "relu"}}})",
       "controller.rfpt.sigmoid must be one of \"tanh\", \"algebraic\", got \"relu\""},
      {R"({"controller": {"rfpt": {"C": 1}}})", "unknown key 'controller.rfpt.C' (valid keys in controller.rfpt: A, B, K, sigmoid)"},
      {R"({"disturbance": {"kind": "step"}})", "disturbance must be a list (a JSON array), got {\"kind\":\"step\"}"},
      {R"({"disturbance": [{"amplitude": 5}]})", "disturbance[0].kind is required (step, pulse or sine)"},
      {R"({"disturbance": [{"kind": "ramp", "amplitude": 5}]})",
       "disturbance[0].kind must be one of \"step\", \"pulse\", \"sine\", got \"ramp\""},
      {R"({"disturbance": [{"kind": "step", "amplitude": 1}, {"kind": "pulse", "t_s": 1, "amplitude": 400}]})",
       "disturbance[1].width_s is required"},
      {R"({"disturbance": [{"kind": "pulse", "width_s": 0, "amplitude": 400}]})",
       "disturbance[0].width_s must be a finite number > 0, got 0"},
      {R"({"disturbance": [{"kind": "step", "amplitude": 1, "width_s": 0.1}]})",
       "unknown key 'disturbance[0].width_s' (valid keys of a step disturbance: amplitude, kind, t_s)"},
      {R"({"disturbance": [{"kind": "sine", "amplitude": 1}]})", "disturbance[0].omega_rad_per_s is required"},
      {R"({"disturbance": [{"kind": "step", "amplitude": 1, "t_s": -1}]})",
       "disturbance[0].t_s must be a finite number >= 0, got -1"},
      {R"({"disturbance": [{"kind": "step", "amplitude": "big"}]})",
       "disturbance[0].amplitude must be a finite number, got \"big\""},
      {R"({"events": [{"t_s": 1, "set": {"plant.m": 2}}, {"t_s": 2, "set": {"plant.tau_s": 0.01}}]})",
       "events[1].set.plant.tau_s: plant.tau_s cannot be changed by an event (an event may set noise_amplitude, …"},
      {R"({"events": [{"t_s": 1, "set": {"plant.k3": 2}}]})",
       "events[0].set.plant.k3: plant.k3 is not a parameter of van-der-pol (its parameters: k, m, tau_s, a, b1, b2)"},
      {R"({"events": [{"t_s": 1, "set": {"plant.m": 0}}]})", "events[0].set.plant.m must be a finite number > 0, got 0"},
      {R"({"events": [{"t_s": 1, "set": {"controller.adaptive": 1}}]})",
       "events[0].set.controller.adaptive must be true or false, got 1"},
      {R"({"events": [{"t_s": 1, "set": {"buffer_length": 7}}]})",
       "events[0].set.buffer_length: buffer_length cannot be changed by an event (…"},
      {R"({"events": [{"t_s": -1, "set": {"plant.m": 2}}]})", "events[0].t_s must be a finite number >= 0, got -1"},
      {R"({"events": [{"set": {"plant.m": 2}}]})", "events[0].t_s is required"},
      {R"({"events": [{"t_s": 1}]})", "events[0].set is required"},
      {R"({"events": [{"t_s": 1, "set": {}}]})", "events[0].set must be an object of one or more KEY: VALUE, got {}"},
      {R"({"events": [{"t_s": 1, "at": 2, "set": {"plant.m": 2}}]})",
       "unknown key 'events[0].at' (valid keys of an event: set, t_s)"},
      {R"({"nominal": {"kind": "square"}})",
       "nominal.kind must be one of \"sine\", \"multisine\", \"smooth-step\", got \"square\""},
      {R"({"nominal": {"kind": "multisine"}})", "nominal.terms must have 1 to 8 terms, got 0"},
      {R"({"nominal": {"kind": "multisine", "amplitude": 1, "terms": [{"amplitude": 1, "omega_rad_per_s": 1}]}})",
       "nominal.amplitude is not a key of the multisine nominal (its keys: kind, offset, terms)"},
      {R"({"nominal": {"kind": "multisine", "terms": [{"amplitude": 1}]}})", "nominal.terms[0].omega_rad_per_s is required"},
      {R"({"nominal": {"kind": "smooth-step", "rise_s": 0}})", "nominal.rise_s must be a finite number > 0, got 0"},
      {R"({"nominal": {"kind": "smooth-step", "offset": 0}})",
       "nominal.offset is not a key of the smooth-step nominal (its keys: from, kind, rise_s, t_s, to)"},
  };
  for (const Case& c : cases) {
    const std::string got = errorOf(c.json);
    std::string want = c.message;
    if (want.size() >= 3 && want.compare(want.size() - 3, 3, "…") == 0)
      EXPECT_EQ(got.rfind(want.substr(0, want.size() - 3), 0), 0u) << c.json << "\n  got: " << got;
    else
      EXPECT_EQ(got, want) << c.json;
  }
  // Nine terms are too many.
  std::string nine = R"({"nominal": {"kind": "multisine", "terms": [)";
  for (int k = 0; k < 9; ++k) nine += std::string(k ? "," : "") + R"({"amplitude": 0.1, "omega_rad_per_s": 1})";
  EXPECT_EQ(errorOf(nine + "]}}"), "nominal.terms must have 1 to 8 terms, got 9");
}

// --set takes a kind first, then that kind's keys; a key of another kind is refused by name.
TEST(Scenario, OverridesFollowTheKindsSetBeforeThem) {
  EXPECT_EQ(overrideError({{"plant.k3", "5"}}).rfind("--set plant.k3: plant.k3 is not a parameter of van-der-pol", 0), 0u);
  const Scenario s = applyOverrides(Scenario{}, {{"plant.kind", "duffing"}, {"plant.k3", "5"}});
  EXPECT_EQ(valueOf(s, "plant.k3"), 5.0);
  EXPECT_EQ(valueOf(s, "model.k3"), 30.0);  // the model followed the plant's kind
  EXPECT_EQ(overrideError({{"disturbance", "[{\"kind\": \"pulse\", \"amplitude\": 1}]"}}),
            "--set disturbance=[{\"kind\": \"pulse\", \"amplitude\": 1}]: disturbance[0].width_s is required");
  const Scenario d = applyOverrides(Scenario{}, {{"events", R"([{"t_s": 2, "set": {"controller.R": 500}}])"}});
  ASSERT_EQ(d.events.size(), 1u);
  EXPECT_EQ(d.events[0].set[0].key, "controller.R");
  EXPECT_EQ(overrideError({{"controller.rfpt.K", "0"}}),
            "--set controller.rfpt.K=0: controller.rfpt.K must be a finite number other than 0, got 0");
  // The structured parts of a refusal, for front ends that word it their own way.
  try {
    applyOverrides(Scenario{}, {{"controller.lambda_a", "2"}});
    ADD_FAILURE();
  } catch (const ScenarioError& e) {
    EXPECT_EQ(e.key(), "controller.lambda_a");
    EXPECT_EQ(e.rule(), "a number from 0 to 1");
    EXPECT_EQ(e.got(), "2");
    EXPECT_EQ(e.detail(), "controller.lambda_a must be a number from 0 to 1, got 2");
    EXPECT_EQ(e.context(), "--set controller.lambda_a=2");
  }
}
}  // namespace fpi
