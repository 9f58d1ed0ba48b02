#pragma once
// The three list keys of a scenario (docs/method.md §9.3): disturbance, events and
// nominal.terms. Each reads its JSON array from the scenario file (or --set), writes it, and
// checks a scenario's entries (validate); the key table's list rows point here
// (KeyRow::list), and the file's reader, its writer and validate walk the table.

#include <string>

#include <nlohmann/json_fwd.hpp>

#include "core/scenario.h"

namespace fpi {

struct ListCodec {
  // Reads the array `value` of the list key `key` into `s` (its kinds already read); throws
  // ScenarioError naming the entry.
  void (*read)(Scenario& s, const nlohmann::ordered_json& value, const std::string& key);
  nlohmann::ordered_json (*write)(const Scenario& s);
  // Checks the entries of `s` (a scenario made in code as well as one read).
  void (*check)(const Scenario& s);
};

extern const ListCodec kDisturbanceList;
extern const ListCodec kEventsList;
extern const ListCodec kNominalTermsList;

}  // namespace fpi
