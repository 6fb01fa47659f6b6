#pragma once
// Sizing arithmetic for a build, before it runs (bolt estimate, issue 13): how many Delta balls
// cover a space, how many lattice points the thinning keeps. Pure functions of the geometry;
// the measured costs (checks per second) come from the caller.
#include <cstdint>
#include <vector>

namespace bolt
{
/// Volume of the L1 ball of radius r in d dimensions: (2 r)^d / d!.
double l1BallVolume(int d, double r);

/// Delta balls (L1) needed at least to cover a free volume `freeVolume` (the volume bound: a
/// lower bound, since balls that cover must overlap).
double coverBalls(double freeVolume, int d, double delta);

/// Lattice points within L1 distance r (in steps) of a point of Z^d: sum_k 2^k C(d, k) C(r, k).
double latticeBallCount(int d, int r);

/// Fraction of the points of an unobstructed lattice (spacing per joint) that the thinning keeps
/// (a point joins when no kept point lies within L1 `radius`), measured by running the greedy
/// rule in lattice order on a torus of side > 2 radius / spacing (no boundary effects). 1 when
/// radius <= 0; -1 when that would take more than `maxWork` point-offset tests (e.g. 12 joints at
/// the default Delta: the torus has 13^12 points).
double thinnedFraction(const std::vector<double> &spacing, double radius, double maxWork = 3e9);
}  // namespace bolt
