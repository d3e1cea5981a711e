// forEachInParallel: every unit runs, at most `jobs` at a time, and the error reported is the
// lowest failing index's whatever the threads' timing; SharedProgress counts steps from threads.
#include <gtest/gtest.h>

#include <atomic>
#include <chrono>
#include <thread>
#include <vector>

#include "pipeline/parallel.h"

namespace sp {
namespace {

TEST(ForEachInParallel, RunsEveryUnitOnceAtMostJobsAtATime) {
  std::vector<std::atomic<int>> runs(40);
  std::atomic<int> running{0}, most{0};
  Status s = forEachInParallel(runs.size(), 3, [&](size_t i) {
    const int now = ++running;
    for (int m = most.load(); now > m && !most.compare_exchange_weak(m, now);) {
    }
    std::this_thread::sleep_for(std::chrono::milliseconds(2));
    ++runs[i];
    --running;
    return Status::ok();
  });
  EXPECT_TRUE(s.isOk());
  for (auto& r : runs) EXPECT_EQ(r.load(), 1);
  EXPECT_LE(most.load(), 3);
  EXPECT_GE(most.load(), 2);  // they did overlap
}

TEST(ForEachInParallel, TheLowestFailingIndexIsReportedAndTheOthersStillRun) {
  std::atomic<int> ran{0};
  Status s = forEachInParallel(10, 4, [&](size_t i) {
    ++ran;
    // The later failure finishes first.
    if (i == 7) return Status::failed("seven");
    if (i == 2) {
      std::this_thread::sleep_for(std::chrono::milliseconds(30));
      return Status::failed("two");
    }
    return Status::ok();
  });
  EXPECT_EQ(s.message(), "two");
  EXPECT_EQ(ran.load(), 10);
}

TEST(ForEachInParallel, OneJobRunsInOrderOnThisThread) {
  std::vector<size_t> order;
  const auto self = std::this_thread::get_id();
  bool same = true;
  EXPECT_TRUE(forEachInParallel(5, 1, [&](size_t i) {
                order.push_back(i);
                same = same && std::this_thread::get_id() == self;
                return Status::ok();
              }).isOk());
  EXPECT_EQ(order, (std::vector<size_t>{0, 1, 2, 3, 4}));
  EXPECT_TRUE(same);
}

// Counts what it is told.
class CountingProgress : public Progress {
 public:
  void start(const std::string& l, long t) override { label = l, total = t; }
  void update(long d) override { last = std::max(last, d), updates++; }
  void finish() override { finished = true; }
  std::string label;
  long total = 0, last = 0, updates = 0;
  bool finished = false;
};

TEST(SharedProgress, CountsStepsFromSeveralThreads) {
  CountingProgress progress;
  {
    SharedProgress shared(progress, "legs", 8);
    EXPECT_TRUE(forEachInParallel(8, 4, [&](size_t) {
                  shared.step();
                  return Status::ok();
                }).isOk());
  }
  EXPECT_EQ(progress.label, "legs");
  EXPECT_EQ(progress.total, 8);
  EXPECT_EQ(progress.last, 8);
  EXPECT_EQ(progress.updates, 8);
  EXPECT_TRUE(progress.finished);
}

}  // namespace
}  // namespace sp
