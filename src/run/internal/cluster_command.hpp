#pragma once
// `bolt build` over ranks (README "Running on a cluster"): the start-up handshake, the worker
// ranks' side, and the cluster part of the build's JSON.
#include <ostream>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "bolt/run/commands.hpp"
#include "bolt/spanner/cluster.hpp"
#include "bolt/util/peers.hpp"
#include "bolt/util/status.hpp"

namespace bolt::detail
{
/// Rank 0: waits (at most timeout seconds) for every worker's kTagHello; an error, naming the
/// rank, when one failed its set-up, sees another build (identity), or does not report in time.
/// threads: each worker's thread count, index r - 1 for rank r.
Status collectHellos(Peers &peers, const std::string &identity, double timeout, std::vector<unsigned> &threads);

/// A worker rank's `bolt build`: sets up as rank 0 does, reports to it, serves until rank 0's
/// finish, and returns rank 0's exit code. It prints only what rank 0 cannot know (its own set-up
/// error when rank 0's succeeded, rank 0 falling silent).
int serveBuild(const BuildCommand &c, Peers &peers, std::ostream &err);

nlohmann::json clusterJson(const ClusterStats &s);
}  // namespace bolt::detail
