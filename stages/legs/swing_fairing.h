// The frames of a lifted leg faired between the frames where its foot is planted (issue 13).
// A planted leg's angles are fixed by its hip and its hold, so where a swing starts and ends
// the joint's rate has to turn from the stance's; the least-squares fill spreads that turn over
// the swing's frames instead of leaving it at the frame of lift-off or of landing.
#pragma once

#include <cstddef>
#include <functional>
#include <vector>

#include "motion/timed_path.h"

namespace sp {

// The values that minimise the sum of squared second differences of the sequence plus
// sum_k pull[k] (x[k] - values[k])^2, the entries with fixed[k] kept as they are. `values`,
// `fixed` and `pull` have the same size. Deterministic (a dense LDLT solve of the normal equations).
std::vector<double> leastAccelerationFill(const std::vector<double>& values, const std::vector<char>& fixed,
                                          const std::vector<double>& pull);

struct SwingFairingSettings {
  double pull = 3000;     // 1/s^4: how hard a lifted frame is pulled towards its own angles (times the frame interval^4)
  double longest = 1.2;   // s: a lifted run longer than this (a free pendulum, a climb) is not faired (a hop up a high riser is faired)
  int heldSides = 2;      // planted frames held on each side of a swing (its end angles and rates)
  int holdRounds = 20;    // rounds of holding a frame that touches an obstacle harder
  double harder = 10;     // how much harder each round holds it
  int shares = 8;         // if still touching, the fairing is blended in, in eighths, down to none
  int clearBisections = 12;   // a touching frame is held towards the free pose nearest it on the way to its own (bisected so often; 0: its own)
  double clearMargin = 0.1;   // ... that far (a share of the way) further towards its own
  double releasePull = 4e5;   // 1/s^4 (times the frame interval^4): the swing's end frames are faired too, pulled this hard to their own angles, then put back on their holds (0: held as they are)
};

// One leg as the configuration holds it.
struct FairedLeg {
  int thighIndex = 0, shinIndex = 0;  // configuration indices of its thigh and shin angles
};

// Fairs the legs of `frames` (uniformly spaced, in time order). For each leg, a run of frames
// where its foot is lifted (bit l of plantedFeet[i] clear), with `heldSides` planted frames on
// each side, no longer than `longest`, takes the thigh and shin angles of least squared second
// difference with the planted frames held (a planted leg's angles are the stance's) and each
// lifted frame pulled towards its own angles by `pull`. A frame whose bit l is set in `keep`
// (a key frame naming the leg's angles) is held too. A lifted frame whose faired leg would not
// be free (isFree(l, i, q) false) is held harder, round by round, towards the free pose nearest
// it on the way back to its own angles, so that the fairing bends smoothly around it, just
// clear; if some frame still touches, the fairing is blended in by the largest share that
// leaves every frame of the run free, none at all if no share does.
// The held frame at each end of the run (where no key frame keeps it) is faired first with the
// swing, pulled to its own angles by releasePull, then `release` puts that pose back on its
// foot's hold (false: none); a free one is kept for the swing's fairing (a foot that lets go and
// lands softly). The frames' own angles must be free. Returns the leg-frames changed.
long fairSwings(const std::vector<FairedLeg>& legs, const std::vector<int>& plantedFeet, const std::vector<int>& keep,
                const SwingFairingSettings& settings,
                const std::function<bool(size_t leg, size_t frame, const Configuration& q)>& isFree,
                std::vector<TimedConfiguration>& frames,
                const std::function<bool(size_t leg, size_t frame, Configuration& q)>& release = {});

}  // namespace sp
