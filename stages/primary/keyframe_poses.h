// Turns an actor's (possibly partial) key frames into full configurations for planning, and
// checks that each is a valid pose.
#pragma once

#include <vector>

#include "motion/configuration_validator.h"

namespace sp {

// Full configuration per key frame: the first is full already (rest angles fill any gap); a
// later frame's missing entries keep the previous frame's values.
std::vector<Configuration> resolveKeyFrames(const Actor& actor);

// The validators of an actor facing right and facing left.
struct FacedValidators {
  const ConfigurationValidator* right = nullptr;
  const ConfigurationValidator* left = nullptr;
  const ConfigurationValidator& of(int facing) const { return facing < 0 ? *left : *right; }
};

// Error (bad input) naming the first key frame whose pose is invalid, its time, what it
// touches and where it was written (with the line and a caret from `sceneText`); ok when all
// are valid. A key frame is checked in the facing it arrives with and the one it leaves with
// (`facings`, per key frame): where the puppet turns, the pose must be free both ways.
Status checkKeyFrames(const Actor& actor, const std::vector<Configuration>& poses,
                      const FacedValidators& validators, const std::vector<int>& facings,
                      const std::string& sceneFile, const std::string& sceneText);
// The same for an actor that faces right throughout.
Status checkKeyFrames(const Actor& actor, const std::vector<Configuration>& poses,
                      const ConfigurationValidator& validator, const std::string& sceneFile,
                      const std::string& sceneText);

}  // namespace sp
