// libFuzzer target: the scenario parser, --set overrides and --sweep specifications.
// Input layout: the first byte chooses what to parse; the rest is the text.
//   0: a scenario file; 1: "KEY=VALUE" lines as --set overrides over the defaults;
//   2: a --sweep specification (planned over a short scenario when it parses);
//   3: a scenario file that, when it parses, runs for at most 200 cycles.
// Anything may be refused (ScenarioError), nothing may crash, hang or leak.
#include <cstddef>
#include <cstdint>
#include <sstream>
#include <string>
#include <vector>

#include "core/scenario.h"
#include "core/simulation.h"
#include "core/sweep.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  if (size == 0) return 0;
  const std::string text(reinterpret_cast<const char*>(data + 1), size - 1);
  try {
    switch (data[0] % 4) {
      case 0: {
        const fpi::Scenario s = fpi::scenarioFromJson(text);
        // What loads must save and load back to the same scenario.
        if (!(fpi::scenarioFromJson(fpi::scenarioToJson(s)) == s)) __builtin_trap();
        break;
      }
      case 1: {
        std::vector<fpi::Override> overrides;
        std::istringstream lines(text);
        for (std::string line; std::getline(lines, line) && overrides.size() < 16;)
          overrides.push_back(fpi::parseOverride(line));
        fpi::applyOverrides(fpi::Scenario{}, overrides);
        break;
      }
      case 2: {
        const fpi::SweepAxis axis = fpi::parseSweepAxis(text);
        if (axis.values.empty()) __builtin_trap();
        if (axis.values.size() <= 64) {
          fpi::Scenario s;
          s.duration_s = 0.01;
          fpi::planSweep(s, {axis});
        }
        break;
      }
      case 3: {  // the engine with whatever parameters the parser lets through
        fpi::Scenario s = fpi::scenarioFromJson(text);
        if (s.cycleCount() > 200) s.duration_s = 200 * s.cycleTime_s;
        // Bounded work: at most 10⁵ fine steps and delay lines of at most 10⁵ entries.
        if (static_cast<double>(s.plant.substeps) * static_cast<double>(s.cycleCount()) > 1e5 ||
            s.plant.tau_s / (s.cycleTime_s / s.plant.substeps) > 1e5 || s.model.tau_s / s.cycleTime_s > 1e5)
          break;
        fpi::validate(s);
        fpi::Simulation sim(s);
        fpi::Sample rows[64];
        while (sim.run(rows) == 64) {
        }
        if (sim.running() || sim.cyclesDone() > s.cycleCount()) __builtin_trap();
        break;
      }
    }
  } catch (const fpi::ScenarioError&) {
  }
  return 0;
}
