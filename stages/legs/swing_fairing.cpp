#include "stages/legs/swing_fairing.h"

#include <Eigen/Cholesky>
#include <Eigen/Core>
#include <algorithm>

#include "stages/legs/free_share.h"

namespace sp {

std::vector<double> leastAccelerationFill(const std::vector<double>& values, const std::vector<char>& fixed,
                                          const std::vector<double>& pull) {
  const size_t n = values.size();
  std::vector<int> unknown(n, -1);
  int m = 0;
  for (size_t k = 0; k < n; ++k)
    if (!fixed[k]) unknown[k] = m++;
  std::vector<double> out = values;
  if (m == 0) return out;
  Eigen::MatrixXd normal = Eigen::MatrixXd::Zero(m, m);
  Eigen::VectorXd rhs = Eigen::VectorXd::Zero(m);
  // Each second difference x[k-1] - 2 x[k] + x[k+1]: its free terms into the normal equations,
  // its fixed ones onto the right-hand side.
  for (size_t k = 1; k + 1 < n; ++k) {
    const size_t at[3] = {k - 1, k, k + 1};
    const double w[3] = {1, -2, 1};
    double known = 0;
    for (int a = 0; a < 3; ++a)
      if (unknown[at[a]] < 0) known += w[a] * values[at[a]];
    for (int a = 0; a < 3; ++a) {
      const int i = unknown[at[a]];
      if (i < 0) continue;
      rhs[i] -= w[a] * known;
      for (int b = 0; b < 3; ++b) {
        const int j = unknown[at[b]];
        if (j >= 0) normal(i, j) += w[a] * w[b];
      }
    }
  }
  for (size_t k = 0; k < n; ++k) {
    const int i = unknown[k];
    if (i < 0) continue;
    normal(i, i) += pull[k];
    rhs[i] += pull[k] * values[k];
  }
  const Eigen::VectorXd x = normal.ldlt().solve(rhs);
  for (size_t k = 0; k < n; ++k)
    if (unknown[k] >= 0) out[k] = x[unknown[k]];
  return out;
}

long fairSwings(const std::vector<FairedLeg>& legs, const std::vector<int>& plantedFeet, const std::vector<int>& keep,
                const SwingFairingSettings& settings,
                const std::function<bool(size_t leg, size_t frame, const Configuration& q)>& isFree,
                std::vector<TimedConfiguration>& frames,
                const std::function<bool(size_t leg, size_t frame, Configuration& q)>& release) {
  const size_t n = frames.size();
  if (n < 3 || plantedFeet.size() != n || !(settings.pull > 0) || settings.heldSides < 1) return 0;
  const size_t sides = static_cast<size_t>(settings.heldSides);
  long changed = 0;
  for (size_t l = 0; l < legs.size(); ++l) {
    const int ti = legs[l].thighIndex, si = legs[l].shinIndex;
    auto lifted = [&](size_t i) { return (plantedFeet[i] & (1 << l)) == 0; };
    for (size_t i = 0; i < n;) {
      if (!lifted(i)) {
        ++i;
        continue;
      }
      const size_t run0 = i;
      while (i < n && lifted(i)) ++i;
      const size_t run1 = i;  // lifted over [run0, run1)
      // The window: `sides` planted frames on each side. Past either end of the film the leg
      // is held as at the film's first or last frame (the puppet stands there before and after
      // it), so that a step that lands on the last frame is faired too; a run that starts or
      // ends the film (a foot lifted at the first or last frame) is not.
      if (run0 < 1 || run1 >= n || frames[run1 - 1].t - frames[run0].t > settings.longest + 1e-9) continue;
      const long lo = static_cast<long>(run0) - static_cast<long>(sides), hi = static_cast<long>(run1 + sides);
      auto frameOf = [&](long k) { return static_cast<size_t>(std::clamp<long>(k, 0, static_cast<long>(n) - 1)); };
      bool plantedAround = true;
      for (long k = lo; k < hi; ++k)
        if ((k < static_cast<long>(run0) || k >= static_cast<long>(run1)) && lifted(frameOf(k))) plantedAround = false;
      if (!plantedAround) continue;
      const double dt = (frames[run1].t - frames[run0 - 1].t) / static_cast<double>(run1 - run0 + 1);
      const size_t w = static_cast<size_t>(hi - lo);
      std::vector<double> thigh(w), shin(w), weight(w, settings.pull * dt * dt * dt * dt);
      std::vector<char> fixed(w, 0);
      for (long k = lo; k < hi; ++k) {
        const size_t j = static_cast<size_t>(k - lo), f = frameOf(k);
        thigh[j] = frames[f].q[ti], shin[j] = frames[f].q[si];
        fixed[j] = k < static_cast<long>(run0) || k >= static_cast<long>(run1) || (f < keep.size() && (keep[f] & (1 << l)) != 0);
      }
      auto at = [&](size_t k) { return static_cast<size_t>(static_cast<long>(k) - lo); };  // a frame's place in the window
      auto pose = [&](size_t k, double t, double s) {
        Configuration q = frames[k].q;
        q[ti] = t, q[si] = s;
        return q;
      };
      // The planted frame at each end of the swing lets go (and takes hold) softly: it is faired
      // with the swing, pulled to its own angles by releasePull, then put back on its hold
      // (release: the point it rests on keeps its place, the foot may only rise), where that pose
      // is free; the swing is then faired between those frames.
      std::vector<size_t> released;
      if (settings.releasePull > 0 && release) {
        std::vector<double> pull = weight;
        std::vector<char> loose = fixed;
        std::vector<size_t> ends;
        for (size_t k : {run0 - 1, run1})
          if (!(k < keep.size() && (keep[k] & (1 << l)) != 0))
            ends.push_back(k), loose[at(k)] = 0, pull[at(k)] = settings.releasePull * dt * dt * dt * dt;
        const std::vector<double> rt = leastAccelerationFill(thigh, loose, pull);
        const std::vector<double> rs = leastAccelerationFill(shin, loose, pull);
        for (size_t k : ends) {
          Configuration q = pose(k, rt[at(k)], rs[at(k)]);
          if (!release(l, k, q) || !isFree(l, k, q)) continue;
          thigh[at(k)] = q[ti], shin[at(k)] = q[si];
          released.push_back(k);
        }
      }
      // A faired frame that would touch an obstacle is held harder, round by round, towards the
      // free pose nearest it on the way back to its own (free) angles (bisected): the fairing bends
      // around the obstacle, just clear of it, instead of being pulled back onto the frame's own
      // angles, whose kinks at lift-off and landing are what it takes out.
      std::vector<double> targetThigh = thigh, targetShin = shin;
      std::vector<double> ft, fs;
      for (int round = 0; round <= settings.holdRounds; ++round) {
        ft = leastAccelerationFill(targetThigh, fixed, weight);
        fs = leastAccelerationFill(targetShin, fixed, weight);
        bool touching = false;
        for (size_t k = run0; k < run1; ++k) {
          const size_t j = at(k);
          if (isFree(l, k, pose(k, ft[j], fs[j]))) continue;
          touching = true;
          weight[j] *= settings.harder;
          // Shares of the way from the faired pose (touching) back to the frame's own (free).
          const double free = lastFreeShare(1.0, 0.0, settings.clearBisections, [&](double share) {
            return isFree(l, k, pose(k, ft[j] + share * (thigh[j] - ft[j]), fs[j] + share * (shin[j] - fs[j])));
          });
          const double back = std::min(1.0, free + settings.clearMargin);
          targetThigh[j] = ft[j] + back * (thigh[j] - ft[j]);
          targetShin[j] = fs[j] + back * (shin[j] - fs[j]);
        }
        if (!touching) break;
      }
      for (int share = settings.shares; share > 0; --share) {
        const double f = static_cast<double>(share) / settings.shares;
        auto blend = [&](size_t k, int d, const std::vector<double>& to) {
          return frames[k].q[d] + f * (to[at(k)] - frames[k].q[d]);
        };
        bool free = true;
        for (size_t k = run0; k < run1 && free; ++k) free = isFree(l, k, pose(k, blend(k, ti, ft), blend(k, si, fs)));
        if (!free) continue;
        for (size_t k = run0; k < run1; ++k) {
          const double t = blend(k, ti, ft), s = blend(k, si, fs);
          if (t != frames[k].q[ti] || s != frames[k].q[si]) ++changed;
          frames[k].q[ti] = t, frames[k].q[si] = s;
        }
        for (size_t k : released) {  // the ends let go softly only where the swing is faired onto them
          if (thigh[at(k)] != frames[k].q[ti] || shin[at(k)] != frames[k].q[si]) ++changed;
          frames[k].q[ti] = thigh[at(k)], frames[k].q[si] = shin[at(k)];
        }
        break;
      }
    }
  }
  return changed;
}

}  // namespace sp
