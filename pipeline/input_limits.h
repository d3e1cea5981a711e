// Limits on what a scene may ask for, so that hostile or mistaken input is refused with a
// located error instead of exhausting memory or disk. Each is far above any real scene; the
// values and their reasons are listed in docs/scene-format.md ("Limits").
#pragma once

#include <cstdint>

namespace sp {

// Largest scene or puppet file (YAML): a million outline points take about 30 MB of text.
inline constexpr std::uint64_t kMaxYamlFileBytes = 64'000'000;
// Largest mesh file (OBJ, glTF): a million-triangle OBJ is about 60 MB.
inline constexpr std::uint64_t kMaxMeshFileBytes = 128'000'000;
// Largest texture file before decoding.
inline constexpr std::uint64_t kMaxImageFileBytes = 256'000'000;
// Largest texture, in pixels (8192 x 8192): decoded as RGBA it needs 4 bytes a pixel.
inline constexpr std::uint64_t kMaxImagePixels = 8192ull * 8192ull;
// Most triangles in one mesh file.
inline constexpr std::uint64_t kMaxMeshTriangles = 1'000'000;
// Most points in one outline, and in all the outlines of a scene together (traced scenery).
inline constexpr std::uint64_t kMaxOutlinePoints = 1'000'000;
// Longest film, in seconds (the last key frame's t): four hours.
inline constexpr double kMaxFilmSeconds = 4 * 3600;
// Most frames in a film (the last key frame's t times fps; four hours at 25 frames/s): every
// frame's pose and part outlines are held in memory by secondary and legs, and each frame
// becomes a PNG.
inline constexpr std::uint64_t kMaxFilmFrames = 360'000;

}  // namespace sp
