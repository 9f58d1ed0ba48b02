#pragma once
// What a plant kind declares (docs/method.md §9.1): its name, the restoring force g(q, q̇) of
//     m·q̈(t) = −g(q(t−τ), q̇(t−τ)) + u(t) + d(t)
// and its parameter rows. One kind is one header in core/plants/, listed once in
// core/plant_kinds.h; the table of scenario keys, the JSON reader and writer, the checks
// of events and the window's panel all read these rows.
//
// A kind is a struct with
//   static constexpr PlantKindInfo kInfo;                 name, rows
//   template <class N = ScalarNumbers, class T = typename N::T>
//   static T g(const T* v, T q, T qDot);                  the kind's values v by slot
// and, only where the order of the arithmetic is part of a contract (van der Pol, §1–§8),
//   static T negativeG(const T* v, T q, T qDot);                  −g as (P) writes it
//   static T modelForce(const T* v, T m, T qdd, T q, T qDot);     m·q̈ + g
// (templates of the same form). T is a number of the cycle (core/numbers.h): a double for
// one run, a pack of lanes for the lockstep sweep; the library's functions of q are N's
// (N::sin), which call the library per lane.

#include <array>
#include <span>

#include "core/rules.h"

namespace fpi {

struct ScalarNumbers;  // core/numbers.h

// Where a parameter lives in PhysicalParams: m and τ are common to every kind, the rest
// are the kind's own values in slots 0, 1, …
inline constexpr int kMassSlot = -1;
inline constexpr int kDelaySlot = -2;
inline constexpr int kMaxKindValues = 6;

struct PlantParameter {
  const char* name;       // the key below plant. and model. ("k3")
  int slot;               // index into PhysicalParams::values, or kMassSlot / kDelaySlot
  double exactDefault;    // in plant.
  double modelDefault;    // in model. (the approximate model's, hatted)
  Rule rule;
  const char* unit;
  const char* symbol;     // as the paper writes it ("k₃")
  const char* label;      // the window's label ("Cubic stiffness k₃")
  const char* help;       // one or two sentences for tooltips and the glossary
};

struct PlantKindInfo {
  const char* name;     // "duffing"
  const char* title;    // "Duffing oscillator"
  const char* formula;  // "g(q, q̇) = k·q + k₃·q³ + b·q̇"
  std::span<const PlantParameter> parameters;  // in the order of the JSON file and the panel
  const char* positionUnit = "m";  // the unit of q ("rad" for an angle)
  const char* forceUnit = "N";     // the unit of u and d ("N·m" for a torque)
};

// The two rows every kind has, with the defaults of docs/method.md §9.1.
inline constexpr PlantParameter kMassParameter{
    "m", kMassSlot, 1.5, 1.0, Rule::Positive, "kg", "m", "Inertia m",
    "Divides the sum of the forces: m·q̈ = −g + u + d. A larger m responds more slowly to u; the adaptive "
    "iteration contracts only while the model's m̂ is not far above it."};
inline constexpr PlantParameter kDelayParameter{
    "tau_s", kDelaySlot, 6e-3, 10e-3, Rule::NonNegative, "s", "τ", "Delay τ",
    "The restoring force acts on the state of τ seconds ago. A longer delay makes the system harder to control."};

}  // namespace fpi
