#include "test_support.h"

#include <fstream>
#include <sstream>
#include <stdexcept>

#include "core/simulation.h"

namespace fpi::test {

std::string dataPath(const std::string& name) { return std::string(FPI_TEST_DATA_DIR) + "/" + name; }

std::string readFile(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw std::runtime_error("cannot open " + path);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

Run runAll(const Scenario& s) {
  Run run;
  Simulation sim(s);
  MetricsAccumulator acc(s.metricsFrom_s, s.cycleTime_s);
  Sample row;
  while (sim.step(row)) {
    run.rows.push_back(row);
    acc.add(row);
  }
  run.metrics = acc.finish(sim.outcome());
  return run;
}

Csv readCsv(const std::string& path) {
  Csv csv;
  std::istringstream in(readFile(path));
  std::string line;
  std::getline(in, line);
  std::stringstream hs(line);
  for (std::string cell; std::getline(hs, cell, ',');) csv.header.push_back(cell);
  while (std::getline(in, line)) {
    if (line.empty()) continue;
    std::vector<double> row;
    std::stringstream ls(line);
    for (std::string cell; std::getline(ls, cell, ',');) row.push_back(std::stod(cell));
    csv.rows.push_back(std::move(row));
  }
  return csv;
}

}  // namespace fpi::test
