#include "stages/legs/ground_stance.h"

#include <algorithm>
#include <cmath>
#include <memory>
#include <optional>

#include "pipeline/kinematics.h"
#include "stages/legs/foot_contact.h"
#include "stages/legs/free_share.h"
#include "stages/legs/ground_surface.h"
#include "motion/collision_world.h"

namespace sp {

namespace {

constexpr double kFootGap = 0.002;  // m: a grounded foot rests this far above the surface (touching is a collision)
constexpr double kTiltCounted = 0.5 * M_PI / 180;  // rad: a pelvis turned by this much or more counts as tilted
constexpr int kBodyBisections = 12;  // halvings of the share of a grounding or easing that keeps the body free

// How far below the pelvis the lowest sole point of the legs at q lies.
double soleDepth(const Puppet& puppet, const Configuration& q) {
  const Kinematics kinematics(puppet);
  const std::vector<Polygon> outlines = kinematics.worldOutlines(q);
  double lowest = q[1];
  for (const Joint& joint : puppet.joints)
    if (joint.pendulum)
      for (const Eigen::Vector2d& p : outlines[static_cast<size_t>(joint.id - 1)]) lowest = std::min(lowest, p.y());
  return q[1] - lowest;
}

// Box average of `values` with radius r (ends use what is there).
std::vector<double> boxAverage(const std::vector<double>& values, int r) {
  const long n = static_cast<long>(values.size());
  std::vector<double> out(values.size());
  for (long i = 0; i < n; ++i) {
    double sum = 0;
    long count = 0;
    for (long j = std::max(0L, i - r); j <= std::min(n - 1, i + r); ++j) sum += values[static_cast<size_t>(j)], ++count;
    out[static_cast<size_t>(i)] = sum / static_cast<double>(count);
  }
  return out;
}

// Running minimum of `values` with radius r.
std::vector<double> erode(const std::vector<double>& values, int r) {
  const long n = static_cast<long>(values.size());
  std::vector<double> out(values.size());
  for (long i = 0; i < n; ++i) {
    double m = values[static_cast<size_t>(i)];
    for (long j = std::max(0L, i - r); j <= std::min(n - 1, i + r); ++j) m = std::min(m, values[static_cast<size_t>(j)]);
    out[static_cast<size_t>(i)] = m;
  }
  return out;
}

// The slope (dy/dx) of the least-squares line through the surface under x - halfWidth ..
// x + halfWidth (samples; those with nothing under them left out); 0 without two samples.
double surfaceSlope(const GroundSurface& surface, double x, double halfWidth, double below) {
  const int samples = 9;
  double sx = 0, sy = 0, sxx = 0, sxy = 0;
  std::optional<double> first;  // heights are taken from the first sample's: level ground is exactly level
  int count = 0;
  for (int i = 0; i < samples; ++i) {
    const double dx = -halfWidth + 2 * halfWidth * i / (samples - 1);
    auto h = surface.heightBelow(x + dx, below);
    if (!h) continue;
    if (!first) first = *h;
    const double dy = *h - *first;
    sx += dx, sy += dy, sxx += dx * dx, sxy += dx * dy, ++count;
  }
  const double d = count * sxx - sx * sx;
  return count >= 2 && d > 1e-12 ? (count * sxy - sx * sy) / d : 0.0;
}

// How a leg of the stance reaches the surface: the hip's height over the pelvis's origin, and
// the sole's middle at most `radius` from the hip (the hold reach: the knee bent by kHoldBend).
struct StanceReach {
  double hipDrop = 0;       // m: how far below the pelvis's origin the hip is
  double radius = 0;        // m: the farthest the sole's middle is held from the hip
  double leanDistance = 0;  // m: how far ahead of (or behind) the hip a foot holds at the friction cone's lean
  double soleHalf = 0;      // m: half the sole, heel to toe (the nearest its middle stands past an edge)
  double height = 0;        // m: the pelvis's height over the surface with the leg at hold reach at the lean (stancePelvisHeight)
  // The pelvis's height over a sole's middle `d` from the hip (horizontally) at full hold reach.
  double heightAt(double d) const { return hipDrop + std::sqrt(std::max(0.0, radius * radius - d * d)); }
};

StanceReach stanceReach(const Puppet& puppet) {
  StanceReach best;
  const double lean = std::atan(std::max(0.0, puppet.contact.friction));
  for (const Joint& thigh : puppet.joints) {
    if (!thigh.pendulum || thigh.parent != 1) continue;
    for (const Joint& shin : puppet.joints)
      if (shin.pendulum && shin.parent == thigh.id) {
        StanceReach r;
        r.hipDrop = -thigh.pivot.y();
        r.radius = holdReach(shin) - kReachMargin;
        r.leanDistance = r.radius * std::sin(lean);
        r.height = r.hipDrop + r.radius * std::cos(lean);
        const Sole sole = soleOfShin(shin);
        r.soleHalf = 0.5 * (sole.toe - sole.heel).norm();
        if (r.height > best.height) best = r;  // the highest-standing leg sets the stance
      }
  }
  return best;
}

// The lowest surface under the stride that holds the pelvis down (the stance is added to it):
// legs-17's lowest point within `span` of x, but for a lower tread past an edge ahead, the way
// the pelvis travels (`travel`: +1 or -1 along x, 0 standing: none ahead). An edge is a riser:
// the surface jumps by over a centimetre between neighbouring samples. Such a tread holds the
// pelvis down only once a whole sole can stand on it within the friction cone's lean (its
// middle half a sole beyond the edge; a step lands at most at the lean), and then only as far
// as the leg reaches that nearest foothold (a step onto it lands as far out as the leg
// reaches). So going down stairs the pelvis stays over the upper tread until a step can land on
// the lower one, and then stands no lower than the reach to it needs. Behind, the trailing foot
// stands where it was planted, anywhere out to the lean: the lowest point, as before
// (`lowestUnder`: the lowest point within `span` of x, as the caller has it).
double footholdFloor(const GroundSurface& surface, double x, double below, double span, int travel,
                     const StanceReach& reach, double stance, double lowestUnder) {
  constexpr double kSampleStep = 0.005;  // m
  constexpr double kEdgeRise = 0.01;     // m: a surface changing by this much between samples has an edge there
  const auto under = surface.heightBelow(x, below);
  if (!under || travel == 0) return lowestUnder;
  bool edged = false;
  double lowest = surface.lowestHeight(x - travel * 0.5 * span, 0.5 * span, below, *under);  // behind: as before
  double previous = *under, edge = -1;  // the distance of the last edge passed ahead (none: -1)
  bool footed = false;                   // whether the tread past it has been counted
  for (double d = kSampleStep; d <= span + 1e-9; d += kSampleStep) {
    const auto h = surface.heightBelow(x + travel * d, below);
    if (!h) continue;
    if (std::fabs(*h - previous) > kEdgeRise) edge = d, footed = false, edged = true;
    previous = *h;
    if (edge < 0) {
      lowest = std::min(lowest, *h);
    } else if (!footed && d >= edge + reach.soleHalf) {
      footed = true;  // its nearest foothold
      if (d <= reach.leanDistance) lowest = std::min(lowest, *h + reach.heightAt(d) - stance);
    }
  }
  return edged ? std::min(lowest, *under) : lowestUnder;
}

// The least rise of the surface within 2 mm that is a riser's edge, m.
constexpr double kRiserEdge = 0.01;

// A high riser up (stages/legs, issue 13): the surface under the pelvis follows the lower
// surface up to the riser (the grounding holds the pelvis down to the lowest point under the
// stride, so that the lower foot still reaches it), and rose onto the tread only once the hip had
// passed the riser by the stride's half width, smoothed: by then the foot on the tread was
// folded to its stop and the other could not swing up over the edge. A puppeteer lifts the
// body as the front foot goes up: here, walking up a riser high enough that a leg on its tread
// under a hip at the lower stance height would fold within kRiserFoldSpare of its folded
// reach, the surface the pelvis follows rises by the riser's height from `from` to `to`
// (along the walk from the riser's edge; a smoothstep), where that is higher than the
// smoothed grounding. Lower risers (stairs) and walks down a riser are left as they are.
// `heights` are the smoothed surface heights under the frames' pelvises (own frame).
void liftOverHighRisers(const Puppet& puppet, const GroundSurface& surface, const std::vector<TimedConfiguration>& frames,
                        const std::vector<char>& hasSurface, const GroundStanceSettings& settings,
                        std::vector<double>& heights) {
  const size_t n = frames.size();
  const double from = settings.riserRiseFrom, to = settings.riserRiseTo;
  if (n < 2 || !(to > from)) return;
  constexpr double kScan = 0.002;     // m between the surface samples searched for an edge
  constexpr double kAfter = 0.2;      // m: frames this far past `to` may still lie under the smoothed rise
  for (size_t i = 0; i < n; ++i) {
    if (!hasSurface[i]) continue;
    const double x = frames[i].q[0], below = frames[i].q[1] - 0.05;
    const double travel = frames[std::min(i + 1, n - 1)].q[0] - frames[i == 0 ? 0 : i - 1].q[0];
    if (std::fabs(travel) < 1e-6) continue;  // standing
    const double d = travel > 0 ? 1 : -1;
    auto h = [&](double at) { return surface.heightOr(at, below, heights[i]); };
    // The edges up (along the walk) the pelvis may be rising over: from `to` + kAfter behind to `from` ahead.
    for (double s = from; s <= to + kAfter; s += kScan) {
      const double edge = x - d * s;
      const double rise = h(edge + d * kScan) - h(edge);
      if (rise <= kRiserEdge) continue;
      const double lower = h(edge - d * kScan), upper = h(edge + 2 * d * kScan);
      const double height = upper - lower;
      if (!isHighRiser(puppet, height)) continue;  // a low riser (a stair)
      const double u = std::clamp((s - from) / (to - from), 0.0, 1.0);
      heights[i] = std::max(heights[i], lower + height * smoothStep01(u));
      s += kScan;  // past this edge
    }
  }
}

}  // namespace

double smoothStep01(double u) {
  u = std::clamp(u, 0.0, 1.0);
  return u * u * (3 - 2 * u);
}

Puppet bodyOnlyPuppet(const Puppet& puppet) {
  Puppet copy = puppet;
  for (Joint& joint : copy.joints)
    if (joint.pendulum) joint.part.outline.clear();
  copy.props.erase(std::remove_if(copy.props.begin(), copy.props.end(),
                                  [&](const ExtraPart& p) { return copy.joint(p.joint).pendulum.has_value(); }),
                   copy.props.end());
  return copy;
}

double walkingPelvisHeight(const Puppet& puppet, double lean) {
  double height = 0;
  for (const Joint& thigh : puppet.joints) {
    if (!thigh.pendulum || thigh.parent != 1) continue;
    for (const Joint& shin : puppet.joints) {
      if (!shin.pendulum || shin.parent != thigh.id) continue;
      const Sole sole = soleOfShin(shin);
      const double reach = shin.pivot.norm() + (0.5 * (sole.heel + sole.toe)).norm();
      height = std::max(height, -thigh.pivot.y() + reach * std::cos(lean));
    }
  }
  return height;
}

bool isHighRiser(const Puppet& puppet, double height) {
  if (height <= kRiserEdge) return false;
  double folded = 0;  // the largest folded reach of the legs
  for (const Joint& shin : puppet.joints)
    if (shin.pendulum && shin.parent != 1) folded = std::max(folded, foldReach(shin));
  return stancePelvisHeight(puppet) - height < folded + kRiserFoldSpare;
}

double stancePelvisHeight(const Puppet& puppet) { return stanceReach(puppet).height; }

std::vector<TimedConfiguration> groundTrajectory(const Puppet& puppet, const NamedPolygons& obstacles,
                                                 const std::vector<TimedConfiguration>& frames,
                                                 const std::vector<KeyFrame>& keys,
                                                 const GroundStanceSettings& settings, GroundStanceStats* stats) {
  std::vector<TimedConfiguration> out = frames;
  const GroundSurface surface(obstacles);
  if (frames.empty() || surface.empty()) return out;
  const size_t n = frames.size();
  const StanceReach reach = stanceReach(puppet);
  const double walking = reach.height;  // stancePelvisHeight
  const double frameTime = n > 1 ? (frames.back().t - frames.front().t) / static_cast<double>(n - 1) : 1.0;
  const int radius = std::max(1, static_cast<int>(std::lround(settings.smoothTime / frameTime)));

  // The key frames' own heights: where one names leg angles, the depth of its soles.
  struct KeyHeight {
    double t, height;
  };
  std::vector<KeyHeight> keyHeights;
  for (const KeyFrame& key : keys) {
    bool namesLegs = false;
    Configuration q = restConfiguration(puppet, 0, 0);
    for (int joint = 7; joint <= 10; ++joint) {
      const auto& angle = key.q[static_cast<size_t>(configIndexOfJoint(joint))];
      if (angle) q[configIndexOfJoint(joint)] = *angle, namesLegs = true;
    }
    if (key.q[2]) q[2] = *key.q[2];
    if (namesLegs) keyHeights.push_back({key.time, soleDepth(puppet, q) + kFootGap});
  }
  auto stanceHeight = [&](double t) {
    double h = walking;
    for (const KeyHeight& k : keyHeights) {
      const double w = 1 - smoothStep01(std::fabs(t - k.t) / settings.keyBlend);
      h += w * (k.height - h);
    }
    return h;
  };

  // The grounded height of every frame and how much of it to take.
  std::vector<double> groundY(n), weight(n, 0.0);
  std::vector<char> hasSurface(n, 0);
  for (size_t i = 0; i < n; ++i) {
    const Configuration& q = frames[i].q;
    const double below = q[1] - 0.05;
    if (!surface.heightBelow(q[0], below)) {
      groundY[i] = q[1] - walking;  // neutral for the smoothing; never taken
      continue;
    }
    hasSurface[i] = 1;
    // The mean under the feet, but no higher over the lowest point there than a foot on it can
    // still hold (a riser or a kink under the stride: the knee of the higher foot bends), a
    // lower tread ahead past a riser counting only once a step can land on it (footholdFloor:
    // legs-17 took the lowest point 12 cm ahead, so down the stairs the pelvis sank to the next
    // tread before any step could land there, and the scholar went down crouched over the upper
    // foot). What a straight slope accounts for of the mean's height over the lowest point is
    // no riser: there both feet stand off the mean alike, and holding the pelvis down to the
    // lower foot would crouch the body on every slope (the knees near their stops going down
    // the bridge).
    const double mean = surface.meanHeight(q[0], settings.footSpan, below, 0.0);
    const double lowest = surface.lowestHeight(q[0], settings.footSpan, below, 0.0);
    const double slope = std::max(0.0, mean - lowest - 2 * surface.chordDeviation(q[0], settings.footSpan, below));
    const double travel = frames[std::min(i + 1, n - 1)].q[0] - frames[i > 0 ? i - 1 : 0].q[0];
    const int direction = travel > 1e-9 ? 1 : travel < -1e-9 ? -1 : 0;  // the way it walks: steps land that way
    const double footholds = footholdFloor(surface, q[0], below, settings.footSpan, direction, reach, walking, lowest);
    groundY[i] = std::min(mean, footholds + settings.lowSlack + slope);
  }
  groundY = boxAverage(boxAverage(groundY, radius), radius);
  liftOverHighRisers(puppet, surface, frames, hasSurface, settings, groundY);
  // `stance: free` from a key frame to the next: no grounding there (the smoothing below then
  // eases it in and out without touching the free frames).
  auto freeAt = [&](double t) {
    bool free = false;
    for (const KeyFrame& key : keys)
      if (key.time <= t + 1e-9) free = key.stance == "free";
    return free;
  };
  auto weightOfHang = [&](double hang) { return 1 - smoothStep01((hang - settings.reachMargin) / settings.reachBand); };
  std::vector<double> hang(n, 0.0);
  for (size_t i = 0; i < n; ++i) {
    if (!hasSurface[i]) continue;
    groundY[i] += stanceHeight(frames[i].t);
    hang[i] = frames[i].q[1] - groundY[i];
    weight[i] = freeAt(frames[i].t) ? 0.0 : weightOfHang(hang[i]);
  }
  // Whether a stretch is a walk is the key frames' to say: a key frame that sets the pelvis
  // height within reach of the surface (margin and band) stands on it, and from it to the next
  // such key frame (before the first and after the last: from the frames' ends) a frame the
  // planner's line holds higher over a dip or rise of the surface (a deck's ramp) walks on it
  // too, unless a frame of that stretch hangs clearly out of reach (over twice the margin and
  // band: the stretch holds a climb or a leap).
  std::vector<std::pair<double, bool>> keyStands;  // (time, stands) of the key frames setting y here
  for (const KeyFrame& key : keys) {
    if (!key.q[1] || key.time < frames.front().t - 1e-9 || key.time > frames.back().t + 1e-9) continue;
    size_t i = 0;
    while (i + 1 < n && frames[i + 1].t <= key.time + 1e-9) ++i;
    keyStands.push_back({key.time, hasSurface[i] && !freeAt(key.time) &&
                                       hang[i] <= settings.reachMargin + settings.reachBand});
  }
  const double outOfReach = 2 * (settings.reachMargin + settings.reachBand);
  // The stretch of a frame: -1 before the first such key frame, k from key frame k to the next.
  auto stretchOf = [&](double t) {
    long k = -1;
    while (k + 1 < static_cast<long>(keyStands.size()) && keyStands[static_cast<size_t>(k + 1)].first <= t + 1e-9) ++k;
    return k;
  };
  std::vector<double> stretchHang(keyStands.size() + 1, 0.0);  // the most a frame of each stretch hangs
  for (size_t i = 0; i < n; ++i)
    if (hasSurface[i]) {
      double& most = stretchHang[static_cast<size_t>(stretchOf(frames[i].t) + 1)];
      most = std::max(most, hang[i]);
    }
  for (size_t i = 0; i < n && !keyStands.empty(); ++i) {
    if (!hasSurface[i] || freeAt(frames[i].t)) continue;
    const long k = stretchOf(frames[i].t);
    if (stretchHang[static_cast<size_t>(k + 1)] > outOfReach) continue;  // a climb or a leap on the way
    const bool stands = k < 0 ? keyStands.front().second
                              : keyStands[static_cast<size_t>(k)].second &&
                                    (static_cast<size_t>(k) + 1 == keyStands.size() || keyStands[static_cast<size_t>(k) + 1].second);
    if (stands) weight[i] = 1;
  }
  // On a slope the pelvis, and the legs hanging from it, turns with the surface under the
  // stride by a share of its angle (uphill its top back, downhill forward), so the hips' line
  // follows the deck and the thighs swing about it rather than both leaning with the slope; the
  // torso turns back by as much, so the upper body keeps its angle, except around a key frame
  // that names the torso's angle (that angle is the pelvis's to the torso), and a key frame
  // that names the pelvis angle keeps it. It fades with the grounding (a climb stays upright).
  const Joint &pelvis = puppet.joint(1), &torso = puppet.joint(2);
  const int torsoIndex = configIndexOfJoint(2);
  std::vector<double> tilt(n, 0.0), counter(n, 1.0);  // the pelvis's turn; the share of it the torso turns back
  for (size_t i = 0; i < n; ++i)
    if (weight[i] > 0)
      tilt[i] = settings.slopeTilt * weight[i] *
                std::atan(surfaceSlope(surface, frames[i].q[0], settings.footSpan, frames[i].q[1] - 0.05));
  tilt = boxAverage(boxAverage(tilt, radius), radius);
  for (size_t i = 0; i < n; ++i) {
    for (const KeyFrame& key : keys) {
      const double fade = smoothStep01(std::fabs(frames[i].t - key.time) / settings.keyBlend);
      if (key.q[2]) tilt[i] *= fade;
      if (key.q[static_cast<size_t>(torsoIndex)]) counter[i] *= fade;
    }
    const Configuration& q = frames[i].q;  // within the pelvis's limits, and the torso's
    double low = pelvis.minAngle - q[2], high = pelvis.maxAngle - q[2];
    if (counter[i] > 1e-9) {
      low = std::max(low, (q[torsoIndex] - torso.maxAngle) / counter[i]);
      high = std::min(high, (q[torsoIndex] - torso.minAngle) / counter[i]);
    }
    tilt[i] = low > high ? 0.0 : std::clamp(tilt[i], low, high);
  }
  // The body above the legs must stay free: where it would touch at the grounded height (a long
  // skirt's hem on a ramp: the hide is rigid) it takes less of the grounding, the most that
  // keeps it free (bisected).
  const CollisionWorld body(obstacles, bodyOnlyPuppet(puppet));
  auto yAt = [&](size_t i, double w) { return frames[i].q[1] + w * (groundY[i] - frames[i].q[1]); };
  auto posed = [&](size_t i, double w) {
    Configuration q = frames[i].q;
    q[1] = yAt(i, w);
    q[2] += tilt[i];
    q[torsoIndex] -= counter[i] * tilt[i];
    return q;
  };
  auto bodyFreeAt = [&](size_t i, double w) { return !body.touches(posed(i, w)); };
  for (size_t i = 0; i < n; ++i) {
    if (weight[i] <= 0 || bodyFreeAt(i, weight[i])) continue;
    weight[i] = lastFreeShare(0.0, weight[i], kBodyBisections, [&](double w) { return bodyFreeAt(i, w); });
    if (stats) ++stats->framesHeldByBody;
  }
  // Smooth the weight without raising it anywhere: a running minimum, then an average.
  weight = boxAverage(erode(weight, radius), radius);
  for (size_t i = 0; i < n; ++i) {
    if (weight[i] <= 0) continue;
    if (!bodyFreeAt(i, weight[i])) continue;  // keep the planner's pose (never seen on the shipped scenes)
    out[i].q = posed(i, weight[i]);
    if (stats) ++stats->framesGrounded;
    if (stats && std::fabs(tilt[i]) >= kTiltCounted) ++stats->framesTilted;
  }
  return out;
}

long easeStanceAcrossTurns(const Puppet& puppet, const std::vector<NamedPolygons>& obstacles,
                           const std::vector<size_t>& segmentOf, const std::vector<TimedConfiguration>& planned,
                           const std::vector<KeyFrame>& keys, double blend, std::vector<TimedConfiguration>& grounded) {
  const size_t n = grounded.size();
  if (n < 2 || !(blend > 0) || planned.size() != n || segmentOf.size() != n) return 0;
  const int torsoIndex = configIndexOfJoint(2);
  const int entries[] = {1, 2, torsoIndex};
  // The share of an entry's easing a frame takes: none at a key frame that names the entry.
  auto keyShare = [&](int d, double t) {
    double share = 1;
    if (d == 1) return share;  // y is the grounding's everywhere
    for (const KeyFrame& key : keys)
      if (key.q[static_cast<size_t>(d)]) share *= smoothStep01(std::fabs(t - key.time) / blend);
    return share;
  };
  std::vector<Configuration> correction(n, Configuration{});
  bool any = false;
  for (size_t b = 1; b < n; ++b) {
    if (segmentOf[b] == segmentOf[b - 1]) continue;
    const double turn = 0.5 * (grounded[b - 1].t + grounded[b].t);
    for (int d : entries) {
      const double jump = (grounded[b].q[d] - planned[b].q[d]) - (grounded[b - 1].q[d] - planned[b - 1].q[d]);
      if (std::fabs(jump) < 1e-12) continue;
      any = true;
      for (size_t i = 0; i < n; ++i) {
        const double u = std::fabs(grounded[i].t - turn) / blend;
        if (u >= 1) continue;
        const double w = 1 - smoothStep01(u);
        correction[i][d] += (i < b ? 0.5 : -0.5) * jump * w * keyShare(d, grounded[i].t);
      }
    }
  }
  if (!any) return 0;
  std::vector<std::unique_ptr<CollisionWorld>> bodies;
  const Puppet body = bodyOnlyPuppet(puppet);
  for (const NamedPolygons& o : obstacles) bodies.push_back(std::make_unique<CollisionWorld>(o, body));
  long changed = 0;
  for (size_t i = 0; i < n; ++i) {
    if (std::all_of(correction[i].begin(), correction[i].end(), [](double c) { return std::fabs(c) < 1e-12; })) continue;
    const CollisionWorld& world = *bodies[std::min(segmentOf[i], bodies.size() - 1)];
    auto eased = [&](double share) {
      Configuration q = grounded[i].q;
      for (size_t d = 0; d < q.size(); ++d) q[d] += share * correction[i][d];
      return q;
    };
    // The most of the easing that keeps the body free.
    const double share = !world.touches(eased(1))
                             ? 1.0
                             : lastFreeShare(0.0, 1.0, kBodyBisections, [&](double s) { return !world.touches(eased(s)); });
    grounded[i].q = eased(share);
    ++changed;
  }
  return changed;
}

}  // namespace sp
