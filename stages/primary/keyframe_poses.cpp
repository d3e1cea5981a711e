#include "stages/primary/keyframe_poses.h"

#include <sstream>

#include "motion/facing.h"
#include "pipeline/diagnostic.h"

namespace sp {

std::vector<Configuration> resolveKeyFrames(const Actor& actor) {
  std::vector<Configuration> poses;
  Configuration previous = restConfiguration(actor.puppet, 0, 0);
  for (auto& k : actor.keyframes) {
    Configuration q = previous;
    for (size_t i = 0; i < q.size(); ++i)
      if (k.q[i]) q[i] = *k.q[i];
    poses.push_back(q);
    previous = q;
  }
  return poses;
}

Status checkKeyFrames(const Actor& actor, const std::vector<Configuration>& poses,
                      const ConfigurationValidator& validator, const std::string& sceneFile,
                      const std::string& sceneText) {
  return checkKeyFrames(actor, poses, FacedValidators{&validator, &validator},
                        std::vector<int>(poses.size(), 1), sceneFile, sceneText);
}

Status checkKeyFrames(const Actor& actor, const std::vector<Configuration>& poses,
                      const FacedValidators& validators, const std::vector<int>& facings,
                      const std::string& sceneFile, const std::string& sceneText) {
  for (size_t i = 0; i < poses.size(); ++i) {
    const int leaving = i < facings.size() ? facings[i] : 1;
    const int arriving = i > 0 && i - 1 < facings.size() ? facings[i - 1] : leaving;
    std::string why = validators.of(arriving).explain(poses[i]);
    int facing = arriving;
    if (why.empty() && leaving != arriving) why = validators.of(leaving).explain(poses[i]), facing = leaving;
    if (why.empty()) continue;
    const KeyFrame& k = actor.keyframes[i];
    std::ostringstream m;
    m << "key frame " << i + 1 << " of actor '" << actor.name << "' (t = " << k.time << " s, x = " << poses[i][0]
      << ", y = " << poses[i][1] << ") is not a valid pose";
    if (leaving != arriving) m << " for the turn (the puppet is flipped here)";
    if (leaving != arriving || facing < 0) m << " facing " << facingName(facing);
    m << ": " << why << "; move it (for example raise y) or turn the joints clear";
    if (leaving != arriving) m << ", or turn at another key frame (its `facing`)";
    SourceLocation where = k.where.empty() ? SourceLocation{sceneFile, 0, 0} : parseLocation(k.where);
    return Status::badInput(formatDiagnostic(where, m.str(), sceneText));
  }
  return Status::ok();
}

}  // namespace sp
