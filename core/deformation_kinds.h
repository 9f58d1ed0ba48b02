#pragma once
// The list of deformations (docs/method.md §2 steps 6–7, §9.2), as PlantKinds lists the plant
// kinds: each a class template on the number type (core/deformation.h) that names its
// DeformationKind. The one place where the scenario's deformation becomes a type, once per
// run: the single run's engine (core/engine.h) and the lockstep kernel
// (core/lockstep_cycle.h) choose theirs from this list.

#include <array>

#include "core/rfpt_deformation.h"
#include "core/rotation_deformation.h"
#include "core/scenario.h"

namespace fpi {

// What the list says of a deformation outside the cycle: its kind, its name in the scenario
// file and --compare, its label in legends and tables.
struct DeformationInfo {
  DeformationKind kind;
  const char* name;   // "abstract-rotation"
  const char* label;  // "abstract rotation"
  const char* description;  // what the help of controller.deformation says of it
};

template <template <class> class... Kinds>
struct DeformationList {
  static constexpr int size = sizeof...(Kinds);
  static constexpr std::array<DeformationInfo, sizeof...(Kinds)> infos{
      DeformationInfo{Kinds<ScalarNumbers>::kKind, Kinds<ScalarNumbers>::kName, Kinds<ScalarNumbers>::kLabel,
                      Kinds<ScalarNumbers>::kDescription}...};
};

// The one list, in the order of DeformationKind (index = the kind's value). The first is the
// scenario's default.
using DeformationKinds = DeformationList<RotationDeformation, RfptDeformation>;

int deformationCount();
const DeformationInfo& deformationInfo(DeformationKind kind);

// Calls f.template operator()<Deformation>() for the deformation of kind `kind` in the list
// and returns its result (a default-constructible type).
template <class F, template <class> class... Kinds>
auto withDeformation(DeformationKind kind, DeformationList<Kinds...>, F&& f) {
  using Result = decltype(f.template operator()<RotationDeformation>());
  Result r{};
  static_cast<void>(((Kinds<ScalarNumbers>::kKind == kind ? (r = f.template operator()<Kinds>(), true) : false) || ...));
  return r;
}

}  // namespace fpi
