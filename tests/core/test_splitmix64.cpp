#include <gtest/gtest.h>

#include <sstream>
#include <string>

#include "core/splitmix64.h"
#include "test_support.h"

namespace fpi {

// The reference draws were computed independently from docs/method.md §4.
TEST(SplitMix64, MatchesReferenceDrawsForSeed1) {
  std::istringstream in(test::readFile(test::dataPath("splitmix64-seed1.txt")));
  std::string line;
  SplitMix64 rngInt(1), rngUniform(1);
  int checked = 0;
  while (std::getline(in, line)) {
    if (line.empty() || line[0] == '#') continue;
    std::istringstream ls(line);
    unsigned long long expectedInt = 0;
    std::string expectedUniform;
    ls >> expectedInt >> expectedUniform;
    EXPECT_EQ(rngInt.next(), expectedInt) << "draw " << checked;
    EXPECT_EQ(rngUniform.uniform(), std::stod(expectedUniform)) << "draw " << checked;
    ++checked;
  }
  EXPECT_EQ(checked, 8);
}

TEST(SplitMix64, UniformStaysInUnitInterval) {
  SplitMix64 rng(0xFFFFFFFFFFFFFFFFULL);
  for (int i = 0; i < 100000; ++i) {
    const double r = rng.uniform();
    ASSERT_GE(r, 0.0);
    ASSERT_LT(r, 1.0);
  }
}

}  // namespace fpi
