#include "motion/seeded_sampler.h"

#include <mutex>

#include <ompl/base/spaces/RealVectorStateSpace.h>
#include <ompl/util/Console.h>
#include <ompl/util/RandomNumbers.h>

namespace sp {

namespace {

// OMPL's uniform sampler for real vectors, with its RNG set to a chosen seed.
class SeededRealVectorSampler : public ompl::base::RealVectorStateSampler {
 public:
  SeededRealVectorSampler(const ompl::base::StateSpace* space, std::uint32_t seed)
      : RealVectorStateSampler(space) {
    rng_.setLocalSeed(seed);
  }
};

std::uint64_t splitMix64(std::uint64_t x) {
  x += 0x9e3779b97f4a7c15ULL;
  x = (x ^ (x >> 30)) * 0xbf58476d1ce4e5b9ULL;
  x = (x ^ (x >> 27)) * 0x94d049bb133111ebULL;
  return x ^ (x >> 31);
}

}  // namespace

void prepareOmpl() {
  static std::once_flag once;
  std::call_once(once, [] {
    ompl::msg::setLogLevel(ompl::msg::LOG_NONE);
    ompl::RNG::setSeed(20000401u);  // any fixed value; per-phase streams use explicit seeds
  });
}

void useSeededSampler(const ompl::base::StateSpacePtr& space, std::uint32_t seed) {
  space->setStateSamplerAllocator([seed](const ompl::base::StateSpace* s) -> ompl::base::StateSamplerPtr {
    return std::make_shared<SeededRealVectorSampler>(s, seed);
  });
}

std::uint32_t deriveSeed(unsigned long long sceneSeed, int phase, int attempt) {
  std::uint64_t h = splitMix64(sceneSeed);
  h = splitMix64(h ^ static_cast<std::uint64_t>(phase) * 0x100000001b3ULL);
  h = splitMix64(h ^ (static_cast<std::uint64_t>(attempt) + 0x51ULL));
  auto seed = static_cast<std::uint32_t>(h ^ (h >> 32));
  return seed == 0 ? 1u : seed;
}

}  // namespace sp
