#pragma once
// Ground truth for evaluation only: area-weighted uniform samples of the target surface.
// Planning code must never read these.
#include <cstdint>

#include "mapnbv/sim/mesh.h"
#include "mapnbv/sim/ray_caster.h"

namespace mapnbv {

// `count` points, uniform over the surface area, deterministic for `seed`.
PointCloud sampleSurface(const TriangleMesh& mesh, int count, std::uint64_t seed);

// Keep only samples reachable from outside: a sample is exterior when at least one of
// `directions` rays (a fixed Fibonacci sphere) leaves it without hitting `target_only` geometry.
// Removes faces buried inside other parts (real models overlap parts), which no camera can see.
PointCloud keepExteriorSamples(const PointCloud& samples, const RayCaster& target_only,
                               int directions, float escape_distance);

}  // namespace mapnbv
