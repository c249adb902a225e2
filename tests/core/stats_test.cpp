#include "platoon/core/stats.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <random>
#include <vector>

using namespace platoon;

TEST(Median, IsTheUpperMedian) {
  EXPECT_EQ(median({}), 0.0);
  EXPECT_EQ(median({3.0}), 3.0);
  EXPECT_EQ(median({4.0, 1.0, 3.0, 2.0}), 3.0);
  EXPECT_EQ(median({5.0, 1.0, 3.0}), 3.0);
}

TEST(Magnitudes, GiveTheMedianAndMaximumOfAllTheyWereGivenZerosIncluded) {
  // Fewer zeros than half, as many, more, and only zeros; odd and even totals, in shuffled order:
  // the same as median() of all the values.
  std::mt19937_64 rng(3);
  std::uniform_real_distribution<double> magnitude(1e-9, 1.0);
  for (const int zeros : {0, 1, 4, 5, 6, 10}) {
    for (const int nonzero : {0, 1, 4, 5, 6}) {
      std::vector<double> all(static_cast<std::size_t>(zeros), 0.0);
      for (int k = 0; k < nonzero; ++k) all.push_back(magnitude(rng));
      std::shuffle(all.begin(), all.end(), rng);
      Magnitudes m;
      for (const double x : all) m.add(x);
      const double max = all.empty() ? 0.0 : *std::max_element(all.begin(), all.end());
      EXPECT_EQ(m.median(), median(all)) << zeros << " zeros, " << nonzero << " others";
      EXPECT_EQ(m.max(), max) << zeros << " zeros, " << nonzero << " others";
    }
  }
}

TEST(Magnitudes, KeepTheirMedianWhenAskedAgainAndAfterMoreValues) {
  // median() reorders what is stored: asking again, or adding after it, still gives all values' median.
  Magnitudes m;
  std::vector<double> all{0.5, 0.0, 0.25, 1.0, 0.0, 0.75};
  for (const double x : all) m.add(x);
  EXPECT_EQ(m.median(), 0.5);
  EXPECT_EQ(m.median(), 0.5);
  for (const double x : {2.0, 3.0, 4.0}) {
    m.add(x);
    all.push_back(x);
  }
  EXPECT_EQ(m.median(), median(all));
  EXPECT_EQ(m.median(), 0.75);  // 0 0 0.25 0.5 [0.75] 1 2 3 4
}
