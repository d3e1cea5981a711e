// The fuzz harness's asset cache: the answers of the decoder it wraps, each content decoded
// once whatever its path, a changed content decoded again, errors kept as errors about their
// own path.
#include <gtest/gtest.h>

#include <fstream>
#include <sstream>

#include "../test_support.h"
#include "tests/fuzz/caching_asset_decoder.h"

namespace sp {
namespace {

// Counts the calls that reach the real decoder.
class CountingDecoder : public DirectAssetDecoder {
 public:
  int calls = 0;
  StatusOr<MeshTriangles> meshTriangles(const std::string& b, const std::string& p, bool uv) override {
    ++calls;
    return DirectAssetDecoder::meshTriangles(b, p, uv);
  }
  Status texture(const std::string& b, const std::string& p, bool alpha) override {
    ++calls;
    return DirectAssetDecoder::texture(b, p, alpha);
  }
  StatusOr<TracedImage> tracedImage(const std::string& b, const std::string& what) override {
    ++calls;
    return DirectAssetDecoder::tracedImage(b, what);
  }
  StatusOr<double> audioSeconds(const std::string& b) override {
    ++calls;
    return DirectAssetDecoder::audioSeconds(b);
  }
};

std::string readAll(const std::string& path) {
  std::ifstream f(path, std::ios::binary);
  std::stringstream s;
  s << f.rdbuf();
  return s.str();
}

TEST(CachingAssetDecoder, DecodesEachPathAndContentOnceAndAnswersAsTheDecoderDoes) {
  CountingDecoder counting;
  fuzz::CachingAssetDecoder cache(counting);
  const std::string boot = readAll(sp::testing::sourceDir() + "/puppets/scholar/parts/near_boot.png");
  const std::string cuff = readAll(sp::testing::sourceDir() + "/puppets/scholar/parts/near_cuff.png");
  ASSERT_FALSE(boot.empty());
  auto direct = DirectAssetDecoder().tracedImage(boot, "image 'boot'");
  ASSERT_TRUE(direct.isOk());
  for (int i = 0; i < 3; ++i) {
    auto traced = cache.tracedImage(boot, "image 'boot'");
    ASSERT_TRUE(traced.isOk());
    ASSERT_EQ(traced->pieces.size(), direct->pieces.size());
    EXPECT_EQ(traced->pieces[0].contour, direct->pieces[0].contour);
  }
  EXPECT_EQ(counting.calls, 1);
  // The same path with other bytes is decoded (and answered) anew; then both are kept.
  auto other = cache.tracedImage(cuff, "image 'boot'");
  ASSERT_TRUE(other.isOk());
  EXPECT_NE(other->pieces[0].contour, direct->pieces[0].contour);
  EXPECT_EQ(counting.calls, 2);
  cache.tracedImage(boot, "image 'boot'").status();
  cache.tracedImage(cuff, "image 'boot'").status();
  EXPECT_EQ(counting.calls, 2);
  // A failure is kept as the same failure.
  Status bad = cache.texture("not an image", "t.png", true);
  EXPECT_FALSE(bad.isOk());
  EXPECT_EQ(cache.texture("not an image", "t.png", true).message(), bad.message());
  EXPECT_EQ(counting.calls, 3);
  // The options are part of the key: an RGBA check is not taken for any-channels.
  EXPECT_TRUE(cache.texture(boot, "t.png", false).isOk());
  EXPECT_EQ(counting.calls, 4);
  EXPECT_FALSE(cache.audioSeconds("").isOk());
  EXPECT_FALSE(cache.audioSeconds("").isOk());
  EXPECT_EQ(counting.calls, 5);
}

TEST(CachingAssetDecoder, TheSameBytesUnderAnotherPathAreNotDecodedAgainButAnErrorIsWordedForItsPath) {
  CountingDecoder counting;
  fuzz::CachingAssetDecoder cache(counting);
  const std::string boot = readAll(sp::testing::sourceDir() + "/puppets/scholar/parts/near_boot.png");
  ASSERT_FALSE(boot.empty());
  auto first = cache.tracedImage(boot, "image 'parts/near_boot.png'");
  auto second = cache.tracedImage(boot, "image 'parts/./near_boot.png'");
  ASSERT_TRUE(first.isOk() && second.isOk());
  EXPECT_EQ(second->pieces[0].contour, first->pieces[0].contour);
  EXPECT_TRUE(cache.texture(boot, "a.png", true).isOk());
  EXPECT_TRUE(cache.texture(boot, "b/../a.png", true).isOk());
  EXPECT_EQ(counting.calls, 2);
  // An error names the path it was asked for: another path is decoded again and named.
  Status a = cache.texture("not an image", "a.png", true);
  Status b = cache.texture("not an image", "b.png", true);
  EXPECT_EQ(counting.calls, 4);
  EXPECT_NE(a.message().find("'a.png'"), std::string::npos) << a.message();
  EXPECT_NE(b.message().find("'b.png'"), std::string::npos) << b.message();
  EXPECT_EQ(cache.texture("not an image", "b.png", true).message(), b.message());
  EXPECT_EQ(counting.calls, 4);
  // A mesh's extension picks its format, so the same bytes as .obj and as .ply are two answers.
  const std::string obj = "v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3\n";
  auto asObj = cache.meshTriangles(obj, "m.obj", false);
  ASSERT_TRUE(asObj.isOk()) << asObj.status().message();
  EXPECT_TRUE(cache.meshTriangles(obj, "other/m.obj", false).isOk());
  EXPECT_EQ(counting.calls, 5);
  cache.meshTriangles(obj, "m.ply", false).status();
  EXPECT_EQ(counting.calls, 6);
  EXPECT_EQ(cache.decoded(), counting.calls);
}

}  // namespace
}  // namespace sp
