#pragma once
// The list of deformations (docs/method.md §2 steps 6–7, §9.2), as PlantKinds lists the plant
// kinds: each a class template on the number type (core/deformation.h) with a
// `static constexpr DeformationInfo kInfo` (core/deformation_kind.h). A deformation's index
// in the list is its DeformationKind. The one place where the scenario's deformation becomes
// a type, once per run: the single run's engine (core/engine.h) and the lockstep kernel
// (core/lockstep_cycle.h) choose theirs from this list.

#include <array>
#include <string_view>

#include "core/deformation_kind.h"
#include "core/kind_list.h"
#include "core/numbers.h"
#include "core/rfpt_deformation.h"
#include "core/rotation_deformation.h"
#include "core/scenario.h"

namespace fpi {

// The deformations as a KindList of their scalar instances (core/kind_list.h): its infos
// and find().
template <template <class> class... Kinds>
struct DeformationList : KindList<Kinds<ScalarNumbers>...> {
  static_assert(sizeof...(Kinds) <= kMaxDeformations, "ControllerParams keeps the values of at most kMaxDeformations");
};

// The one list. The first is the scenario's default; the two that DeformationKind names stay
// where it names them.
using DeformationKinds = DeformationList<RotationDeformation, RfptDeformation>;

int deformationCount();
const DeformationInfo& deformationInfo(DeformationKind kind);

// Calls f.template operator()<Deformation>() for the deformation of kind `kind` in the list
// and returns its result (a default-constructible type).
template <class F, template <class> class... Kinds>
auto withDeformation(DeformationKind kind, DeformationList<Kinds...>, F&& f) {
  using Result = decltype(f.template operator()<RotationDeformation>());
  Result r{};
  int k = 0;
  const int index = static_cast<int>(kind);
  // The fold stops at the deformation whose turn it is.
  static_cast<void>(((k++ == index ? (r = f.template operator()<Kinds>(), true) : false) || ...));
  return r;
}

}  // namespace fpi
