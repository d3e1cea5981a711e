// Golden checks on intermediate data: the primary plan (checksums of its phase files, with their
// statistics to explain a mismatch) and the final motion (per-joint tolerances).
#pragma once

#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "pipeline/file_system.h"

namespace sp::golden {

// {"<file>": {"sha256": ..., "stats": {...}}} for primary/plan.json and every phase file it lists.
StatusOr<nlohmann::json> planDigest(FileSystem& fs, const std::string& outDir);
// Human-readable differences between two plan digests; empty when they agree.
std::vector<std::string> comparePlans(const nlohmann::json& expected, const nlohmann::json& actual);

// Tolerances of the motion check.
struct MotionTolerance {
  double position = 1e-5;  // m, pelvis x and y
  double angle = 1e-4;     // rad, theta and joints 2..10
  double time = 1e-9;      // s
};

// {"fps": .., "frames": [[t, q0 .. q11], ...]} from motion.json.
StatusOr<nlohmann::json> motionDigest(FileSystem& fs, const std::string& outDir);
// Differences between two motion digests (frame count, and per entry the worst frame over
// tolerance); empty when they agree.
std::vector<std::string> compareMotions(const nlohmann::json& expected, const nlohmann::json& actual,
                                        const MotionTolerance& tolerance = {});

}  // namespace sp::golden
