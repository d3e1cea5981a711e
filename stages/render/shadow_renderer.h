// ShadowRenderer: draws one frame of a shadow play with the GL context current on this thread.
// Every layer group (one per depth) is drawn into its own light-filter buffer — deeper groups
// at a lower resolution, then blurred by their penumbra — and the composite multiplies the
// lantern's light by all of them.
#pragma once

#include <memory>
#include <opencv2/core.hpp>
#include <vector>

#include "pipeline/scene_model.h"
#include "stages/render/gl_api.h"
#include "stages/render/render_assets.h"

namespace sp {

// Work the renderer may skip; every choice gives the same picture to the bit (tests compare).
struct RenderShortcuts {
  bool blurNearSceneryOnly = true;  // a still layer group is blurred only near its scenery
};

class ShadowRenderer {
 public:
  // Uploads the scene's geometry, textures and shaders. `scene` and `assets` must outlive it.
  static StatusOr<std::unique_ptr<ShadowRenderer>> create(const GlApi& gl, const Scene& scene,
                                                          const RenderAssets& assets,
                                                          RenderShortcuts shortcuts = {});
  ~ShadowRenderer();
  ShadowRenderer(const ShadowRenderer&) = delete;
  ShadowRenderer& operator=(const ShadowRenderer&) = delete;

  // Draws frame number `frame` (0-based) with one configuration per actor, each facing as
  // `facings` says (1, or -1 mirrored about its pelvis's vertical; empty: all 1), its dangling
  // parts at `dangling`'s angles (per actor, puppet order; empty: their rest); waits for the GL.
  Status draw(long frame, const std::vector<Configuration>& poses, const std::vector<int>& facings = {},
              const std::vector<std::vector<double>>& dangling = {});
  // Reads the last drawn frame into an 8-bit BGR image, row 0 at the top.
  Status readBack(cv::Mat& bgr);
  // Reads the last drawn frame as GL holds it: 8-bit RGB, row 0 at the bottom (no flip, no
  // channel swap: the frame writer walks the rows upwards).
  Status readBackBottomUpRgb(cv::Mat& rgb);
  // Clears the output and nothing else (the benchmark's floor).
  Status drawNothing();

  int width() const;
  int height() const;

  struct Impl;

 private:
  explicit ShadowRenderer(std::unique_ptr<Impl> impl);
  std::unique_ptr<Impl> impl_;
};

}  // namespace sp
