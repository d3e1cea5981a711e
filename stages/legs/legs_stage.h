// The legs stage (issue 5): trajectory.json -> motion.json, the final per-frame motion with
// pendulum legs corrected against the actor's same-layer obstacles.
#pragma once

#include <cstddef>
#include <memory>
#include <nlohmann/json.hpp>
#include <string>

#include "pipeline/stage.h"
#include "stages/stage_runs.h"
#include "stages/legs/leg_motion.h"

namespace sp {

inline constexpr const char* kLegsCodeVersion = "legs-21";  // 4: dangling parts, props in the parts; 5: every actor, avoid; 6: planted feet recorded, lifted legs smoothed; 7: anchors held, knee branch kept, soft landings, stance at the friction lean; 8: stance over the lowest point and at the hold reach, minimum-jerk steps, a step lands before its support leaves reach; 9: a toe-down sole rolls about the corner it rests on, feet re-seated at a turn, a folded knee lets go, steps to a key frame's feet; the searches count only the poses they test, not those the leg's last search proved still colliding (poses_proven); 10: the pelvis turns with a slope by half its angle (the torso back), a body that would touch is held up by the least that frees it (bisected); 11: legs-10 and a swing of at least half the leg's half period may go through the joint angles (JointSwing) where that is smoother than its foot's path; 12: a foot that steps along its path onto a falling slope settles onto its rest over the landing time instead of jumping onto it; 13: on a straight slope the stance height is the mean surface under the stride (only a riser or a kink holds the pelvis down to the lower foot); 14: a joint-space swing accelerates at a constant rate to its switch and decelerates after it (the least peak acceleration between its ends), and each swing is faired between its planted frames (least squared second difference, collision-free); 15: a leg swinging into an obstacle from a free pose stops where it touches (an inelastic contact), the search only for a leg the body carried in; 16: a faired frame that would touch is held towards the free pose nearest it (not its own angles), and the planted frame at each end of a swing lets go and takes hold softly (faired with the swing, put back on its hold: the point it rests on keeps its x, the foot may rise); 17: at a turn the grounding's jump (the pelvis's turn with the slope changes sign in the mirrored own frame) and the planted feet's holds ease through the flip instead of jumping; 18: a step landing on the film's last frame (or lifting one frame after its first) is faired, the leg held as at that frame past the film's end; 19: a lower tread ahead past a riser holds the stance down only once a whole sole can stand on it within the friction lean, and only as far as the leg reaches its nearest foothold (legs-17: the lowest point within 12 cm, the scholar crouched down the stairs), and a step's toe comes down 3 cm short of a step's edge ahead (a nose, a riser up to 5 cm) instead of hooking on it; 20: up a high riser (isHighRiser) the pelvis rises as the front foot goes up (liftOverHighRisers), a step lands clear of a rock's side or a high riser's edge or up on the tread, and a step over a high riser lifts the whole foot over its edge; 21: a step up a high riser with the other foot still below is a hop (the body rises as the foot goes over the edge, as far as the leg's limits need; raiseOverRiser), a landing is never moved back behind the hip, a step that would land after a key frame's key steps could begin lands on that key frame's foothold, and a lifted run of up to 1.2 s is faired

std::unique_ptr<Stage> makeLegsStage(StageRunsSource runs = linkedStageRuns);

// The stage's run() (legs_run.cpp): the legs of every actor whose inputs changed, in cast order.
Status runLegsStage(StageContext& ctx);

// The settings the stage runs with (part of its key).
LegMotionSettings legsStageSettings();

// One actor's unit file: its entry of motion.json.
std::string legsUnitPath(const std::string& actor);

// The parts of the key of actor `a`: its trajectory, what of the scene its legs read.
StatusOr<KeyParts> legsActorKeyParts(StageContext& ctx, const nlohmann::json& scene, size_t a);

}  // namespace sp
