#pragma once
// Export of a roadmap as OMPL PlannerData, stored with ompl::base::PlannerDataStorage (a Boost
// binary archive), so OMPL's PRM, PRMstar, LazyPRM and LazyPRMstar can start from it through
// their PlannerData constructors. Layout and how to load it: docs/FORMAT.md, "OMPL export".
// OMPL headers stay in the .cpp.
//
// - One PlannerData vertex per roadmap vertex, in id order (PlannerData index = vertex id), its
//   tag the vertex type (0 lattice ... 4 quality).
// - Every undirected edge twice, u -> v and v -> u, as OMPL's own undirected roadmaps export
//   (PRM::getPlannerData), each with its real L1 length as the weight (PlannerData::addEdge
//   would default it to 1): PlannerData::numEdges() is 2 E.
// - The states belong to bolt::makeJointStateSpace(g.metric(), lower, upper, names)
//   (omplbridge/ompl_space.hpp): without names and continuous columns (maps) the L1 real vector
//   space of dimension d, else the compound "joints" of SO2 (continuous joints) and
//   one-dimensional real vector components named after the joints. PlannerDataStorage checks
//   only the space's signature when loading (its kind and dimension; a compound's components in
//   order), so any space of that shape loads the file; the bounds are not in it (they are in the
//   roadmap file, /roadmap/lower and /roadmap/upper).
#include <string>
#include <vector>

#include "bolt/graph/roadmap.hpp"
#include "bolt/util/status.hpp"

namespace bolt
{
/// Writes `g` to `path` crash-safely (temp file, fsync, rename). `lower` / `upper`: the space's
/// bounds (both empty when unknown); when given, every vertex must lie inside them, else the
/// error names `path` and the field "/roadmap/vertices". I/O errors name the field "file".
/// `names`: empty, or one joint name per column (a compound space; it needs the bounds, else
/// the error names "/roadmap/lower"); a roadmap with continuous columns is always written in
/// the compound space.
Status writePlannerDataFile(const std::string &path, const Roadmap &g, const std::vector<double> &lower,
                            const std::vector<double> &upper, const std::vector<std::string> &names = {});
}  // namespace bolt
