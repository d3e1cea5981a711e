// The paper's Figure 8 and Figure 9b claims, checked over many seeds (not one lucky seed).
#include <gtest/gtest.h>

#include <map>
#include <regex>
#include <sstream>

#include "stages/primary/experiments.h"
#include "stages/primary/periodicity.h"
#include "test_scenes.h"

namespace sp {
namespace {

TEST(Figure8, PlainWithSevenKeyFramesAndBiasedArePeriodicPlainWithTwoIsNot) {
  RealFileSystem fs;
  Fig8Options options;
  options.outDir = sp::testing::makeTempDir();
  options.seeds = 20;
  std::string report;
  ASSERT_TRUE(runFig8Experiment(fs, sp::testing::shippedScene("bridge"), options, report).isOk());
  std::istringstream csv(sp::testing::readAll(options.outDir + "/bridge/fig8/joint5.csv"));
  std::string line;
  std::getline(csv, line);
  EXPECT_EQ(line, "experiment,seed,x,joint5");
  std::map<std::pair<std::string, int>, JointTrack> tracks;  // one per experiment and seed, in row order
  while (std::getline(csv, line)) {
    std::istringstream row(line);
    std::string name, seed, x, value;
    std::getline(row, name, ',');
    std::getline(row, seed, ',');
    std::getline(row, x, ',');
    std::getline(row, value, ',');
    JointTrack& t = tracks[{name, std::stoi(seed)}];
    t.s.push_back(std::stod(x));  // abscissa: pelvis x, made monotone below
    t.value.push_back(std::stod(value));
  }
  std::map<std::string, int> periodic, runs, acfPeriodic;
  for (auto& [key, t] : tracks) {
    EXPECT_GE(t.value.size(), 200u) << key.first << " " << key.second;
    // Issue 13's measure: over the path index (the csv's rows), before any resampling.
    acfPeriodic[key.first] += autocorrelationPeak(t.value).periodic() ? 1 : 0;
    for (size_t i = 1; i < t.s.size(); ++i) t.s[i] = std::max(t.s[i], t.s[i - 1]);
    for (double& s : t.s) s -= t.s.front();
    ++runs[key.first];
    periodic[key.first] += measurePeriodicity(t).periodic() ? 1 : 0;
  }
  EXPECT_EQ(runs["plain-2"], 20);
  EXPECT_EQ(runs["plain-7"], 20);
  EXPECT_EQ(runs["biased-2"], 20);
  EXPECT_GE(periodic["plain-7"], 18) << report;
  EXPECT_GE(periodic["biased-2"], 18) << report;
  EXPECT_LE(periodic["plain-2"], 2) << report;
  // Issue 13: the biased paths keep their swing phase where the two trees meet.
  EXPECT_GE(acfPeriodic["plain-7"], 16) << report;
  EXPECT_GE(acfPeriodic["biased-2"], 16) << report;
  EXPECT_LE(acfPeriodic["plain-2"], 6) << report;
}

TEST(Figure9b, TheSwingYieldsInsideTheBoiler) {
  RealFileSystem fs;
  YieldOptions options;
  options.seeds = 8;
  std::string report;
  ASSERT_TRUE(runYieldExperiment(fs, sp::testing::shippedScene("boiler"), options, report).isOk());
  std::smatch m;
  ASSERT_TRUE(std::regex_search(report, m, std::regex("inside ([0-9.]+) deg, outside ([0-9.]+) deg"))) << report;
  EXPECT_LT(std::stod(m[1]), 0.6 * std::stod(m[2])) << report;
  ASSERT_TRUE(std::regex_search(report, m, std::regex("smaller inside in ([0-9]+) of ([0-9]+) seeds"))) << report;
  EXPECT_EQ(m[1], m[2]);
  EXPECT_GE(std::stoi(m[2]), 6);
}

}  // namespace
}  // namespace sp
