// libFuzzer target for the readers of the stage files a later stage reads back: the first byte
// picks the reader (even -> trajectory.json, 3 mod 4 -> a frame PNG, other odd -> motion.json),
// the rest is the file. A reader must return a Status for anything (never throw or crash), and
// a trajectory it accepts must survive a round trip through its writer.
#include <cstddef>
#include <cstdint>
#include <string>

#include <vector>

#include "formats/frame_png.h"
#include "formats/motion_file.h"
#include "formats/trajectory_file.h"
#include "pipeline/input_limits.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  if (size < 1) return 0;
  std::string text(reinterpret_cast<const char*>(data + 1), size - 1);
  if (data[0] % 2 == 0) {
    auto trajectory = sp::trajectoryFromJson(text);
    if (!trajectory.isOk()) return 0;
    auto again = sp::trajectoryFromJson(sp::trajectoryToJson(*trajectory));
    if (!again.isOk() || again->frames.size() != trajectory->frames.size()) __builtin_trap();
  } else if (data[0] % 4 == 3) {
    sp::FramePngReader reader;
    auto frameSize = reader.size(text);
    if (!frameSize.isOk()) return 0;
    std::vector<unsigned char> bgr(3 * static_cast<size_t>(frameSize->width) * static_cast<size_t>(frameSize->height));
    (void)reader.decodeBgr(text, bgr.data(), 3 * static_cast<std::ptrdiff_t>(frameSize->width));
  } else {
    auto motion = sp::motionFileFromJson(text);
    if (!motion.isOk()) return 0;
    if (motion->fps <= 0 || motion->actors.empty()) __builtin_trap();
    for (const sp::MotionActor& actor : motion->actors) {
      if (actor.frames.size() > sp::kMaxFilmFrames || actor.facings.size() != actor.frames.size()) __builtin_trap();
      if (!actor.frames.empty()) (void)actor.poseAt(actor.frames.front().t + 0.5);  // interpolation must not crash
    }
  }
  return 0;
}
