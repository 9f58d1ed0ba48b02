#pragma once
// The adaptive deformation of the controller (docs/method.md §2 steps 6–7, §9.2): what it makes of
// the kinematic block's demand q̈ᴰᵉˢ. Each deformation is a class template of its own on the
// number type (core/numbers.h) with the same members, chosen once per run as a template
// parameter of the controller:
//
//   T* shiftedTarget(bool adaptive)        where the filter writes F shifted one place
//                                           towards the past (D's first L−1 entries), or
//                                           nullptr when the cycle needs no D
//   DeformedOf<N> adapt(i, F, q̈ᴰᵉˢ, q̈ᴼᵇˢ)   an adaptive cycle
//   void follow(i, F, q̈ᴰᵉˢ)                 a non-adaptive cycle (q̈ᴰᵉᶠ = q̈ᴰᵉˢ): keeps what
//                                           an adaptive cycle continues from (docs/method.md §9.3)
//   void setParameters(const ControllerParams&, lane)   an event changed R, λa, K, B or A
//   void enter(lane, const ControllerParams&, δt)        a run enters a lane (the lockstep sweep)
//   static constexpr bool kRotation                     whether it keeps the buffers D and X
//   static constexpr DeformationInfo kInfo              its name, label, help and parameter rows
//                                                       (core/deformation_kind.h)

#include "core/numbers.h"
#include "core/stop_cause.h"

namespace fpi {

template <class N>
struct DeformedOf {
  typename N::T qddDeformed;   // q̈ᴰᵉᶠ_i
  typename N::T phi;           // the diagnostic recorded as φ_i: the rotation's angle (0 for RFPT)
  typename N::Mask failed;     // the rotation does not exist (StopCause::BufferNorm)
};

}  // namespace fpi
