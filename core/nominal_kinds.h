#pragma once
// The list of nominal kinds (docs/method.md §2, §9.4), as PlantKinds lists the plant kinds.
// Adding a kind: write its header in core/nominals/ (its rows and qᴺ(t), see
// core/nominal_kind.h) and name it in NominalKinds.

#include <array>
#include <string_view>

#include "core/nominals/multisine.h"
#include "core/nominals/sine.h"
#include "core/nominals/smooth_step.h"

namespace fpi {

template <class... Kinds>
struct NominalList {
  static constexpr int size = sizeof...(Kinds);
  static constexpr std::array<const NominalKindInfo*, sizeof...(Kinds)> infos{&Kinds::kInfo...};
};

// The one list. Index 0 is the default kind.
using NominalKinds = NominalList<SineNominal, MultisineNominal, SmoothStepNominal>;

int nominalKindCount();
const NominalKindInfo& nominalKind(int index);  // index < nominalKindCount()
int findNominalKind(std::string_view name);     // -1 when there is no such kind

// Calls f.template operator()<Kind>() for the kind at `index` in the list and returns its
// result (a default-constructible type).
template <class F, class... Kinds>
auto withNominalKind(int index, NominalList<Kinds...>, F&& f) {
  using Result = decltype(f.template operator()<SineNominal>());
  Result r{};
  int k = 0;
  static_cast<void>(((k++ == index ? (r = f.template operator()<Kinds>(), true) : false) || ...));
  return r;
}

}  // namespace fpi
