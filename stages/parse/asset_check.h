// Checks that a mesh or texture file exists and loads (assimp, OpenCV), from its bytes.
#pragma once

#include <Eigen/Core>
#include <string>
#include <vector>

#include "pipeline/file_system.h"
#include "pipeline/status.h"

namespace sp {

// Reads a file a scene or puppet names (`kind` "mesh", "texture", "puppet"; `relative` as
// written, `path` resolved) through fs.readFile with the kind's size limit. The error, for the
// caller to locate: "mesh file 'm.obj' not found (looked for a/m.obj)" or why it cannot be read.
StatusOr<std::string> readInputFile(FileSystem& fs, const std::string& kind, const std::string& relative,
                                    const std::string& path, std::uint64_t maxBytes);

// Triangles of a mesh, in the mesh's own units; ok only when the mesh has texture coordinates
// (if `needUvs`), at least one and at most kMaxMeshTriangles triangles, and finite vertices
// within 1e6 of the origin.
StatusOr<std::vector<std::vector<Eigen::Vector2d>>> loadMeshTriangles(const std::string& bytes,
                                                                      const std::string& path,
                                                                      bool needUvs);
// Ok when the bytes decode as an image of at most kMaxImagePixels (a PNG's size is read from
// its header, before anything is decoded); `needAlpha` requires four channels (RGBA).
Status checkTexture(const std::string& bytes, const std::string& path, bool needAlpha);

}  // namespace sp
