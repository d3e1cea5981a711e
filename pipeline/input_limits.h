// Limits on what a scene may ask for, so that hostile or mistaken input is refused with a
// located error instead of exhausting memory or disk. Each is far above any real scene; the
// values and their reasons are listed in docs/scene-format.md ("Limits").
#pragma once

#include <cstdint>

namespace sp {

// Largest scene or puppet file (YAML). yaml-cpp keeps every node: it measured 130 bytes of
// memory per byte of an outline list, up to 350 for a dense one ("[0,0],..."), so 3 MB keeps a
// parse near 1 GB at worst; 100,000 outline points take 2.4 MB.
inline constexpr std::uint64_t kMaxYamlFileBytes = 3'000'000;
// Largest mesh file (OBJ, glTF): a million-triangle OBJ takes 14-30 MB, and assimp measured
// 35 bytes of memory per byte of OBJ, so 32 MB keeps a load near 1 GB.
inline constexpr std::uint64_t kMaxMeshFileBytes = 32'000'000;
// Largest texture file before decoding (an 8192 x 8192 RGBA PNG of noise is 268 MB raw; real
// hide textures compress far below this).
inline constexpr std::uint64_t kMaxImageFileBytes = 128'000'000;
// Largest texture, in pixels (8192 x 8192): decoded as RGBA it needs 4 bytes a pixel.
inline constexpr std::uint64_t kMaxImagePixels = 8192ull * 8192ull;
// Most triangles in one mesh file.
inline constexpr std::uint64_t kMaxMeshTriangles = 1'000'000;
// Most points in one outline, and in all the polygon outlines of a scene together (traced
// scenery; a larger tracing loads as a mesh, which is far lighter to read).
inline constexpr std::uint64_t kMaxOutlinePoints = 100'000;
// Longest film, in seconds (the last key frame's t): four hours.
inline constexpr double kMaxFilmSeconds = 4 * 3600;
// Most frames in a film (the last key frame's t times fps; four hours at 25 frames/s): every
// frame's pose and part outlines are held in memory by secondary and legs, and each frame
// becomes a PNG.
inline constexpr std::uint64_t kMaxFilmFrames = 360'000;

}  // namespace sp
