// RenderAssets: what the renderer needs from disk, loaded once per build and shared read-only
// by every render thread: the GLSL files, the part meshes (assimp) and textures (OpenCV).
#pragma once

#include <map>
#include <string>
#include <vector>

#include "pipeline/file_system.h"
#include "pipeline/scene_model.h"
#include "stages/render/shader_sources.h"

namespace sp {

// A texture as the GPU gets it: per colour, the optical density -ln(dye) of the hide times
// its alpha (densities add up, so they filter linearly), and the alpha; row 0 at v = 0.
// Light through it is dye^alpha (Beer-Lambert): carved holes (alpha 0) pass everything.
struct TextureImage {
  int width = 0, height = 0;
  std::vector<float> rgba;  // width * height * 4
};

// A render mesh as triangles: x, y (m, in the joint's frame), u, v per vertex.
struct MeshData {
  std::vector<float> vertices;  // 4 floats per vertex, 3 vertices per triangle
};

struct RenderAssets {
  std::map<std::string, std::string> shaders;   // shader file name -> GLSL text
  std::map<std::string, TextureImage> textures;  // texture path -> image
  std::map<std::string, MeshData> meshes;       // mesh path -> triangles
};

// Least transmission a dye may have (keeps the density finite).
inline constexpr float kMinTransmission = 1e-3f;
// -ln(transmission), transmission clamped to kMinTransmission.
float opticalDensity(float transmission);

// Decodes an RGBA PNG (row 0 = top) into a GPU-ready texture.
StatusOr<TextureImage> decodeTexture(const std::string& bytes, const std::string& path);
// Loads a mesh file through assimp into triangles with UVs.
StatusOr<MeshData> decodeMesh(const std::string& bytes, const std::string& path);
// The render mesh of a part or object given as one image: the rectangle [lo, hi] it covers,
// two triangles with UVs 0..1 (v = 0 at the bottom row).
MeshData imageQuad(const Eigen::Vector2d& lo, const Eigen::Vector2d& hi);
// Loads the shaders and every mesh and texture the scene's objects and puppets name.
StatusOr<RenderAssets> loadRenderAssets(FileSystem& fs, const Scene& scene, const std::string& shaderDir);

}  // namespace sp
