#include "bolt/spanner/params.hpp"

#include <cmath>
#include <utility>

namespace bolt
{
const char *algorithmName(Algorithm a)
{
    return a == Algorithm::Bolt ? "bolt" : "spars2";
}

BoltSwitches BoltSwitches::allOff()
{
    BoltSwitches s;
    s.lattice = s.latticeEdges = s.computedStretch = s.delayedQuality = false;
    s.clearEdges = s.directConnectivity = s.smoothedPathCheck = s.l1Relaxation = false;
    return s;
}

BoltSwitches BoltSwitches::allOn()
{
    BoltSwitches s;
    s.latticeEdges = false;  // the paper's lattice step adds vertices only
    return s;
}

Status SpannerParams::validate(const std::string &file) const
{
    auto bad = [&](const char *key, const char *msg) { return Status::error(file, key, msg); };
    if (!(deltaFraction > 0.0 && deltaFraction <= 1.0))
        return bad("deltaFraction", "must be in (0, 1]");
    if (!(denseDeltaFraction > 0.0 && denseDeltaFraction < 1.0))
        return bad("denseDeltaFraction", "must be in (0, 1)");
    if (!(penetrationFraction >= 0.0 && penetrationFraction < 0.5))
        return bad("penetrationFraction", "must be in [0, 0.5)");
    if (!(stretch > 1.0) || !std::isfinite(stretch))
        return bad("stretch", "must be a number greater than 1");
    if (maxFailures == 0)
        return bad("maxFailures", "must be positive");
    if (switches.delayedQuality && coverageFailures == 0)
        return bad("coverageFailures", "must be positive when the quality checks are delayed");
    if (nearSampleTries == 0)
        return bad("nearSampleTries", "must be positive");
    if (maxSeconds < 0.0 || !std::isfinite(maxSeconds))
        return bad("maxSeconds", "must be zero (none) or positive");
    if (maxTotalSeconds < 0.0 || !std::isfinite(maxTotalSeconds))
        return bad("maxTotalSeconds", "must be zero (none) or positive");
    for (double v : latticeSpacing)
        if (!(v >= 0.0) || !std::isfinite(v))
            return bad("latticeSpacing", "must be zero (beta) or positive");
    for (double v : latticeOffset)
        if (!(v >= 0.0) || !std::isfinite(v))
            return bad("latticeOffset", "must be zero or positive");
    for (std::uint64_t v : tileSize)
        if (v == 0)
            return bad("tileSize", "must be at least 1");
    if (sampleBatch == 0)
        return bad("sampleBatch", "must be at least 1");
    if (switches.latticeEdges && !switches.lattice)
        return bad("switches.latticeEdges", "needs lattice on");
    if (!std::isfinite(latticeThin) || latticeThin > 2.0)
        return bad("latticeThin", "must be auto or a fraction of Delta in [0, 2]");
    // The interface and quality stretches: auto (negative) or at least 1.
    for (const auto &[value, name] :
         {std::pair{interfaceStretch, "interfaceStretch"}, std::pair{qualityStretch, "qualityStretch"}})
        if (!std::isfinite(value) || (value >= 0.0 && value < 1.0))
            return bad(name, "must be auto or a number of at least 1");
    if (latticePattern == LatticePattern::BodyCentred && switches.latticeEdges)
        return bad("latticePattern", "body_centred needs lattice edges off (its points have no axis neighbours)");
    if (latticeThin > 0.0 && switches.latticeEdges)
        return bad("latticeThin", "needs lattice edges off (thinned points have no lattice neighbours)");
    return Status::ok();
}

Status SpannerParams::checkDimension(std::size_t d, const std::string &file) const
{
    auto fits = [d](std::size_t n) { return n == 0 || n == 1 || n == d; };
    const std::string what = "needs one entry or one per joint (" + std::to_string(d) + ")";
    if (!fits(latticeSpacing.size()))
        return Status::error(file, "latticeSpacing", what);
    if (!fits(latticeOffset.size()))
        return Status::error(file, "latticeOffset", what);
    if (!fits(tileSize.size()))
        return Status::error(file, "tileSize", what);
    return Status::ok();
}

double latticeStep(double delta, int d, double penetration)
{
    return 2.0 * delta / d - penetration;
}

double computedStretch(int d, double beta, double denseDelta, double *clampedDenseDelta)
{
    double dd = denseDelta;
    if (beta - 4.0 * dd < beta / 5.0)
        dd = beta / 5.0;  // then beta - 4 dd = beta / 5 and t = 5 d
    if (clampedDenseDelta)
        *clampedDenseDelta = dd;
    return d * beta / (beta - 4.0 * dd);
}

double computedStretchFor(int d, double beta, double denseDelta, double highDimensionStretch, double *clampedDenseDelta)
{
    if (d < kHighDimension)
        return computedStretch(d, beta, denseDelta, clampedDenseDelta);
    if (clampedDenseDelta)
        *clampedDenseDelta = denseDelta;
    return highDimensionStretch;
}

double latticeThin(const SpannerParams &p, int d)
{
    if (p.latticeThin >= 0.0)
        return p.latticeThin;
    // The body-centred lattice is a covering already; thinning it at Delta would open holes.
    return d >= kHighDimension && !p.switches.latticeEdges && !latticeBodyCentred(p, d) ? 1.0 : 0.0;
}

bool latticeBodyCentred(const SpannerParams &p, int d)
{
    if (p.latticePattern != LatticePattern::Auto)
        return p.latticePattern == LatticePattern::BodyCentred;
    return d >= kHighDimension && !p.switches.latticeEdges;
}

namespace
{
/// A job's interface or quality stretch, or its `auto` value: 1 below kHighDimension (the
/// paper's tests), t from there on (docs/STRETCH.md).
double stretchOrAuto(double given, int d, double t)
{
    if (given >= 0.0)
        return given;
    return d >= kHighDimension ? t : 1.0;
}
}  // namespace

double interfaceStretch(const SpannerParams &p, int d, double t)
{
    return p.switches.l1Relaxation ? stretchOrAuto(p.interfaceStretch, d, t) : 0.0;
}

double qualityStretch(const SpannerParams &p, int d, double t)
{
    return stretchOrAuto(p.qualityStretch, d, t);
}

DerivedParams deriveParams(const SpannerParams &p, int d, double maximumExtent)
{
    DerivedParams r;
    r.delta = p.deltaFraction * maximumExtent;
    r.denseDelta = p.denseDeltaFraction * r.delta;
    r.penetration = p.penetrationFraction * r.delta;
    r.latticeStep = latticeStep(r.delta, d, r.penetration);
    if (p.switches.computedStretch)
    {
        double dd = r.denseDelta;
        r.stretch = computedStretchFor(d, r.latticeStep, r.denseDelta, p.stretch, &dd);
        r.stretchFromDimension = d >= kHighDimension;
        r.denseDeltaClamped = dd != r.denseDelta;
        r.denseDelta = dd;
    }
    else
        r.stretch = p.stretch;
    r.latticeThin = p.switches.lattice ? latticeThin(p, d) : 0.0;
    r.latticeBodyCentred = p.switches.lattice && latticeBodyCentred(p, d);
    r.interfaceStretch = interfaceStretch(p, d, r.stretch);
    r.qualityStretch = qualityStretch(p, d, r.stretch);
    return r;
}
}  // namespace bolt
