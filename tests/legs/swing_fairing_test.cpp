// The swing fairing (issue 13): the least-squares fill of a lifted leg's frames between its
// planted ones, held where a faired pose would touch an obstacle.
#include "stages/legs/swing_fairing.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

namespace sp {
namespace {

double largestSecondDifference(const std::vector<double>& v) {
  double largest = 0;
  for (size_t k = 1; k + 1 < v.size(); ++k) largest = std::max(largest, std::fabs(v[k - 1] - 2 * v[k] + v[k + 1]));
  return largest;
}

// A thigh over 25 fps frames as the contact model leaves it on a walk: planted, it turns back
// at 0.08 rad a frame as the hip passes over the foot; lifted (frames 6-13), it swings forwards
// at once, so its rate turns within a frame at lift-off and at landing.
struct Kinked {
  std::vector<double> thigh;
  std::vector<char> planted;
};
Kinked kinkedThigh() {
  Kinked k;
  for (int i = 0; i < 6; ++i) k.thigh.push_back(0.8 - 0.08 * i), k.planted.push_back(1);  // stance
  const double from = k.thigh.back(), to = 0.8;
  for (int i = 1; i <= 8; ++i) k.thigh.push_back(from + (to - from) * i / 9.0), k.planted.push_back(0);  // swing
  for (int i = 0; i < 6; ++i) k.thigh.push_back(0.8 - 0.08 * i), k.planted.push_back(1);  // the next stance
  return k;
}

TEST(SwingFairing, TheFillSpreadsTheTurnOfAKinkedSwingAndKeepsTheFixedFrames) {
  const Kinked k = kinkedThigh();
  ASSERT_GT(largestSecondDifference(k.thigh), 0.12);  // 0.13 rad/frame^2 at lift-off and landing
  const std::vector<double> pull(k.thigh.size(), 3000 * std::pow(0.04, 4));
  const std::vector<double> faired = leastAccelerationFill(k.thigh, k.planted, pull);
  for (size_t i = 0; i < k.thigh.size(); ++i)
    if (k.planted[i]) {
      EXPECT_EQ(faired[i], k.thigh[i]) << i;  // planted frames exactly as they were
    }
  EXPECT_LT(largestSecondDifference(faired), 0.08);
}

TEST(SwingFairing, ASequenceWithoutAccelerationIsLeftAsItIs) {
  std::vector<double> line;
  std::vector<char> fixed;
  for (int i = 0; i < 12; ++i) line.push_back(0.3 - 0.05 * i), fixed.push_back(i < 2 || i >= 10);
  const std::vector<double> faired = leastAccelerationFill(line, fixed, std::vector<double>(line.size(), 0.01));
  for (size_t i = 0; i < line.size(); ++i) EXPECT_NEAR(faired[i], line[i], 1e-12) << i;
}

// The kinked thigh as a one-leg walk: configuration entry 8 (j7) the thigh, 9 (j8) the shin.
std::vector<TimedConfiguration> kinkedFrames(const Kinked& k) {
  std::vector<TimedConfiguration> frames;
  for (size_t i = 0; i < k.thigh.size(); ++i) {
    Configuration q{};
    q[8] = k.thigh[i];
    q[9] = -1.2;
    frames.push_back({0.04 * static_cast<double>(i), q});
  }
  return frames;
}

std::vector<int> plantedBits(const Kinked& k) {
  std::vector<int> bits;
  for (char p : k.planted) bits.push_back(p ? 1 : 0);
  return bits;
}

TEST(SwingFairing, ASwingIsFairedBetweenItsPlantedFramesAndNeverOntoATouchingPose) {
  const Kinked k = kinkedThigh();
  const std::vector<FairedLeg> legs{{8, 9}};
  auto frames = kinkedFrames(k);
  const long changed = fairSwings(legs, plantedBits(k), {}, SwingFairingSettings{},
                                  [](size_t, size_t, const Configuration&) { return true; }, frames);
  EXPECT_EQ(changed, 8);
  std::vector<double> thigh;
  for (const auto& f : frames) thigh.push_back(f.q[8]);
  EXPECT_LT(largestSecondDifference(thigh), 0.08);
  for (size_t i = 0; i < frames.size(); ++i) {
    if (!k.planted[i]) continue;
    EXPECT_EQ(frames[i].q[8], k.thigh[i]) << i;
  }

  // An obstacle behind the leg: a thigh further back than 0.4 would touch it. No faired frame
  // goes there, though the free fill did (it carries the stance's rate on past lift-off).
  double freeLowest = 1;
  for (size_t i = 6; i < 14; ++i) freeLowest = std::min(freeLowest, thigh[i]);
  ASSERT_LT(freeLowest, 0.4 - 1e-3);
  auto blocked = kinkedFrames(k);
  auto clearOfIt = [](size_t, size_t, const Configuration& q) { return q[8] >= 0.4 - 1e-9; };
  fairSwings(legs, plantedBits(k), {}, SwingFairingSettings{}, clearOfIt, blocked);
  for (size_t i = 0; i < blocked.size(); ++i) EXPECT_TRUE(clearOfIt(0, i, blocked[i].q)) << i;
  std::vector<double> held;
  for (const auto& f : blocked) held.push_back(f.q[8]);
  EXPECT_LT(largestSecondDifference(held), largestSecondDifference(k.thigh));  // still fairer than it was
}

TEST(SwingFairing, KeptFramesAndSwingsWithoutPlantedFramesAroundThemStay) {
  const Kinked k = kinkedThigh();
  const std::vector<FairedLeg> legs{{8, 9}};
  auto always = [](size_t, size_t, const Configuration&) { return true; };
  // A key frame naming the leg's angles in the middle of the swing keeps them.
  auto keyed = kinkedFrames(k);
  std::vector<int> keep(keyed.size(), 0);
  keep[10] = 1;
  fairSwings(legs, plantedBits(k), keep, SwingFairingSettings{}, always, keyed);
  EXPECT_EQ(keyed[10].q[8], k.thigh[10]);
  EXPECT_NE(keyed[7].q[8], k.thigh[7]);
  // A swing that runs into the end of the film (a foot still up at the last frame) is not faired.
  Kinked cut = k;
  cut.thigh.resize(12), cut.planted.resize(12);
  auto open = kinkedFrames(cut);
  EXPECT_EQ(fairSwings(legs, plantedBits(cut), {}, SwingFairingSettings{}, always, open), 0);
  // Nor one longer than `longest` (a free pendulum, a climb).
  SwingFairingSettings shortOnly;
  shortOnly.longest = 0.1;
  auto frames = kinkedFrames(k);
  EXPECT_EQ(fairSwings(legs, plantedBits(k), {}, shortOnly, always, frames), 0);
}

// legs-18: a step that lands on the film's last frame (or lifts right after its first) is faired
// too: past the end the leg is held as at that frame, where the puppet stands after the film.
TEST(SwingFairing, AStepThatLandsOnTheLastFrameIsFairedWithTheLegHeldAfterIt) {
  const Kinked k = kinkedThigh();
  const std::vector<FairedLeg> legs{{8, 9}};
  auto always = [](size_t, size_t, const Configuration&) { return true; };
  Kinked last = k;  // the swing (frames 6-13) lands on frame 14, the last
  last.thigh.resize(15), last.planted.resize(15);
  auto frames = kinkedFrames(last);
  EXPECT_EQ(fairSwings(legs, plantedBits(last), {}, SwingFairingSettings{}, always, frames), 8);
  std::vector<double> thigh;
  for (const auto& f : frames) thigh.push_back(f.q[8]);
  thigh.push_back(thigh.back());  // held after the film
  std::vector<double> before = last.thigh;
  before.push_back(before.back());
  EXPECT_LT(largestSecondDifference(thigh), 0.08);
  EXPECT_GT(largestSecondDifference(before), 0.12);
  for (size_t i = 0; i < last.thigh.size(); ++i)
    if (last.planted[i]) {
      EXPECT_EQ(frames[i].q[8], last.thigh[i]) << i;
    }
  // The same swing lifting right after the first frame (frames 0-5 of the stance dropped but one).
  Kinked first;
  first.thigh.assign(k.thigh.begin() + 5, k.thigh.end());
  first.planted.assign(k.planted.begin() + 5, k.planted.end());
  auto early = kinkedFrames(first);
  EXPECT_EQ(fairSwings(legs, plantedBits(first), {}, SwingFairingSettings{}, always, early), 8);
  // A foot lifted at the first frame is not faired.
  Kinked up = first;
  up.thigh.erase(up.thigh.begin()), up.planted.erase(up.planted.begin());
  auto lifted = kinkedFrames(up);
  EXPECT_EQ(fairSwings(legs, plantedBits(up), {}, SwingFairingSettings{}, always, lifted), 0);
}

// legs-16: a faired frame that would touch is held towards the free pose nearest it, not pulled
// back onto its own angles. The swing folds the knee (up to 0.6 rad at mid-swing) to carry the
// foot over the ground, which it clears while the thigh is forward enough or the knee folded
// enough; the fair fill flattens the fold and would dig the toe in. Held towards their own
// angles (clearBisections 0, legs-15) the touching frames take back their whole fold and kinks
// with it (0.114 rad/frame^2); held just clear, 0.100.
TEST(SwingFairing, ATouchingFrameIsHeldJustClearInsteadOfOnItsOwnAngles) {
  Kinked k = kinkedThigh();
  std::vector<double> shin(k.thigh.size(), -1.2);
  for (size_t i = 6; i < 14; ++i) {
    const double u = static_cast<double>(i - 5) / 9.0;
    shin[i] = -1.2 - 0.6 * 16 * std::pow(u * (1 - u), 2);
  }
  const std::vector<FairedLeg> legs{{8, 9}};
  auto clears = [](size_t, size_t, const Configuration& q) { return (q[8] - 0.45) + 0.5 * (-1.2 - q[9]) >= -1e-9; };
  auto faired = [&](const SwingFairingSettings& settings) {
    auto frames = kinkedFrames(k);
    for (size_t i = 0; i < frames.size(); ++i) frames[i].q[9] = shin[i];
    for (size_t i = 6; i < 14; ++i) EXPECT_TRUE(clears(0, i, frames[i].q)) << i;  // its own swing clears
    fairSwings(legs, plantedBits(k), {}, settings, clears, frames);
    std::vector<double> thigh, knee;
    for (size_t i = 0; i < frames.size(); ++i) {
      if (k.planted[i]) {
        EXPECT_EQ(frames[i].q[8], k.thigh[i]) << i;
      } else {
        EXPECT_TRUE(clears(0, i, frames[i].q)) << i;
      }
      thigh.push_back(frames[i].q[8]), knee.push_back(frames[i].q[9]);
    }
    return std::max(largestSecondDifference(thigh), largestSecondDifference(knee));
  };
  SwingFairingSettings ownAngles;
  ownAngles.clearBisections = 0;
  const double before = faired(ownAngles), now = faired(SwingFairingSettings{});
  EXPECT_GT(before, 0.11);
  EXPECT_LT(now, 0.9 * before) << before << " -> " << now;
}

// legs-16: the planted frame at each end of a swing is faired with it and put back on its hold by
// `release`; a pose that cannot be put back (release false) or would touch keeps the stance's.
TEST(SwingFairing, TheSwingsEndFramesLetGoSoftlyWhereTheirHoldAllowsIt) {
  const Kinked k = kinkedThigh();
  const std::vector<FairedLeg> legs{{8, 9}};
  auto always = [](size_t, size_t, const Configuration&) { return true; };
  auto thighOf = [](const std::vector<TimedConfiguration>& frames) {
    std::vector<double> thigh;
    for (const auto& f : frames) thigh.push_back(f.q[8]);
    return thigh;
  };
  auto held = kinkedFrames(k);
  fairSwings(legs, plantedBits(k), {}, SwingFairingSettings{}, always, held);  // no release: ends as they were
  EXPECT_EQ(held[5].q[8], k.thigh[5]);
  EXPECT_EQ(held[14].q[8], k.thigh[14]);
  // A hold that takes any pose (the shin moved to keep the foot in place: here, the shin's
  // angle set to a marker): both ends are faired, the rest of the stance is as it was.
  auto soft = kinkedFrames(k);
  auto anyPose = [](size_t, size_t, Configuration& q) {
    q[9] = -1.1;
    return true;
  };
  fairSwings(legs, plantedBits(k), {}, SwingFairingSettings{}, always, soft, anyPose);
  EXPECT_NE(soft[5].q[8], k.thigh[5]);
  EXPECT_NE(soft[14].q[8], k.thigh[14]);
  EXPECT_EQ(soft[5].q[9], -1.1);
  EXPECT_EQ(soft[14].q[9], -1.1);
  for (size_t i : {0u, 1u, 2u, 3u, 4u, 15u, 16u, 17u, 18u, 19u}) EXPECT_EQ(soft[i].q[8], k.thigh[i]) << i;
  EXPECT_LT(largestSecondDifference(thighOf(soft)), largestSecondDifference(thighOf(held)));
  // No hold for the faired pose, or one that would touch: the ends keep the stance's angles.
  auto none = kinkedFrames(k);
  fairSwings(legs, plantedBits(k), {}, SwingFairingSettings{}, always, none,
             [](size_t, size_t, Configuration&) { return false; });
  EXPECT_EQ(none[5].q[8], k.thigh[5]);
  auto touching = kinkedFrames(k);
  fairSwings(legs, plantedBits(k), {}, SwingFairingSettings{},
             [&](size_t, size_t i, const Configuration& q) { return !(i == 5 && q[9] == -1.1); }, touching, anyPose);
  EXPECT_EQ(touching[5].q[8], k.thigh[5]);
  EXPECT_NE(touching[14].q[8], k.thigh[14]);
}

}  // namespace
}  // namespace sp
