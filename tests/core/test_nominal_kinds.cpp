// The nominals as a list of kinds (core/nominal_kinds.h), and a kind of a test's own: a ramp
// qᴺ = c + v·t, one struct and one line in a list. Its rows come out of the same generator as
// the table's, and a run made with it tracks it; at v = 0 the ramp is the constant c, which
// the smooth step from c to c (with its start beyond the run) also is, so the two runs must
// agree bit for bit.
#include <gtest/gtest.h>

#include <cstring>
#include <memory>
#include <vector>

#include "core/deformation_kinds.h"
#include "core/engine.h"
#include "core/keys.h"
#include "core/nominal.h"
#include "core/presets.h"
#include "core/simulation.h"

namespace fpi {
namespace {

struct RampNominal {
  enum Slot { Offset, Slope };
  static constexpr NominalParameter kParameters[] = {
      {"offset", Offset, 0.0, Rule::Finite, "m", "c", "Offset c", "Where the ramp starts."},
      {"slope_m_per_s", Slope, 0.1, Rule::Finite, "m/s", "v", "Slope v", "How fast the ramp rises."},
  };
  static constexpr NominalKindInfo kInfo{"ramp", "c + v·t", kParameters};
  static NominalPoint at(const NominalParams& n, double t) {
    return {n.values[Offset] + n.values[Slope] * t, n.values[Slope], 0.0};
  }
};

// The one line: the program's list with the ramp after it.
using WithRamp = KindList<SineNominal, MultisineNominal, SmoothStepNominal, RampNominal>;
constexpr int kRamp = 3;

std::vector<Sample> rowsOf(Simulation sim) {
  std::vector<Sample> rows;
  Sample row;
  while (sim.step(row)) rows.push_back(row);
  return rows;
}

// A run of the paper's plant and deformation (the preset's) with the ramp as its nominal.
std::vector<Sample> rampRun(const Scenario& s) {
  using Engine = detail::EngineFor<VanDerPol, VanDerPol, RotationDeformation>;
  return rowsOf(Simulation(std::make_unique<Engine>(s, NominalSource(s.nominal, s.cycleTime_s, WithRamp{}))));
}

TEST(NominalKinds, TheListNamesEachKindOnce) {
  ASSERT_EQ(nominalKindCount(), 3);
  for (int k = 0; k < nominalKindCount(); ++k) {
    const char* name = withKind(k, NominalKinds{}, [&]<class K>() { return K::kInfo.name; });
    EXPECT_STREQ(name, nominalKind(k).name);
    EXPECT_EQ(findNominalKind(name), k);
  }
  EXPECT_EQ(findNominalKind("ramp"), -1);
  // The table's nominal.kind offers the list's kinds, in its order.
  EXPECT_EQ(findKey("nominal.kind", Scenario{})->choices, (std::vector<std::string>{"sine", "multisine", "smooth-step"}));
}

TEST(NominalKinds, ATestKindGetsItsRowsFromTheGenerator) {
  const std::vector<KeyRow> rows = nominalKeyRows(RampNominal::kInfo, kRamp);
  ASSERT_EQ(rows.size(), 2u);
  EXPECT_EQ(rows[0].key, "nominal.offset");
  EXPECT_EQ(rows[1].key, "nominal.slope_m_per_s");
  EXPECT_EQ(rows[1].unit, "m/s");
  EXPECT_EQ(rows[1].nominalKind, "ramp");
  EXPECT_EQ(std::get<double>(rows[1].defaultValue(Scenario{})), 0.1);
  Scenario s;
  EXPECT_FALSE(rows[1].appliesTo(s));  // a sine
  s.nominal.kind = kRamp;
  s.nominal.values = {};
  EXPECT_TRUE(rows[1].appliesTo(s));
  rows[1].assign(s, KeyValue(0.25));
  EXPECT_EQ(s.nominal.values[RampNominal::Slope], 0.25);
  EXPECT_EQ(std::get<double>(rows[1].get(s)), 0.25);
  EXPECT_EQ(checkedValue(rows[1], KeyValue(-3.0)), KeyValue(-3.0));
}

TEST(NominalKinds, ARunTracksATestKind) {
  Scenario s = presetScenario("paper-L5-adaptive");
  s.duration_s = 4.0;
  s.nominal.kind = kRamp;
  s.nominal.values = {0.2, 0.1};
  const std::vector<Sample> rows = rampRun(s);
  ASSERT_EQ(rows.size(), 4000u);
  for (std::size_t i = 0; i < rows.size(); ++i) {
    const double t = static_cast<double>(i) * s.cycleTime_s;
    ASSERT_EQ(rows[i].qN(), 0.2 + 0.1 * t) << i;
    ASSERT_EQ(rows[i].qN_dot(), 0.1) << i;
    ASSERT_EQ(rows[i].qN_ddot(), 0.0) << i;
  }
  // Started at q = 0, 0.2 below the ramp: after 3 s the error is under a tenth of that (the
  // paper's sine, in the same preset, is within 0.026 of its nominal by then).
  const double start = std::abs(rows.front().q() - rows.front().qN());
  EXPECT_NEAR(start, 0.2, 1e-12);
  for (std::size_t i = 3000; i < rows.size(); ++i)
    ASSERT_LT(std::abs(rows[i].q() - rows[i].qN()), 0.1 * start) << i;
}

TEST(NominalKinds, AFlatRampEqualsAFlatSmoothStepBitForBit) {
  for (const char* preset : {"paper-L5-adaptive", "paper-L5-noise-adaptive"}) {
    Scenario ramp = presetScenario(preset);
    ramp.duration_s = 2.0;
    Scenario step = ramp;
    ramp.nominal.kind = kRamp;
    ramp.nominal.values = {0.3, 0.0};
    setKey(step, "nominal.kind", std::string("smooth-step"));
    for (const char* key : {"nominal.from", "nominal.to"}) setKey(step, key, 0.3);
    setKey(step, "nominal.t_s", 1e9);  // x = 0 throughout: qᴺ = 0.3, q̇ᴺ = q̈ᴺ = +0
    const std::vector<Sample> a = rampRun(ramp), b = rowsOf(Simulation(step));
    ASSERT_EQ(a.size(), b.size()) << preset;
    ASSERT_EQ(a.size(), 2000u) << preset;  // the whole run
    for (std::size_t i = 0; i < a.size(); ++i)
      ASSERT_EQ(std::memcmp(a[i].data(), b[i].data(), sizeof(double) * kChannelCount), 0) << preset << " cycle " << i;
  }
}

}  // namespace
}  // namespace fpi
