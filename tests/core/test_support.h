#pragma once
#include <string>
#include <vector>

#include "core/channels.h"
#include "core/metrics.h"
#include "core/scenario.h"

namespace fpi::test {

std::string dataPath(const std::string& name);
std::string readFile(const std::string& path);

struct Run {
  std::vector<Sample> rows;
  Metrics metrics;
};
Run runAll(const Scenario& s);

// A reference trajectory.csv: its header and rows.
struct Csv {
  std::vector<std::string> header;
  std::vector<std::vector<double>> rows;
};
Csv readCsv(const std::string& path);

}  // namespace fpi::test
