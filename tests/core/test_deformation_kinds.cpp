// The deformations as a list of kinds (core/deformation_kinds.h), and a deformation of a
// test's own added to a list of its own: its rows come from its parameters, and a run chosen
// from that list at unit gain (q̈ᴰᵉᶠ = q̈ᴰᵉˢ, φ = 0) gives the non-adaptive run bit for bit.
#include <gtest/gtest.h>

#include <array>
#include <cstring>
#include <memory>
#include <string>
#include <vector>

#include "core/comparison.h"
#include "core/deformation_kinds.h"
#include "core/engine.h"
#include "core/keys.h"
#include "core/presets.h"
#include "core/simulation.h"

namespace fpi {
namespace {

// A deformation of the test's own, written as a deformation's header is: q̈ᴰᵉᶠ = g·q̈ᴰᵉˢ, its
// gain g a parameter (controller.gain.g). At g = 1 it hands the kinematic block's demand on
// unchanged, which must give the non-adaptive run bit for bit.
template <class N>
class GainDeformation {
  using T = typename N::T;

 public:
  static constexpr bool kRotation = false;
  static constexpr DeformationParameter kParameters[] = {
      {"g", 0, 1.0, Rule::Finite, "", "g", "Gain g", "The factor of q̈ᴰᵉˢ."}};
  static constexpr DeformationInfo kInfo{"gain", "gain", "the demand times a gain", kRotation, kParameters,
                                         "Gain deformation", "A deformation of the test's own"};

  GainDeformation(int, const ControllerParams& c, double, bool) { setParameters(c); }
  void setParameters(const ControllerParams& c, int lane = 0) { N::set(g_, lane, c.deformationValues()[0]); }
  void enter(int lane, const ControllerParams& c, double) { setParameters(c, lane); }
  T* shiftedTarget(bool) { return nullptr; }
  DeformedOf<N> adapt(typename N::Index, const T*, T qddDesired, T) {
    return {g_ * qddDesired, N::splat(0.0), N::noLanes()};
  }
  void follow(typename N::Index, const T*, T) {}

