#pragma once
// OMPL's own SPARStwo (the real library), run on a Bolt c-space with the same Delta, delta,
// t, M, clearance and motion checks, for the benchmark. OMPL headers stay in the .cpp.
// OMPL seeds its RNG once per process (ompl::RNG::setSeed), so these runs are not
// reproducible per seed; the benchmark says so.
#include <cstdint>

#include "bolt/graph/roadmap.hpp"
#include "bolt/space/cspace.hpp"

namespace bolt
{
struct OmplSpars2Options
{
    double sparseDeltaFraction = 0.1;  ///< Delta / CSpace::maximumExtent (as Bolt's)
    double denseDeltaFraction = 0.01;  ///< delta / CSpace::maximumExtent
    double stretch = 3.0;
    unsigned maxFailures = 15000;
    double timeCapSeconds = 60.0;  ///< wall time cap
};

struct OmplSpars2Result
{
    bool terminated = false;  ///< reached M consecutive failures before the cap
    double seconds = 0;
    Roadmap roadmap{1};  ///< its guards and edges (undirected, each once)
};

OmplSpars2Result runOmplSpars2(const CSpace &space, const OmplSpars2Options &options);
}  // namespace bolt
