#pragma once
// The recorded channels of a run, column by column, for plots and exports.

#include <array>
#include <cstddef>
#include <vector>

#include "core/channels.h"
#include "core/simulation.h"

namespace fpi {

class Recording {
 public:
  void reserve(std::size_t rows) {
    for (auto& c : columns_) c.reserve(rows);
  }
  void append(const Sample& row) {
    for (std::size_t c = 0; c < kChannelCount; ++c) columns_[c].push_back(row.data()[c]);
  }
  void clear() {
    for (auto& c : columns_) c.clear();
  }
  std::size_t size() const { return columns_[0].size(); }
  // Keeps the rows i with keep[i] != 0, in order, without reallocating.
  void compact(const std::vector<char>& keep) {
    for (auto& column : columns_) {
      std::size_t out = 0;
      for (std::size_t r = 0; r < column.size(); ++r)
        if (keep[r]) column[out++] = column[r];
      column.resize(out);
    }
  }
  bool empty() const { return size() == 0; }
  const std::vector<double>& operator[](Channel c) const { return columns_[static_cast<std::size_t>(c)]; }
  Sample row(std::size_t i) const {
    Sample s;
    for (std::size_t c = 0; c < kChannelCount; ++c) s.data()[c] = columns_[c][i];
    return s;
  }

 private:
  std::array<std::vector<double>, kChannelCount> columns_;
};

// A finished (or stopped) run as the figures and exports see it.
struct RunRecord {
  Scenario scenario;
  Recording recording;
  RunOutcome outcome;
};

}  // namespace fpi
