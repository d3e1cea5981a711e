#include "stages/primary/puppet_validity.h"

#include <algorithm>
#include <cmath>
#include <cstring>
#include <limits>

#include <Eigen/Geometry>
#include <ompl/base/spaces/RealVectorStateSpace.h>

namespace sp {

namespace ob = ompl::base;

namespace {

// A part is left untested only where its clearance exceeds its possible travel by this much, so it
// is then this far from every obstacle and the full test (which finds a contact only between
// triangles that overlap) could not have found one; the margin dwarfs any rounding.
constexpr double kMargin = 1e-5;

// More remembered states than this and the memory starts again (only speed depends on it).
constexpr size_t kMaxKnown = 1u << 14;

const double* valuesOf(const ob::State* s) { return s->as<ob::RealVectorStateSpace::StateType>()->values; }

Configuration toConfiguration(const ob::State* s) {
  Configuration q{};
  const double* v = valuesOf(s);
  for (int i = 0; i < kDof; ++i) q[static_cast<size_t>(i)] = v[i];
  return q;
}

}  // namespace

WorkspaceReach::WorkspaceReach(const Puppet& puppet) {
  for (auto& joint : puppet.joints) {
    double radius = 0;
    for (auto& p : joint.part.outline) radius = std::max(radius, p.norm());
    for (const ExtraPart& prop : puppet.props)  // a prop reaches as far as the part holding it
      if (prop.joint == joint.id)
        for (auto& p : prop.part.outline)
          radius = std::max(radius, (prop.at + Eigen::Rotation2Dd(prop.angle) * p).norm());
    Chain chain;
    double offset = 0;  // from the current ancestor's pivot down to this part's pivot
    for (const Joint* k = &joint;;) {
      chain.push_back({configIndexOfJoint(k->id), offset + radius});
      if (k->parent == 0) break;
      offset += k->pivot.norm();
      k = &puppet.joint(k->parent);
    }
    chains_.push_back(std::move(chain));
  }
}

double WorkspaceReach::partBound(size_t part, const double* a, const double* b) const {
  const double dx = a[0] - b[0], dy = a[1] - b[1];
  double sweep = std::sqrt(dx * dx + dy * dy);
  for (auto& [dim, reach] : chains_[part]) sweep += reach * std::abs(a[dim] - b[dim]);
  return sweep;
}

bool WorkspaceReach::partMovesWith(size_t part, int dim) const {
  if (dim == 0 || dim == 1) return true;
  for (auto& link : chains_[part])
    if (link.first == dim) return true;
  return false;
}

double WorkspaceReach::bound(const double* a, const double* b) const {
  const double body = std::hypot(a[0] - b[0], a[1] - b[1]);
  double worst = 0;
  for (auto& chain : chains_) {
    double sweep = 0;
    for (auto& [dim, reach] : chain) sweep += reach * std::abs(a[dim] - b[dim]);
    worst = std::max(worst, sweep);
  }
  return body + worst;
}

std::array<double, kDof> WorkspaceReach::weights() const {
  std::array<double, kDof> w{};
  w[0] = w[1] = 1;
  for (auto& chain : chains_)
    for (auto& [dim, reach] : chain) w[static_cast<size_t>(dim)] = std::max(w[static_cast<size_t>(dim)], reach);
  return w;
}

size_t PuppetValidity::KeyHash::operator()(const Configuration& q) const {
  std::uint64_t h = 0x9e3779b97f4a7c15ULL;
  for (double v : q) {
    std::uint64_t bits;
    std::memcpy(&bits, &v, sizeof bits);
    h ^= bits + 0x9e3779b97f4a7c15ULL + (h << 6) + (h >> 2);
  }
  return static_cast<size_t>(h ^ (h >> 29));
}

PuppetValidity::PuppetValidity(const ob::SpaceInformation* si, const ConfigurationValidator& validator)
    : space_(si->getStateSpace()), validator_(validator), reach_(validator.world().kinematics().puppet()) {
  for (auto& joint : validator.world().kinematics().puppet().joints) {
    order_.push_back(partJoint_.size());
    partJoint_.push_back(static_cast<size_t>(joint.id - 1));
  }
  late_.assign(partJoint_.size(), false);
  for (auto& a : anchors_) a.reserve(32);
}

void PuppetValidity::testLast(const std::vector<int>& dims) {
  std::vector<size_t> early, late;
  for (size_t p = 0; p < partJoint_.size(); ++p) {
    late_[p] = false;
    for (int d : dims) late_[p] = late_[p] || reach_.partMovesWith(p, d);
    (late_[p] ? late : early).push_back(p);
  }
  order_ = early;
  order_.insert(order_.end(), late.begin(), late.end());
}

PuppetValidity::~PuppetValidity() {
  if (test_) space_->freeState(test_);
}

void PuppetValidity::remember(const Configuration& q, const Clearances& c) {
  if (known_.size() >= kMaxKnown) known_.clear();
  known_.emplace(q, c);
}

bool PuppetValidity::checkAt(const Configuration& q, double t, Clearances& out) {
  failedPart_ = -1;
  if (!validator_.withinLimits(q)) return false;
  const CollisionWorld& world = validator_.world();
  std::array<Frame2, kJointCount> frames;
  bool framed = false;
  out.fill(std::numeric_limits<double>::infinity());
  for (size_t p : order_) {
    double proven = -std::numeric_limits<double>::infinity();
    for (const Anchor& a : anchors_[p]) proven = std::max(proven, a.clearance - std::abs(t - a.t) * sweep_[p]);
    if (proven > kMargin) {
      out[p] = proven;
      ++partsCertified;
      continue;
    }
    if (!framed) {
      frames = world.partFrames(q);
      framed = true;
    }
    ++partTests;
    const double c = world.partClearance(p, frames[partJoint_[p]]);
    if (c < 0) {
      failedPart_ = static_cast<int>(p);
      return false;
    }
    out[p] = c;
    anchors_[p].push_back({t, c});
  }
  return true;
}

bool PuppetValidity::validState(const ob::State* s) {
  ++checks;
  const Configuration q = toConfiguration(s);
  if (known_.count(q)) return true;
  for (auto& a : anchors_) a.clear();
  Clearances c;
  if (!checkAt(q, 0, c)) return false;
  remember(q, c);
  return true;
}

bool PuppetValidity::validMotion(const ob::State* s1, const ob::State* s2) {
  const double* a = valuesOf(s1);
  const double* b = valuesOf(s2);
  for (size_t p = 0; p < partJoint_.size(); ++p) {
    sweep_[p] = reach_.partBound(p, a, b);
    anchors_[p].clear();
  }
  const Configuration q1 = toConfiguration(s1);
  if (auto it = known_.find(q1); it != known_.end())
    for (size_t p = 0; p < partJoint_.size(); ++p) anchors_[p].push_back({0.0, it->second[p]});

  // The end state first, as DiscreteMotionValidator.
  ++checks;
  refusedAtEnd_ = false;
  const Configuration q2 = toConfiguration(s2);
  if (auto it = known_.find(q2); it != known_.end()) {
    for (size_t p = 0; p < partJoint_.size(); ++p) anchors_[p].push_back({1.0, it->second[p]});
  } else {
    Clearances c;
    if (!checkAt(q2, 1.0, c)) {
      refusedAtEnd_ = true;
      return false;
    }
    remember(q2, c);
  }

  // Then the states between, halving the intervals breadth first, as DiscreteMotionValidator.
  const int nd = static_cast<int>(space_->validSegmentCount(s1, s2));
  if (nd < 2) return true;
  if (!test_) test_ = space_->allocState();
  queue_.assign(1, {1, nd - 1});
  Clearances c;
  for (size_t head = 0; head < queue_.size(); ++head) {
    const auto [first, last] = queue_[head];
    const int mid = (first + last) / 2;
    const double t = static_cast<double>(mid) / static_cast<double>(nd);
    space_->interpolate(s1, s2, t, test_);
    ++checks;
    if (!checkAt(toConfiguration(test_), t, c)) return false;
    if (first < mid) queue_.emplace_back(first, mid - 1);
    if (last > mid) queue_.emplace_back(mid + 1, last);
  }
  return true;
}

bool PuppetMotionValidator::checkMotion(const ob::State* s1, const ob::State* s2) const {
  const bool ok = validity_->validMotion(s1, s2);
  (ok ? valid_ : invalid_)++;
  return ok;
}

bool PuppetMotionValidator::checkMotion(const ob::State* s1, const ob::State* s2,
                                        std::pair<ob::State*, double>& lastValid) const {
  // DiscreteMotionValidator's, state for state.
  const ob::StateSpace* space = si_->getStateSpace().get();
  bool result = true;
  const int nd = static_cast<int>(space->validSegmentCount(s1, s2));
  if (nd > 1) {
    ob::State* test = si_->allocState();
    for (int j = 1; j < nd; ++j) {
      space->interpolate(s1, s2, static_cast<double>(j) / nd, test);
      if (!si_->isValid(test)) {
        lastValid.second = static_cast<double>(j - 1) / nd;
        if (lastValid.first != nullptr) space->interpolate(s1, s2, lastValid.second, lastValid.first);
        result = false;
        break;
      }
    }
    si_->freeState(test);
  }
  if (result && !si_->isValid(s2)) {
    lastValid.second = static_cast<double>(nd - 1) / nd;
    if (lastValid.first != nullptr) space->interpolate(s1, s2, lastValid.second, lastValid.first);
    result = false;
  }
  (result ? valid_ : invalid_)++;
  return result;
}

std::shared_ptr<PuppetValidity> usePuppetValidity(const ob::SpaceInformationPtr& si,
                                                  const ConfigurationValidator& validator) {
  auto validity = std::make_shared<PuppetValidity>(si.get(), validator);
  si->setStateValidityChecker(std::make_shared<PuppetStateChecker>(si, validity));
  si->setMotionValidator(std::make_shared<PuppetMotionValidator>(si, validity));
  return validity;
}

}  // namespace sp
