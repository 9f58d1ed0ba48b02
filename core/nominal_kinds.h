#pragma once
// The list of nominal kinds (docs/method.md §2, §9.4), as PlantKinds lists the plant kinds.
// Adding a kind: write its header in core/nominals/ (its rows and qᴺ(t), see
// core/nominal_kind.h) and name it in NominalKinds.

#include <string_view>

#include "core/kind_list.h"
#include "core/nominals/multisine.h"
#include "core/nominals/sine.h"
#include "core/nominals/smooth_step.h"

namespace fpi {

// The one list. Index 0 is the default kind.
using NominalKinds = KindList<SineNominal, MultisineNominal, SmoothStepNominal>;

int nominalKindCount();
const NominalKindInfo& nominalKind(int index);  // index < nominalKindCount()
int findNominalKind(std::string_view name);     // -1 when there is no such kind

}  // namespace fpi
