// The optics of a shadow play as plain functions: where a point at some depth throws its
// shadow, how wide the penumbra is, how bright the lantern burns in a given frame.
#pragma once

#include <Eigen/Core>

#include "pipeline/scene_model.h"

namespace sp {

// Magnification D/(D-d) of a shadow thrown by something at depth d, lantern at distance D.
double shadowMagnification(const Lantern& lantern, double depth);
// Width of the penumbra on the screen, lanternSize * d / (D - d), m.
double penumbraWidth(const Lantern& lantern, double depth);
// Gaussian sigma that stands for that penumbra: the variance of a disc lantern's shadow
// edge, width / 4 (its 2 %..98 % rise is then about the penumbra width).
double penumbraSigma(const Lantern& lantern, double depth);
// Where a point at `depth` lands on the screen: scaled by the magnification about the
// lantern's projection.
Eigen::Vector2d screenFromLayer(const Lantern& lantern, double depth, const Eigen::Vector2d& world);
// Pixels per metre of the output image (horizontal).
double pixelsPerMetre(const Screen& screen);
// Brightness factor of the flame in `frame`: 1 + flicker * n, n a smooth deterministic
// noise in [-1, 1] from the frame number, frame rate and seed.
double lanternIntensity(const Lantern& lantern, double fps, long frame, unsigned long long seed);
// Saturation kept by a layer at `depth` (1 on the screen, less deeper).
double layerSaturation(const Lantern& lantern, double depth);
// Brightness of the light through a layer at `depth` relative to the screen (1 on it).
double layerDimming(const Lantern& lantern, double depth);

}  // namespace sp
