#include "stages/parse/asset_decoder.h"

#include "formats/audio_file.h"
#include "stages/parse/asset_check.h"

namespace sp {

StatusOr<MeshTriangles> DirectAssetDecoder::meshTriangles(const std::string& bytes, const std::string& path,
                                                          bool needUvs) {
  return loadMeshTriangles(bytes, path, needUvs);
}

Status DirectAssetDecoder::texture(const std::string& bytes, const std::string& path, bool needAlpha) {
  return checkTexture(bytes, path, needAlpha);
}

StatusOr<TracedImage> DirectAssetDecoder::tracedImage(const std::string& bytes, const std::string& what) {
  return traceImage(bytes, what);
}

StatusOr<double> DirectAssetDecoder::audioSeconds(const std::string& bytes) {
  auto decoded = decodeAudio(bytes);
  if (!decoded.isOk()) return decoded.status();
  return static_cast<double>(decoded->frames()) / decoded->rate;
}

}  // namespace sp
