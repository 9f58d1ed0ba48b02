#pragma once
// Core's messages as the command line prints them, in the language of the command line.
// Core speaks English (it knows no Qt); its refusals that reach the command line are
// composed from a few fixed forms ("the range %1 is empty", "--sweep %1: %2"), listed once
// in core_messages.cpp, which both recognise a message and translate it. A message of no
// listed form is printed as core wrote it.

#include <string>

#include <QString>

namespace fpi::app {

// `english` (a ScenarioError's what(), a merge's refusal, …) in the current language.
QString coreMessage(const std::string& english);

}  // namespace fpi::app
