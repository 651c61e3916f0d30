// Dispersion sampling: the statistics of many draws, truncation, and run k's draws depending only on (seed, k, key).
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <map>
#include <set>
#include <vector>

#include "ccsim/campaign/sampling.hpp"

namespace cc = ccsim::campaign;

namespace {

constexpr int kDraws = 20000;

std::vector<double> draws(const cc::Distribution& d, std::uint64_t seed, const std::string& key, double base = 1.0) {
  std::vector<double> v;
  for (int k = 0; k < kDraws; ++k)
    v.push_back(cc::sampleValue(d, cc::streamKey(cc::runKey(seed, static_cast<std::uint64_t>(k)), key), base));
  return v;
}

void moments(const std::vector<double>& v, double& mean, double& sd) {
  mean = 0;
  for (const double x : v) mean += x;
  mean /= static_cast<double>(v.size());
  double ss = 0;
  for (const double x : v) ss += (x - mean) * (x - mean);
  sd = std::sqrt(ss / static_cast<double>(v.size() - 1));
}

}  // namespace

TEST(Sampling, UniformHasTheMeanAndStdOfItsRange) {
  cc::Distribution d;
  d.kind = cc::Distribution::Kind::Uniform;
  d.a = 0.9;
  d.b = 1.1;
  const auto v = draws(d, 42, "conditions.uncertainty.base_mass_factor");
  double mean = 0, sd = 0;
  moments(v, mean, sd);
  const double sd_true = 0.2 / std::sqrt(12.0);
  // The mean within 4 standard errors; the std within 3 % (its standard error is ~0.45 % at n = 20000).
  EXPECT_NEAR(mean, 1.0, 4 * sd_true / std::sqrt(kDraws));
  EXPECT_NEAR(sd, sd_true, 0.03 * sd_true);
  EXPECT_GE(*std::min_element(v.begin(), v.end()), 0.9);
  EXPECT_LT(*std::max_element(v.begin(), v.end()), 1.1);
}

TEST(Sampling, RelativeUniformScalesTheBaseValue) {
  cc::Distribution d;
  d.kind = cc::Distribution::Kind::Uniform;
  d.a = 0.9;
  d.b = 1.1;
  d.relative = true;
  const auto v = draws(d, 1, "system.target.mass_kg", 16.7);
  double mean = 0, sd = 0;
  moments(v, mean, sd);
  EXPECT_NEAR(mean, 16.7, 4 * 16.7 * 0.2 / std::sqrt(12.0) / std::sqrt(kDraws));
  EXPECT_GE(*std::min_element(v.begin(), v.end()), 16.7 * 0.9);
  EXPECT_LE(*std::max_element(v.begin(), v.end()), 16.7 * 1.1);
}

TEST(Sampling, NormalHasItsMeanAndStd) {
  cc::Distribution d;
  d.kind = cc::Distribution::Kind::Normal;
  d.a = 5.0;
  d.b = 0.5;
  const auto v = draws(d, 7, "k");
  double mean = 0, sd = 0;
  moments(v, mean, sd);
  EXPECT_NEAR(mean, 5.0, 4 * 0.5 / std::sqrt(kDraws));
  EXPECT_NEAR(sd, 0.5, 0.03 * 0.5);
  // About 68.3 % within one sigma (binomial standard error 0.33 %).
  const auto inside = std::count_if(v.begin(), v.end(), [](double x) { return std::fabs(x - 5.0) < 0.5; });
  EXPECT_NEAR(static_cast<double>(inside) / kDraws, 0.6827, 0.015);
}

TEST(Sampling, TruncatedNormalStaysInsideAndHasTheTruncatedMean) {
  cc::Distribution d;
  d.kind = cc::Distribution::Kind::Normal;
  d.a = 0.0;
  d.b = 1.0;
  d.truncated = true;
  d.lo = 0.0;  // one-sided: the half-normal, mean sqrt(2/pi), std sqrt(1 - 2/pi)
  d.hi = 10.0;
  const auto v = draws(d, 9, "k");
  EXPECT_GE(*std::min_element(v.begin(), v.end()), 0.0);
  EXPECT_LE(*std::max_element(v.begin(), v.end()), 10.0);
  double mean = 0, sd = 0;
  moments(v, mean, sd);
  EXPECT_NEAR(mean, std::sqrt(2 / M_PI), 4 * std::sqrt(1 - 2 / M_PI) / std::sqrt(kDraws));
  EXPECT_NEAR(sd, std::sqrt(1 - 2 / M_PI), 0.03 * std::sqrt(1 - 2 / M_PI));
  EXPECT_NEAR(cc::normalMass(0, 1, 0, 10), 0.5, 1e-12);
  EXPECT_NEAR(cc::normalMass(0, 1, -1, 1), 0.682689492137, 1e-9);
}

TEST(Sampling, ChoiceDrawsEachValueEqually) {
  cc::Distribution d;
  d.kind = cc::Distribution::Kind::Choice;
  d.choices = {"1", "2", "5"};
  std::map<std::string, int> count;
  for (int k = 0; k < kDraws; ++k) ++count[cc::sample(d, cc::streamKey(cc::runKey(3, k), "x"), 0)];
  ASSERT_EQ(count.size(), 3u);
  for (const auto& [v, n] : count) EXPECT_NEAR(static_cast<double>(n) / kDraws, 1.0 / 3, 0.015) << v;
}

TEST(Sampling, RunSeedsAreIntegersInTheSeedRangeAndDistinct) {
  cc::Distribution d;
  d.kind = cc::Distribution::Kind::RunSeed;
  std::set<std::string> seen;
  for (int k = 0; k < 1000; ++k) {
    const std::string s = cc::sample(d, cc::streamKey(cc::runKey(11, k), "simulation.seed"), 0);
    EXPECT_EQ(s.find_first_not_of("0123456789"), std::string::npos);
    EXPECT_LT(std::stod(s), 9.0e15);
    seen.insert(s);
  }
  EXPECT_EQ(seen.size(), 1000u);
}

TEST(Sampling, RunKIsAFunctionOfSeedIndexAndKeyOnly) {
  cc::Distribution d;
  d.kind = cc::Distribution::Kind::Normal;
  d.a = 1;
  d.b = 0.1;
  d.truncated = true;
  d.lo = 0.95;
  d.hi = 1.05;
  // Forward, backward and shuffled orders give the same draw for each k.
  std::vector<std::string> forward, backward(100);
  for (int k = 0; k < 100; ++k) forward.push_back(cc::sample(d, cc::streamKey(cc::runKey(5, k), "a.b"), 1));
  for (int k = 99; k >= 0; --k) backward[static_cast<std::size_t>(k)] = cc::sample(d, cc::streamKey(cc::runKey(5, k), "a.b"), 1);
  EXPECT_EQ(forward, backward);
  for (int k : {57, 3, 99, 0}) EXPECT_EQ(cc::sample(d, cc::streamKey(cc::runKey(5, k), "a.b"), 1), forward[static_cast<std::size_t>(k)]);
  // Another campaign seed, another key, another run: other draws.
  EXPECT_NE(cc::sample(d, cc::streamKey(cc::runKey(6, 3), "a.b"), 1), forward[3]);
  EXPECT_NE(cc::sample(d, cc::streamKey(cc::runKey(5, 3), "a.c"), 1), forward[3]);
  EXPECT_NE(forward[3], forward[4]);
  // The known SplitMix64 sequence from state 0 (Vigna's reference: first output 0xe220a8397b1dcdaf).
  EXPECT_EQ(cc::splitmix64(0), 0xe220a8397b1dcdafULL);
}
