#pragma once
// The list of plant kinds (docs/method.md §9.1). Adding a kind: write its header in core/plants/
// (its g(q, q̇) and its parameter rows, see core/plant_kind.h) and name it in PlantKinds.

#include <cstddef>
#include <string>
#include <string_view>
#include <utility>

#include "core/kind_list.h"
#include "core/plants/duffing.h"
#include "core/plants/mass_spring_damper.h"
#include "core/plants/pendulum.h"
#include "core/plants/van_der_pol.h"

namespace fpi {

// The one list. Index 0 is the default kind.
using PlantKinds = KindList<VanDerPol, Duffing, Pendulum, MassSpringDamper>;

int plantKindCount();
const PlantKindInfo& plantKind(int index);  // index < plantKindCount()
int findPlantKind(std::string_view name);   // -1 when there is no such kind
// "van-der-pol, duffing, pendulum, mass-spring-damper"
std::string_view plantKindNames();

// The unit of a recorded channel for a plant kind: the channel's own unit (core/channels.h,
// in metres and newtons) with the kind's units of position and force ("rad/s²" for the
// pendulum's accelerations).
std::string channelUnit(std::string_view channelUnit, int kind);

// −g(q, q̇) of kind K, as the kind writes it where its order of operations matters.
template <class K, class N = ScalarNumbers, class T = typename N::T>
inline T negativeG(const T* v, T q, T qDot) {
  if constexpr (requires { K::template negativeG<N>(v, q, qDot); }) return K::template negativeG<N>(v, q, qDot);
  else return -K::template g<N>(v, q, qDot);
}

// The approximate model's force m̂·q̈ᴰᵉᶠ + ĝ(q̄, q̄̇) of §9.1 with kind K.
template <class K, class N = ScalarNumbers, class T = typename N::T>
inline T modelForce(const T* v, T m, T qddDeformed, T q, T qDot) {
  if constexpr (requires { K::template modelForce<N>(v, m, qddDeformed, q, qDot); })
    return K::template modelForce<N>(v, m, qddDeformed, q, qDot);
  else return m * qddDeformed + K::template g<N>(v, q, qDot);
}


}  // namespace fpi
