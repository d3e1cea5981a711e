// The secondary stage end to end on the shipped scenes and on small test scenes: valid frames and
// inter-frame motions, key frames hit, the swing continuous across key frames, yielding in the
// boiler, determinism and caching.
#include <gtest/gtest.h>

#include <cmath>
#include <map>

#include "motion/configuration_validator.h"
#include "motion/swing_pattern.h"
#include "secondary_test_support.h"
#include "stages/parse/parse_stage.h"

namespace sp {
namespace {

using sp::testing::buildSecondary;
using sp::testing::makeTempDir;
using sp::testing::readAll;
using sp::testing::readTrajectory;
using sp::testing::writeWalkScene;

// A built scene: its model and trajectory.
struct Built {
  Scene scene;
  Trajectory trajectory;
  std::vector<StageOutcome> outcomes;
  std::string outDir;
};

// Builds a scene up to the secondary stage and reads back what it wrote.
Built build(const std::string& sceneFile, const std::string& outDir) {
  Built b;
  b.outDir = outDir;
  Status s = buildSecondary(sceneFile, outDir, b.outcomes);
  EXPECT_TRUE(s.isOk()) << s.message();
  auto scene = sceneFromJson(readAll(outDir + "/scene.json"));
  EXPECT_TRUE(scene.isOk());
  if (scene.isOk()) b.scene = *scene;
  auto t = readTrajectory(outDir);
  EXPECT_TRUE(t.isOk()) << t.status().message();
  if (t.isOk()) b.trajectory = *t;
  return b;
}

// The shipped scenes, built once for the whole suite.
const Built& shipped(const std::string& name) {
  static std::map<std::string, Built> cache;
  static const std::string dir = makeTempDir();
  auto it = cache.find(name);
  if (it == cache.end())
    it = cache.emplace(name, build(sp::testing::sourceDir() + "/scenes/" + name + ".yaml", dir + "/" + name)).first;
  return it->second;
}

Configuration lerp(const Configuration& a, const Configuration& b, double s) {
  Configuration q{};
  for (size_t k = 0; k < q.size(); ++k) q[k] = a[k] + s * (b[k] - a[k]);
  return q;
}

// Every frame valid and within limits, and the motion between frames valid at `substeps` steps.
void expectValidEverywhere(const Built& b, int substeps) {
  const Actor& actor = b.scene.actors[0];
  CollisionWorld world(b.scene, actor.layer, actor.puppet);
  ConfigurationValidator validator(world, b.scene.screen.size);
  const auto& frames = b.trajectory.frames;
  ASSERT_FALSE(frames.empty());
  int bad = 0;
  for (size_t i = 0; i < frames.size() && bad < 5; ++i) {
    for (auto& joint : actor.puppet.joints) {
      double v = frames[i].q[static_cast<size_t>(configIndexOfJoint(joint.id))];
      EXPECT_GE(v, joint.minAngle) << "frame " << i << " joint " << joint.id;
      EXPECT_LE(v, joint.maxAngle) << "frame " << i << " joint " << joint.id;
    }
    for (int k = i == 0 ? substeps : 1; k <= substeps; ++k) {
      Configuration q = lerp(frames[i == 0 ? 0 : i - 1].q, frames[i].q, static_cast<double>(k) / substeps);
      std::string why = validator.explain(q);
      if (!why.empty()) {
        ADD_FAILURE() << b.outDir << ": frame " << i << " step " << k << "/" << substeps << ": " << why;
        ++bad;
        break;
      }
    }
  }
}

// Key frames hit exactly at their times, for every entry they specify.
void expectKeyFramesHit(const Built& b) {
  for (auto& key : b.scene.actors[0].keyframes) {
    const TrajectoryFrame* hit = nullptr;
    for (auto& f : b.trajectory.frames)
      if (f.t == key.time) hit = &f;
    ASSERT_NE(hit, nullptr) << "no frame at t = " << key.time;
    for (size_t d = 0; d < key.q.size(); ++d)
      if (key.q[d]) {
        EXPECT_EQ(hit->q[d], *key.q[d]) << "t = " << key.time << " " << configEntryName(static_cast<int>(d));
      }
  }
}

TEST(SecondaryShipped, EveryFrameAndEveryMotionBetweenFramesIsValid) {
  for (const char* name : {"bridge", "boiler", "terrain"}) {
    SCOPED_TRACE(name);
    const Built& b = shipped(name);
    EXPECT_EQ(b.trajectory.actor, "scholar");
    EXPECT_EQ(b.trajectory.fps, 25);
    expectValidEverywhere(b, 9);
  }
}

TEST(SecondaryShipped, KeyFramesAreHitAndFramesCoverTheScene) {
  for (const char* name : {"bridge", "boiler", "terrain"}) {
    SCOPED_TRACE(name);
    const Built& b = shipped(name);
    expectKeyFramesHit(b);
    const auto& keys = b.scene.actors[0].keyframes;
    const size_t expected = static_cast<size_t>(std::lround((keys.back().time - keys.front().time) * 25)) + 1;
    EXPECT_EQ(b.trajectory.frames.size(), expected);
    for (size_t i = 0; i < b.trajectory.frames.size(); ++i)
      EXPECT_NEAR(b.trajectory.frames[i].t, keys.front().time + i / 25.0, 1e-9);
  }
}

TEST(SecondaryShipped, SmoothingShortensThePathAndLowersThePelvisJerk) {
  for (const char* name : {"bridge", "boiler", "terrain"}) {
    SCOPED_TRACE(name);
    const TrajectoryStats& s = shipped(name).trajectory.stats;
    EXPECT_LE(s.pathLengthAfter, s.pathLengthBefore + 1e-9);
    EXPECT_LT(s.pelvisJerkAfter, s.pelvisJerkBefore);
    EXPECT_GT(s.swingFollowedShare, 0.0);
    EXPECT_LE(s.swingFollowedShare, 1.0);
  }
}

// Amplitude (max - min) of the near shoulder (joint 3) over frames whose pelvis x is in [x0, x1].
double shoulderAmplitude(const Trajectory& t, double x0, double x1) {
  double lo = 1e9, hi = -1e9;
  for (auto& f : t.frames)
    if (f.q[0] >= x0 && f.q[0] <= x1) {
      lo = std::min(lo, f.q[static_cast<size_t>(configIndexOfJoint(3))]);
      hi = std::max(hi, f.q[static_cast<size_t>(configIndexOfJoint(3))]);
    }
  return hi - lo;
}

TEST(SecondaryShipped, TheSwingYieldsInsideTheBoilerAndResumesOutside) {
  const Trajectory& t = shipped("boiler").trajectory;
  // The boiler's inner walls stand at x = 1.09 and 1.41 up to y = 0.76; the scholar starts at 1.25.
  size_t inside = 0, insideYielded = 0, outside = 0, outsideFollowed = 0;
  for (auto& f : t.frames) {
    if (f.q[0] > 1.09 && f.q[0] < 1.41 && f.q[1] < 0.7) {
      ++inside;
      insideYielded += f.followed ? 0 : 1;
    }
    if (f.q[0] > 1.75) {
      ++outside;
      outsideFollowed += f.followed ? 1 : 0;
    }
  }
  ASSERT_GT(inside, 0u);
  ASSERT_GT(outside, 0u);
  EXPECT_GT(insideYielded, 0u) << "the swing never gave way inside the boiler";
  EXPECT_GT(static_cast<double>(outsideFollowed) / outside, 0.95) << "the swing did not resume outside";
  // And the arm is seen to swing less inside than outside.
  EXPECT_LT(shoulderAmplitude(t, 1.09, 1.41), shoulderAmplitude(t, 1.75, 3.2));
  EXPECT_GT(shoulderAmplitude(t, 1.75, 3.2), 0.8);  // outside: near the full 60 degrees
}

const char* kTwoPhases =
    "      - {t: 0, x: 0.4, y: 0.6}\n"
    "      - {t: 3, x: 1.5, y: 0.6}\n"
    "      - {t: 6, x: 2.6, y: 0.62}\n";

TEST(SecondaryTwoPhases, TheSwingRunsOnAcrossTheKeyFrameWithoutAJump) {
  std::string dir = makeTempDir();
  Built b = build(writeWalkScene(dir, "walk", kTwoPhases), dir + "/out");
  expectValidEverywhere(b, 7);
  expectKeyFramesHit(b);
  const auto& frames = b.trajectory.frames;
  ASSERT_EQ(frames.size(), 151u);
  const size_t boundary = 75;  // t = 3
  ASSERT_EQ(frames[boundary].t, 3.0);
  // The swing is the state machine's: each frame the shoulder moves at most its pace times the
  // distance walked, at the boundary as everywhere (a reset would jump back to the start angle).
  SwingPattern pattern = SwingPattern::fromScene(b.scene.pattern);
  for (size_t g = 0; g < pattern.groups().size(); ++g) {
    auto lead = static_cast<size_t>(pattern.groups()[g].dims[0]);
    for (size_t i = 1; i < frames.size(); ++i) {
      double walked = std::hypot(frames[i].q[0] - frames[i - 1].q[0], frames[i].q[1] - frames[i - 1].q[1]);
      EXPECT_LE(std::abs(frames[i].q[lead] - frames[i - 1].q[lead]), pattern.rate(g) * walked + 1e-9)
          << "group " << g << " frame " << i;
    }
  }
  // No joint of a group jumps either, from the very first frame on (the forearms follow the
  // shoulders in proportion; they start from the key frame's rest pose and blend in).
  for (auto& group : pattern.groups())
    for (int d : group.dims)
      for (size_t i = 1; i < frames.size(); ++i)
        EXPECT_LT(std::abs(frames[i].q[static_cast<size_t>(d)] - frames[i - 1].q[static_cast<size_t>(d)]), 0.1)
            << configEntryName(d) << " frame " << i;
  // The swing does not start over at the key frame: the shoulders carry on from where they were.
  auto near = static_cast<size_t>(configIndexOfJoint(3));
  auto far = static_cast<size_t>(configIndexOfJoint(5));
  EXPECT_GT(std::abs(frames[boundary].q[near]), 0.01);
  // Opposition: the two arms swing mirror-wise about the middle of their range.
  for (auto& f : frames) EXPECT_NEAR(f.q[near], -f.q[far], 1e-9);
  // Everything is followed in an open scene, and the state changes only at the limits.
  for (auto& f : frames) EXPECT_TRUE(f.followed);
  EXPECT_EQ(b.trajectory.stats.swingFollowedShare, 1.0);
  int turns = 0;
  for (size_t i = 1; i < frames.size(); ++i) turns += frames[i].swing[0] != frames[i - 1].swing[0] ? 1 : 0;
  EXPECT_GE(turns, 4);  // 2.2 m at 0.7 m per cycle: about six turns
}

TEST(SecondaryTwoPhases, AKeyFrameThatSetsAnArmIsHitAndReachedSmoothly) {
  std::string dir = makeTempDir();
  Built b = build(writeWalkScene(dir, "wave",
                                 "      - {t: 0, x: 0.4, y: 0.6}\n"
                                 "      - {t: 3, x: 1.5, y: 0.6, j3: 20}\n"
                                 "      - {t: 6, x: 2.6, y: 0.6}\n"),
                  dir + "/out");
  expectValidEverywhere(b, 7);
  expectKeyFramesHit(b);
  auto near = static_cast<size_t>(configIndexOfJoint(3));
  EXPECT_NEAR(b.trajectory.frames[75].q[near], 20 * M_PI / 180, 1e-12);
  // No jump: per frame, the swing's own pace for the distance walked plus a small share of the
  // offset, which is blended in over the phase (at most 0.6 rad over 75 frames, eased).
  SwingPattern pattern = SwingPattern::fromScene(b.scene.pattern);
  const auto& frames = b.trajectory.frames;
  for (size_t i = 1; i < frames.size(); ++i) {
    double walked = std::hypot(frames[i].q[0] - frames[i - 1].q[0], frames[i].q[1] - frames[i - 1].q[1]);
    EXPECT_LE(std::abs(frames[i].q[near] - frames[i - 1].q[near]), pattern.rate(0) * walked + 0.02) << i;
  }
}

TEST(SecondaryTwoPhases, SameInputsGiveTheSameBytes) {
  std::string dir = makeTempDir();
  std::string scene = writeWalkScene(dir, "walk", kTwoPhases);
  Built a = build(scene, dir + "/a");
  Built b = build(scene, dir + "/b");
  std::string first = readAll(dir + "/a/trajectory.json");
  ASSERT_FALSE(first.empty());
  EXPECT_EQ(first, readAll(dir + "/b/trajectory.json"));
  // Rebuilding the secondary alone (its stamp removed) gives the same bytes again.
  std::remove((dir + "/a/.stamps/secondary.json").c_str());
  Built again = build(scene, dir + "/a");
  EXPECT_EQ(readAll(dir + "/a/trajectory.json"), first);
}

TEST(SecondaryTwoPhases, CachedUntilTheTimingChanges) {
  std::string dir = makeTempDir();
  std::string scene = writeWalkScene(dir, "walk", kTwoPhases);
  Built eased = build(scene, dir + "/out");
  Built again = build(scene, dir + "/out");
  for (auto& o : again.outcomes)
    if (o.stage == "secondary") {
      EXPECT_FALSE(o.ran) << o.reason;
    }
  writeWalkScene(dir, "walk", kTwoPhases, "linear");
  Built linear = build(scene, dir + "/out");
  bool ran = false;
  for (auto& o : linear.outcomes)
    if (o.stage == "secondary") ran = o.ran;
  EXPECT_TRUE(ran);
  // Eased, the first step is tiny (the scholar starts from rest); linear, it is a full step.
  auto step = [](const Built& b) { return std::abs(b.trajectory.frames[1].q[0] - b.trajectory.frames[0].q[0]); };
  EXPECT_LT(step(eased), 1e-4);
  EXPECT_GT(step(linear), 1e-3);
  expectValidEverywhere(linear, 7);
  expectKeyFramesHit(linear);
}

TEST(SecondaryTwoPhases, WalkKeepsASteadyPaceBetweenRestsAtTheKeyFrames) {
  std::string dir = makeTempDir();
  Built walked = build(writeWalkScene(dir, "walk", kTwoPhases, "walk"), dir + "/walk");
  Built eased = build(writeWalkScene(dir, "ease", kTwoPhases, "ease"), dir + "/ease");
  EXPECT_EQ(walked.scene.timing.easing, "walk");
  EXPECT_EQ(build(writeWalkScene(dir, "default", kTwoPhases, ""), dir + "/default").scene.timing.easing, "walk");  // the default
  expectKeyFramesHit(walked);
  expectValidEverywhere(walked, 7);
  const auto& frames = walked.trajectory.frames;
  ASSERT_EQ(frames.size(), 151u);
  auto step = [](const Built& b, size_t i) {
    const auto& f = b.trajectory.frames;
    return std::hypot(f[i + 1].q[0] - f[i].q[0], f[i + 1].q[1] - f[i].q[1]);
  };
  EXPECT_LT(step(walked, 0), 1e-3);    // it starts from rest at the first key frame
  EXPECT_LT(step(walked, 74), 1e-3);   // stops at the key frame at t = 3 (frame 75)
  EXPECT_LT(step(walked, 75), 1e-3);   // and starts again from rest
  EXPECT_LT(step(walked, 149), 1e-3);  // and stops at the last
  // Between the ramps (0.5 s: 12.5 frames) the pace is steady, where eased it swells to 1.875
  // times the mean at mid-phase.
  double fastest = 0, slowest = 1e9, easedFastest = 0, easedSlowest = 1e9;
  for (size_t i = 16; i + 16 < 75; ++i) {
    fastest = std::max(fastest, step(walked, i));
    slowest = std::min(slowest, step(walked, i));
    easedFastest = std::max(easedFastest, step(eased, i));
    easedSlowest = std::min(easedSlowest, step(eased, i));
  }
  EXPECT_LT(fastest / slowest, 1.15);
  EXPECT_GT(easedFastest / easedSlowest, 2.0);
  // The steady pace is little over the mean (1.1 m in 3 s, 4.4 cm a frame along the path).
  EXPECT_LT(fastest, 1.25 * 1.1 / 75);
}

TEST(SecondaryTurn, ThereAndBackFacesEachWayAndIsValidMirrored) {
  // Right to x = 1.5 by t = 3, then back left: auto facing turns at the key frame at t = 3.
  std::string dir = makeTempDir();
  Built b = build(writeWalkScene(dir, "turn",
                                 "      - {t: 0, x: 0.4, y: 0.6}\n"
                                 "      - {t: 3, x: 1.5, y: 0.6}\n"
                                 "      - {t: 6, x: 0.6, y: 0.62}\n"),
                  dir + "/out");
  const auto& frames = b.trajectory.frames;
  ASSERT_EQ(frames.size(), 151u);
  for (const auto& f : frames) EXPECT_EQ(f.facing, f.t < 3 ? 1 : -1) << f.t;
  expectKeyFramesHit(b);
  // Every frame and every motion between frames is free with the puppet as it faces there; the
  // frame where it turns both ways.
  const Actor& actor = b.scene.actors[0];
  CollisionWorld right(b.scene, actor.layer, actor.puppet), left(b.scene, actor.layer, actor.puppet, -1);
  ConfigurationValidator rightValid(right, b.scene.screen.size), leftValid(left, b.scene.screen.size);
  auto validatorOf = [&](int facing) -> const ConfigurationValidator& { return facing < 0 ? leftValid : rightValid; };
  for (size_t i = 0; i < frames.size(); ++i) {
    EXPECT_EQ(validatorOf(frames[i].facing).explain(frames[i].q), "") << "frame " << i;
    if (i == 0) continue;
    if (frames[i].facing != frames[i - 1].facing) {
      EXPECT_EQ(validatorOf(frames[i - 1].facing).explain(frames[i].q), "");
    }
    for (int k = 1; k < 7; ++k)
      EXPECT_EQ(validatorOf(frames[i - 1].facing).explain(lerp(frames[i - 1].q, frames[i].q, k / 7.0)), "") << i;
  }
}

}  // namespace
}  // namespace sp
