#include "pipeline/stage_engine.h"

#include <gtest/gtest.h>

#include "pipeline/hash.h"
#include "pipeline/interrupt.h"

namespace sp {

namespace {

// A stage whose output is a function of a parameter and of its upstream's output.
class FakeStage : public Stage {
 public:
  FakeStage(std::string name, std::string upstream, std::string* parameter, int* runs)
      : name_(std::move(name)), upstream_(std::move(upstream)), parameter_(parameter), runs_(runs) {}

  std::string name() const override { return name_; }
  std::string codeVersion() const override { return version; }
  std::vector<std::string> dependsOn() const override {
    return upstream_.empty() ? std::vector<std::string>{} : std::vector<std::string>{upstream_};
  }
  StatusOr<KeyParts> keyParts(StageContext& ctx) override {
    KeyParts parts{{"parameter", *parameter_}};
    if (!upstream_.empty()) {
      auto in = ctx.fs.readFile(ctx.outPath(upstream_ + ".out"));
      if (!in.isOk()) return in.status();
      parts["input " + upstream_ + ".out"] = sha256Hex(*in);
    }
    return parts;
  }
  std::vector<std::string> outputs(StageContext&) override { return {name_ + ".out"}; }
  Status run(StageContext& ctx) override {
    ++*runs_;
    std::string in;
    if (!upstream_.empty()) in = *ctx.fs.readFile(ctx.outPath(upstream_ + ".out"));
    // Output depends only on the first character of the parameter: lets tests change the
    // parameter without changing the output (early cut-off).
    std::string out = name_ + "(" + parameter_->substr(0, 1) + "," + in + ")";
    if (!dep.empty()) ctx.discoveredInputs.push_back(dep);
    return ctx.fs.writeFileAtomic(ctx.outPath(name_ + ".out"), out);
  }

  std::string version = "v1";
  std::string dep;

 private:
  std::string name_, upstream_;
  std::string* parameter_;
  int* runs_;
};

class StageEngineTest : public ::testing::Test {
 protected:
  void SetUp() override {
    clearInterrupt();
    auto a = std::make_unique<FakeStage>("a", "", &paramA, &runsA);
    auto b = std::make_unique<FakeStage>("b", "a", &paramB, &runsB);
    stageA = a.get();
    stageB = b.get();
    ASSERT_TRUE(engine.add(std::move(a)).isOk());
    ASSERT_TRUE(engine.add(std::move(b)).isOk());
  }

  std::vector<StageOutcome> build(Status* status = nullptr) {
    std::vector<StageOutcome> outcomes;
    Status s = engine.build("scene.yaml", "out/s", options, "", outcomes);
    if (status) *status = s;
    else EXPECT_TRUE(s.isOk()) << s.message();
    return outcomes;
  }

