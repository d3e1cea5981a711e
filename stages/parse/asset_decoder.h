// What the parser decodes from the files a scene or puppet names (meshes, textures, traced
// images, audio), behind one small interface: a caller that parses many times over the same
// files (the fuzz harness) can keep the results instead of decoding again.
#pragma once

#include <Eigen/Core>
#include <string>
#include <vector>

#include "pipeline/status.h"
#include "stages/parse/image_outline.h"

namespace sp {

// A mesh's triangles (x, y), in the mesh's own units.
using MeshTriangles = std::vector<std::vector<Eigen::Vector2d>>;

// Decodes asset bytes; each method answers as its free function does (asset_check.h,
// image_outline.h, formats/audio_file.h). `path` or `what` only words the errors.
class AssetDecoder {
 public:
  virtual ~AssetDecoder() = default;
  // loadMeshTriangles.
  virtual StatusOr<MeshTriangles> meshTriangles(const std::string& bytes, const std::string& path, bool needUvs) = 0;
  // checkTexture.
  virtual Status texture(const std::string& bytes, const std::string& path, bool needAlpha) = 0;
  // traceImage.
  virtual StatusOr<TracedImage> tracedImage(const std::string& bytes, const std::string& what) = 0;
  // The length in seconds of decodeAudio's result.
  virtual StatusOr<double> audioSeconds(const std::string& bytes) = 0;
};

// Decodes afresh on every call (what the parse stage uses).
class DirectAssetDecoder : public AssetDecoder {
 public:
  StatusOr<MeshTriangles> meshTriangles(const std::string& bytes, const std::string& path, bool needUvs) override;
  Status texture(const std::string& bytes, const std::string& path, bool needAlpha) override;
  StatusOr<TracedImage> tracedImage(const std::string& bytes, const std::string& what) override;
  StatusOr<double> audioSeconds(const std::string& bytes) override;
};

}  // namespace sp
