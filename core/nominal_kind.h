#pragma once
// What a nominal kind declares (docs/method.md §2, §9.4): its name, what it draws, its
// parameter rows and the motion qᴺ(t) with its exact derivatives. One kind is one header in
// core/nominals/, listed once in core/nominal_kinds.h; the table of scenario keys, the JSON
// reader and writer, the help and the window's panel read these rows.
//
// A kind is a struct with
//   static constexpr NominalKindInfo kInfo;                         name, description, rows
//   static NominalPoint at(const NominalParams& n, double t);      the point at time t
// and, where the kind is a sum of sines that the run may tabulate (core/nominal.h),
//   static void sines(const NominalParams& n, std::vector<NominalSine>& out);
//   static void fill(const NominalParams& n, std::span<const NominalSteps> steps, double a_s,
//                    NominalBlock& block);    the points at a_s + j·δt, j < kNominalBlock
// Without the last two the run calls at() for every cycle.

#include <array>
#include <cstdint>
#include <span>

#include "core/rules.h"

namespace fpi {

struct NominalParams;  // core/scenario.h

inline constexpr int kMaxNominalValues = 4;

struct NominalPoint {
  double q, qDot, qDdot;
};

struct NominalParameter {
  const char* name;     // the key below nominal. ("amplitude")
  int slot;             // index into NominalParams::values
  double defaultValue;
  Rule rule;
  const char* unit;
  const char* symbol;   // "A"
  const char* label;    // the window's label ("Amplitude A")
  const char* help;     // one or two sentences for tooltips and the glossary
};

struct NominalKindInfo {
  const char* name;         // "smooth-step"
  const char* description;  // "c + A·sin(ωt)", as the help of nominal.kind lists the kinds
  std::span<const NominalParameter> parameters;  // in the order of the JSON file and the panel
  // A kind that is a sum of listed sines takes the list nominal.terms (core/list_keys.h):
  // the list's help text. nullptr: the kind has no terms.
  const char* termsHelp = nullptr;
};

// The run's nominal is made kNominalBlock cycles at a time (core/nominal.h).
inline constexpr int kNominalBlock = 64;
using NominalBlock = std::array<NominalPoint, kNominalBlock>;

// One sine term A·sin(ωt + φ) of a kind that is a sum of sines.
struct NominalSine {
  double amplitude, omega, phase;
};
// A sine with sin and cos of ω·j·δt for j < kNominalBlock, made once per run.
struct NominalSteps : NominalSine {
  std::array<double, kNominalBlock> sinStep, cosStep;
};

}  // namespace fpi
