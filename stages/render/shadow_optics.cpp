#include "stages/render/shadow_optics.h"

#include <algorithm>
#include <cmath>
#include <cstdint>

namespace sp {

namespace {

// Closest a layer may come to the lantern, as a fraction of its distance (keeps D - d > 0).
constexpr double kMaxDepthFraction = 0.95;

double clampedDepth(const Lantern& lantern, double depth) {
  return std::clamp(depth, 0.0, lantern.distance * kMaxDepthFraction);
}

// A value in [0, 1) from an integer (splitmix64).
double unitHash(uint64_t x) {
  x += 0x9E3779B97F4A7C15ull;
  x = (x ^ (x >> 30)) * 0xBF58476D1CE4E5B9ull;
  x = (x ^ (x >> 27)) * 0x94D049BB133111EBull;
  x ^= x >> 31;
  return static_cast<double>(x >> 11) / 9007199254740992.0;
}

}  // namespace

double shadowMagnification(const Lantern& lantern, double depth) {
  double d = clampedDepth(lantern, depth);
  return lantern.distance / (lantern.distance - d);
}

double penumbraWidth(const Lantern& lantern, double depth) {
  double d = clampedDepth(lantern, depth);
  return lantern.size * d / (lantern.distance - d);
}

double penumbraSigma(const Lantern& lantern, double depth) { return penumbraWidth(lantern, depth) / 4.0; }

Eigen::Vector2d screenFromLayer(const Lantern& lantern, double depth, const Eigen::Vector2d& world) {
  return lantern.position + (world - lantern.position) * shadowMagnification(lantern, depth);
}

double pixelsPerMetre(const Screen& screen) { return screen.size.x() > 0 ? screen.width / screen.size.x() : 1.0; }

double lanternIntensity(const Lantern& lantern, double fps, long frame, unsigned long long seed) {
  // Three slow sines with seeded phases (the flame breathing) plus a little per-frame flutter.
  double t = frame / (fps > 0 ? fps : 25.0);
  const double frequencies[] = {0.7, 1.9, 4.3};  // Hz
  const double weights[] = {0.45, 0.3, 0.15};
  double n = 0;
  for (int k = 0; k < 3; ++k) {
    double phase = 2 * M_PI * unitHash(seed * 7 + static_cast<uint64_t>(k));
    n += weights[k] * std::sin(2 * M_PI * frequencies[k] * t + phase);
  }
  n += 0.1 * (2 * unitHash(seed * 1000003ull + static_cast<uint64_t>(frame)) - 1);
  return 1.0 + lantern.flicker * std::clamp(n, -1.0, 1.0);
}

double layerSaturation(const Lantern& lantern, double depth) {
  double f = clampedDepth(lantern, depth) / lantern.distance;
  return std::clamp(1.0 - 1.1 * f, 0.35, 1.0);
}

double layerDimming(const Lantern& lantern, double depth) {
  double f = clampedDepth(lantern, depth) / lantern.distance;
  return std::clamp(1.0 - 0.6 * f, 0.5, 1.0);
}

}  // namespace sp
