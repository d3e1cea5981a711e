// Deterministic OMPL sampling: every sampler of a state space draws from an RNG with an
// explicit seed, so a phase plans the same whatever ran before it in the process.
#pragma once

#include <cstdint>

#include <ompl/base/StateSpace.h>

namespace sp {

// Makes OMPL quiet (library code never prints) and fixes its global seed once per process,
// before any OMPL RNG exists; safe to call many times.
void prepareOmpl();

// Samplers allocated from `space` from now on are uniform samplers seeded with `seed`.
void useSeededSampler(const ompl::base::StateSpacePtr& space, std::uint32_t seed);

// A stable seed from (scene seed, phase, attempt), via SplitMix64; never 0.
std::uint32_t deriveSeed(unsigned long long sceneSeed, int phase, int attempt);

}  // namespace sp