 private:
  T g_ = N::splat(1.0);
};

// The list with it: one line.
using TestDeformations = DeformationList<RotationDeformation, RfptDeformation, GainDeformation>;
constexpr auto kGain = static_cast<DeformationKind>(2);

std::vector<Sample> rowsOf(Simulation sim) {
  std::vector<Sample> rows;
  Sample row;
  while (sim.step(row)) rows.push_back(row);
  return rows;
}

TEST(DeformationKinds, TheListChoosesEachKind) {
  EXPECT_EQ(DeformationKinds::size, 2u);
  EXPECT_EQ(TestDeformations::size, 3u);
  const std::vector<std::string> names{"abstract-rotation", "rfpt", "gain"};
  for (int k = 0; k < 3; ++k) {
    const std::string chosen = withDeformation(static_cast<DeformationKind>(k), TestDeformations{},
                                               [&]<template <class> class D>() { return std::string(D<ScalarNumbers>::kInfo.name); });
    EXPECT_EQ(chosen, names[static_cast<std::size_t>(k)]);
    EXPECT_EQ(TestDeformations::find(names[static_cast<std::size_t>(k)]), k);
  }
  EXPECT_EQ(TestDeformations::find("none"), -1);
}

// A deformation's rows come from its parameters, as the table makes them for the list's.
TEST(DeformationKinds, ItsRowsComeFromItsParameters) {
  const std::vector<KeyRow> rows = deformationKeyRows(*TestDeformations::infos[2], 2);
  ASSERT_EQ(rows.size(), 1u);
  const KeyRow& g = rows[0];
  EXPECT_EQ(g.key, "controller.gain.g");
  EXPECT_EQ(g.type, ValueType::Number);
  EXPECT_EQ(g.group, KeyGroup::Deformation);
  EXPECT_EQ(g.deformationKind, "gain");
  EXPECT_EQ(g.label, "Gain g");
  EXPECT_TRUE(g.eventable);
  Scenario s;
  EXPECT_EQ(numberOf(g.defaultValue(s)), 1.0);
  g.assign(s, KeyValue(0.5));
  EXPECT_EQ(s.controller.deformations[2][0], 0.5);
  EXPECT_EQ(numberOf(g.get(s)), 0.5);
  // The list's own: RFPT's four, in the order of its JSON object, the sigmoid a choice.
  std::vector<std::string> keys;
  for (const KeyRow& r : deformationKeyRows(deformationInfo(DeformationKind::Rfpt), 1)) keys.push_back(r.key);
  EXPECT_EQ(keys, (std::vector<std::string>{"controller.rfpt.K", "controller.rfpt.B", "controller.rfpt.A",
                                            "controller.rfpt.sigmoid"}));
  EXPECT_EQ(findKey("controller.rfpt.sigmoid", Scenario{})->choices, (std::vector<std::string>{"tanh", "algebraic"}));
  EXPECT_EQ(std::get<std::string>(getKey(Scenario{}, "controller.rfpt.sigmoid")), "tanh");
  EXPECT_EQ(numberOf(getKey(Scenario{}, "controller.rfpt.K")), 1e5);
}

// The choices of controller.deformation, of --compare and of the window's controller menu,
// and the texts they are shown with, come from the list.
TEST(DeformationKinds, TheChoicesWalkTheList) {
  std::vector<std::string> names;
  for (const DeformationInfo* d : DeformationKinds::infos) names.emplace_back(d->name);
  EXPECT_EQ(names, (std::vector<std::string>{"abstract-rotation", "rfpt"}));
  EXPECT_EQ(findKey("controller.deformation", Scenario{})->choices, names);
  const std::vector<ControllerChoice> all = allControllerChoices();
  ASSERT_EQ(all.size(), 2u + DeformationKinds::infos.size());
  EXPECT_EQ(choiceNames(all), "nonadaptive,adaptive,abstract-rotation,rfpt");
  EXPECT_EQ(choiceNames(everyDeformation()), "nonadaptive,abstract-rotation,rfpt");
  for (std::size_t k = 0; k < DeformationKinds::size; ++k) {
    const DeformationInfo& d = *DeformationKinds::infos[k];
    const DeformationKind kind = static_cast<DeformationKind>(k);
    const ControllerChoice c = deformationChoice(kind);
    EXPECT_EQ(parseControllerList(d.name), std::vector<ControllerChoice>{c});
    EXPECT_EQ(choiceLabel(c), std::string_view(d.label));
    const Scenario s = withController(presetScenario("paper-L5-nonadaptive"), c);
    EXPECT_TRUE(s.controller.adaptive);
    EXPECT_EQ(s.controller.deformation, kind);
    EXPECT_NE(findKey("controller.deformation", s)->help.find(std::string(d.name) + ": " + d.description),
              std::string::npos);
  }
  EXPECT_EQ(controllerLabel(withController(Scenario{}, ControllerChoice::Rfpt)), "adaptive (RFPT)");
  EXPECT_EQ(controllerLabel(withController(Scenario{}, ControllerChoice::AbstractRotation)), "adaptive");
}

// The test's deformation, chosen from its list as a run chooses the list's: at g = 1 it is
// the non-adaptive run bit for bit; at g = 0.5 it is not.
TEST(DeformationKinds, AUnitGainEqualsTheNonAdaptiveRunBitForBit) {
  for (const char* preset : {"paper-L5-adaptive", "paper-L10-noise-adaptive", "beyond-duffing", "beyond-kick",
                             "beyond-mass-jump", "beyond-pendulum-step"}) {
    Scenario adaptive = presetScenario(preset);
    adaptive.controller.adaptive = true;
    adaptive.duration_s = 2.0;
    Scenario fixed = adaptive;
    fixed.controller.adaptive = false;
    auto rowsWithGain = [&](double gain) {
      Scenario s = adaptive;
      s.controller.deformation = kGain;
      s.controller.deformations[2][0] = gain;
      return withDeformation(kGain, TestDeformations{}, [&]<template <class> class D>() {
        return withKind(s.plant.kind, PlantKinds{}, [&]<class Plant>() {
          return withKind(s.model.kind, PlantKinds{}, [&]<class Model>() {
            return rowsOf(Simulation(std::make_unique<detail::EngineFor<Plant, Model, D>>(s)));
          });
        });
      });
    };
    const std::vector<Sample> unit = rowsWithGain(1.0), half = rowsWithGain(0.5);
    const std::vector<Sample> nonAdaptive = rowsOf(Simulation(fixed));
    ASSERT_EQ(unit.size(), nonAdaptive.size()) << preset;
    ASSERT_GT(unit.size(), 1000u) << preset;
    for (std::size_t i = 0; i < unit.size(); ++i)
      ASSERT_EQ(std::memcmp(unit[i].data(), nonAdaptive[i].data(), sizeof(double) * kChannelCount), 0)
          << preset << " cycle " << i;
    bool differs = half.size() != nonAdaptive.size();
    for (std::size_t i = 0; !differs && i < half.size(); ++i)
      differs = std::memcmp(half[i].data(), nonAdaptive[i].data(), sizeof(double) * kChannelCount) != 0;
    EXPECT_TRUE(differs) << preset;
  }
}

}  // namespace
}  // namespace fpi
