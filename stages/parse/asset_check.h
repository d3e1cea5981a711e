// Checks that a mesh or texture file exists and loads (assimp, OpenCV), from its bytes.
#pragma once

#include <Eigen/Core>
#include <string>
#include <vector>

#include "pipeline/status.h"

namespace sp {

// Triangles of a mesh, in the mesh's own units; ok only when the mesh has texture coordinates
// (if `needUvs`) and at least one triangle.
StatusOr<std::vector<std::vector<Eigen::Vector2d>>> loadMeshTriangles(const std::string& bytes,
                                                                      const std::string& path,
                                                                      bool needUvs);
// Ok when the bytes decode as an image; `needAlpha` requires four channels (RGBA).
Status checkTexture(const std::string& bytes, const std::string& path, bool needAlpha);

}  // namespace sp
