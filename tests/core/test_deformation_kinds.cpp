// The deformations as a list of kinds (core/deformation_kinds.h) and the engine made for a
// deformation of a test's own: the identity, which hands the kinematic block's demand on
// unchanged (q̈ᴰᵉᶠ = q̈ᴰᵉˢ, φ = 0), must give the non-adaptive run bit for bit.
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

template <class N>
class IdentityDeformation {
  using T = typename N::T;

 public:
  static constexpr bool kRotation = false;
  static constexpr DeformationKind kKind = DeformationKind::AbstractRotation;  // never chosen from a list

  IdentityDeformation(int, const ControllerParams&, double, bool) {}
  void setParameters(const ControllerParams&, int = 0) {}
  void enter(int, const ControllerParams&, double) {}
  T* shiftedTarget(bool) { return nullptr; }
  DeformedOf<N> adapt(typename N::Index, const T*, T qddDesired, T) { return {qddDesired, N::splat(0.0), N::noLanes()}; }
  void follow(typename N::Index, const T*, T) {}
};

std::vector<Sample> rowsOf(Simulation sim) {
  std::vector<Sample> rows;
  Sample row;
  while (sim.step(row)) rows.push_back(row);
  return rows;
}

TEST(DeformationKinds, TheListChoosesEachKind) {
  EXPECT_EQ(DeformationKinds::size, 2);
  for (DeformationKind kind : {DeformationKind::AbstractRotation, DeformationKind::Rfpt}) {
    const DeformationKind chosen =
        withDeformation(kind, DeformationKinds{}, [&]<template <class> class D>() { return D<ScalarNumbers>::kKind; });
    EXPECT_EQ(chosen, kind);
  }
}

// The choices of controller.deformation, of --compare and of the window's controller menu,
// and the texts they are shown with, come from the list.
TEST(DeformationKinds, TheChoicesWalkTheList) {
  std::vector<std::string> names;
  for (const DeformationInfo& d : DeformationKinds::infos) names.emplace_back(d.name);
  EXPECT_EQ(names, (std::vector<std::string>{"abstract-rotation", "rfpt"}));
  EXPECT_EQ(findKey("controller.deformation", Scenario{})->choices, names);
  const std::vector<ControllerChoice> all = allControllerChoices();
  ASSERT_EQ(all.size(), 2u + DeformationKinds::infos.size());
  EXPECT_EQ(choiceNames(all), "nonadaptive,adaptive,abstract-rotation,rfpt");
  EXPECT_EQ(choiceNames(everyDeformation()), "nonadaptive,abstract-rotation,rfpt");
  for (const DeformationInfo& d : DeformationKinds::infos) {
    const ControllerChoice c = deformationChoice(d.kind);
    EXPECT_EQ(parseControllerList(d.name), std::vector<ControllerChoice>{c});
    EXPECT_EQ(choiceLabel(c), std::string_view(d.label));
    const Scenario s = withController(presetScenario("paper-L5-nonadaptive"), c);
    EXPECT_TRUE(s.controller.adaptive);
    EXPECT_EQ(s.controller.deformation, d.kind);
    EXPECT_NE(findKey("controller.deformation", s)->help.find(std::string(d.name) + ": " + d.description),
              std::string::npos);
  }
  EXPECT_EQ(controllerLabel(withController(Scenario{}, ControllerChoice::Rfpt)), "adaptive (RFPT)");
  EXPECT_EQ(controllerLabel(withController(Scenario{}, ControllerChoice::AbstractRotation)), "adaptive");
}

TEST(DeformationKinds, TheIdentityEqualsTheNonAdaptiveRunBitForBit) {
  for (const char* preset : {"paper-L5-adaptive", "paper-L10-noise-adaptive", "beyond-duffing", "beyond-kick",
                             "beyond-mass-jump", "beyond-pendulum-step"}) {
    Scenario adaptive = presetScenario(preset);
    adaptive.controller.adaptive = true;
    adaptive.duration_s = 2.0;
    Scenario fixed = adaptive;
    fixed.controller.adaptive = false;
    const std::vector<Sample> identity = withKind(adaptive.plant.kind, PlantKinds{}, [&]<class Plant>() {
      return withKind(adaptive.model.kind, PlantKinds{}, [&]<class Model>() {
        return rowsOf(Simulation(std::make_unique<detail::EngineFor<Plant, Model, IdentityDeformation>>(adaptive)));
      });
    });
    const std::vector<Sample> nonAdaptive = rowsOf(Simulation(fixed));
    ASSERT_EQ(identity.size(), nonAdaptive.size()) << preset;
    ASSERT_GT(identity.size(), 1000u) << preset;
    for (std::size_t i = 0; i < identity.size(); ++i)
      ASSERT_EQ(std::memcmp(identity[i].data(), nonAdaptive[i].data(), sizeof(double) * kChannelCount), 0)
          << preset << " cycle " << i;
  }
}

}  // namespace
}  // namespace fpi