  FakeFileSystem fs;
  SilentProgress progress;
  StageEngine engine{fs, progress};
  BuildOptions options;
  std::string paramA = "x1", paramB = "y1";
  int runsA = 0, runsB = 0;
  FakeStage* stageA = nullptr;
  FakeStage* stageB = nullptr;
};

}  // namespace

TEST_F(StageEngineTest, FirstBuildRunsEverythingSecondNothing) {
  auto first = build();
  ASSERT_EQ(first.size(), 2u);
  EXPECT_TRUE(first[0].ran);
  EXPECT_EQ(first[0].reason, "no record of an earlier run");
  auto second = build();
  EXPECT_FALSE(second[0].ran);
  EXPECT_FALSE(second[1].ran);
  EXPECT_EQ(runsA, 1);
  EXPECT_EQ(runsB, 1);
  EXPECT_EQ(*fs.readFile("out/s/b.out"), "b(y,a(x,))");
}

TEST_F(StageEngineTest, ChangedParameterRerunsAndNamesThePart) {
  build();
  paramB = "z1";
  auto outcomes = build();
  EXPECT_FALSE(outcomes[0].ran);
  EXPECT_TRUE(outcomes[1].ran);
  EXPECT_EQ(outcomes[1].reason, "parameter changed");
}

TEST_F(StageEngineTest, UnchangedOutputStopsTheRebuildFromSpreading) {
  build();
  paramA = "x2";  // a reruns, but its output depends only on 'x'
  auto outcomes = build();
  EXPECT_TRUE(outcomes[0].ran);
  EXPECT_FALSE(outcomes[1].ran);
  EXPECT_EQ(runsB, 1);
}

TEST_F(StageEngineTest, ChangedOutputPropagates) {
  build();
  paramA = "w1";
  auto outcomes = build();
  EXPECT_TRUE(outcomes[1].ran);
  EXPECT_EQ(outcomes[1].reason, "input a.out changed");
}

TEST_F(StageEngineTest, MissingOrDamagedOutputReruns) {
  build();
  fs.files.erase("out/s/a.out");
  auto outcomes = build();
  EXPECT_TRUE(outcomes[0].ran);
  EXPECT_EQ(outcomes[0].reason, "output a.out is missing");
  fs.files["out/s/b.out"] = "b(y,a(x";  // cut short
  outcomes = build();
  EXPECT_FALSE(outcomes[0].ran);
  EXPECT_TRUE(outcomes[1].ran);
  EXPECT_EQ(outcomes[1].reason, "output b.out is damaged or was edited");
}

TEST_F(StageEngineTest, CodeVersionChangeReruns) {
  build();
  stageA->version = "v2";
  auto outcomes = build();
  EXPECT_EQ(outcomes[0].reason, "code version changed (v1 -> v2)");
}

TEST_F(StageEngineTest, UnreadableStampReruns) {
  build();
  fs.files["out/s/.stamps/a.json"] = "{ not json";
  auto outcomes = build();
  EXPECT_EQ(outcomes[0].reason, "its record is unreadable");
}

TEST_F(StageEngineTest, DiscoveredInputChangeReruns) {
  stageA->dep = "puppet.yaml";
  fs.files["puppet.yaml"] = "one";
  build();
  fs.files["puppet.yaml"] = "two";
  auto outcomes = build();
  EXPECT_TRUE(outcomes[0].ran);
  EXPECT_EQ(outcomes[0].reason, "puppet.yaml changed");
}

TEST_F(StageEngineTest, CrashMidWriteResumesCleanlyWithoutRedoingFinishedStages) {
  // Write 1 = a.out, 2 = a's stamp, 3 = b.out: die in the middle of writing b.out.
  fs.crashOnWrite(3);
  Status status;
  auto outcomes = build(&status);
  EXPECT_EQ(status.code(), StatusCode::kInterrupted);
  ASSERT_EQ(outcomes.size(), 2u);
  EXPECT_TRUE(outcomes[1].failed);
  EXPECT_TRUE(fs.exists(std::string("out/s/b.out") + kTempMarker + "1"));
  EXPECT_FALSE(fs.exists("out/s/b.out"));

  auto resumed = build();
  EXPECT_FALSE(resumed[0].ran);  // a had finished before the crash
  EXPECT_TRUE(resumed[1].ran);
  EXPECT_EQ(runsA, 1);
  EXPECT_FALSE(fs.exists(std::string("out/s/b.out") + kTempMarker + "1"));
  EXPECT_EQ(*fs.readFile("out/s/b.out"), "b(y,a(x,))");
}

TEST_F(StageEngineTest, CrashWhileWritingTheStampRerunsOnlyThatStage) {
  fs.crashOnWrite(2);  // a.out written, a's stamp cut short
  Status status;
  build(&status);
  EXPECT_EQ(status.code(), StatusCode::kInterrupted);
  auto resumed = build();
  EXPECT_TRUE(resumed[0].ran);
  EXPECT_EQ(resumed[0].reason, "no record of an earlier run");
  EXPECT_EQ(*fs.readFile("out/s/b.out"), "b(y,a(x,))");
}

TEST_F(StageEngineTest, InterruptStopsBetweenStages) {
  requestInterrupt();
  Status status;
  auto outcomes = build(&status);
  clearInterrupt();
  EXPECT_EQ(status.code(), StatusCode::kInterrupted);
  EXPECT_TRUE(outcomes.empty());
}

TEST_F(StageEngineTest, UntilStopsAfterTheNamedStage) {
  std::vector<StageOutcome> outcomes;
  ASSERT_TRUE(engine.build("scene.yaml", "out/s", options, "a", outcomes).isOk());
  EXPECT_EQ(outcomes.size(), 1u);
  EXPECT_EQ(engine.build("scene.yaml", "out/s", options, "nope", outcomes).code(), StatusCode::kUsage);
}

TEST_F(StageEngineTest, StatusReportsFreshAndStale) {
  build();
  paramA = "w1";
  auto states = engine.status("scene.yaml", "out/s", options);
  ASSERT_EQ(states.size(), 2u);
  EXPECT_FALSE(states[0].fresh);
  EXPECT_EQ(states[0].reason, "parameter changed");
  EXPECT_FALSE(states[1].fresh);
  EXPECT_EQ(states[1].reason, "upstream stage a is stale");
}

TEST(StageEngine, RejectsAStageWhoseDependencyIsMissing) {
  FakeFileSystem fs;
  SilentProgress progress;
  StageEngine engine(fs, progress);
  std::string p = "x";
  int runs = 0;
  Status s = engine.add(std::make_unique<FakeStage>("b", "a", &p, &runs));
  EXPECT_EQ(s.code(), StatusCode::kInternal);
}

}  // namespace sp
