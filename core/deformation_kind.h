#pragma once
// What a deformation declares outside its cycle (docs/method.md §2 steps 6–7, §9.2): its name,
// its label, what the help says of it, and its parameter rows. One deformation is one header,
// listed once in core/deformation_kinds.h; the table of scenario keys (controller.<name>.*),
// the JSON reader and writer, the help, the window's panel and --compare read these.

#include <array>
#include <span>

#include "core/rules.h"

namespace fpi {

// The scenario keeps each deformation's values by slot (ControllerParams::deformations), the
// chosen one's and the others', so that switching between them keeps what was set.
inline constexpr int kMaxDeformations = 4;
inline constexpr int kMaxDeformationValues = 4;
using DeformationValues = std::array<double, kMaxDeformationValues>;

struct DeformationParameter {
  const char* name;     // the key below controller.<deformation>. ("K")
  int slot;             // index into the deformation's DeformationValues
  double defaultValue;  // a choice: the index of its default choice
  Rule rule;
  const char* unit;
  const char* symbol;   // "K"
  const char* label;    // the window's label ("RFPT K")
  const char* help;     // one or two sentences for tooltips and the glossary
  // A choice among these names (its value is the index); empty: a number, which an event
  // may change during a run. A choice is part of a lockstep pack's shape: its lanes share it.
  std::span<const char* const> choices = {};
};

struct DeformationInfo {
  const char* name;         // "abstract-rotation": controller.deformation, --compare
  const char* label;        // "abstract rotation": legends and tables
  const char* description;  // what the help of controller.deformation says of it
  bool rotation;            // it keeps the buffers D and X (the buffer view shows its rotation)
  std::span<const DeformationParameter> parameters = {};  // in the order of the JSON file and the panel
  const char* groupTitle = nullptr;  // the panel's box of its parameters ("RFPT deformation")
  const char* groupHelp = nullptr;   // that box's tooltip
};

}  // namespace fpi
