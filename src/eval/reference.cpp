#include "bolt/eval/reference.hpp"

#include <cmath>
#include <queue>

#include "bolt/util/l1.hpp"

namespace bolt
{
GridReference::GridReference(const MapSpace &space, double spacing) : space_(space), h_(spacing), offset_(spacing / 2)
{
    const double w = space.upper()[0], hgt = space.upper()[1];
    nx_ = static_cast<int>(std::floor((w - offset_) / h_)) + 1;
    ny_ = static_cast<int>(std::floor((hgt - offset_) / h_)) + 1;
    const std::size_t n = static_cast<std::size_t>(nx_) * ny_;
    valid_.assign(n, 0);
    right_.assign(n, 0);
    down_.assign(n, 0);
    for (int j = 0; j < ny_; ++j)
        for (int i = 0; i < nx_; ++i)
            valid_[node(i, j)] = space.isValidXY(offset_ + i * h_, offset_ + j * h_);
    auto segment = [&](double ax, double ay, double bx, double by)
    {
        double a[3] = {ax, ay, 0}, b[3] = {bx, by, 0};
        return space_.checkMotion(a, b);
    };
    for (int j = 0; j < ny_; ++j)
        for (int i = 0; i < nx_; ++i)
        {
            if (!valid_[node(i, j)])
                continue;
            const double x = offset_ + i * h_, y = offset_ + j * h_;
            if (i + 1 < nx_ && valid_[node(i + 1, j)])
                right_[node(i, j)] = segment(x, y, x + h_, y);
            if (j + 1 < ny_ && valid_[node(i, j + 1)])
                down_[node(i, j)] = segment(x, y, x, y + h_);
        }
}

std::vector<std::pair<std::size_t, double>> GridReference::attach(double x, double y) const
{
    std::vector<std::pair<std::size_t, double>> out;
    const int ci = static_cast<int>(std::floor((x - offset_) / h_));
    const int cj = static_cast<int>(std::floor((y - offset_) / h_));
    double a[3] = {x, y, 0};
    for (int j = cj - 1; j <= cj + 2; ++j)
        for (int i = ci - 1; i <= ci + 2; ++i)
        {
            if (i < 0 || j < 0 || i >= nx_ || j >= ny_ || !valid_[node(i, j)])
                continue;
            double b[3] = {offset_ + i * h_, offset_ + j * h_, 0};
            if (space_.checkMotion(a, b))
                out.emplace_back(node(i, j), l1Distance(a, b, 2));
        }
    return out;
}

double GridReference::planar(double ax, double ay, double bx, double by) const
{
    const double inf = std::numeric_limits<double>::infinity();
    double a[3] = {ax, ay, 0}, b[3] = {bx, by, 0};
    if (space_.checkMotion(a, b))
        return std::fabs(ax - bx) + std::fabs(ay - by);  // the L1 lower bound is attained
    const auto from = attach(ax, ay), to = attach(bx, by);
    if (from.empty() || to.empty())
        return inf;
    std::vector<double> dist(valid_.size(), inf);
    std::vector<double> exitCost(valid_.size(), inf);
    for (const auto &[n, c] : to)
        exitCost[n] = std::min(exitCost[n], c);
    using Item = std::pair<double, std::size_t>;
    std::priority_queue<Item, std::vector<Item>, std::greater<Item>> heap;
    for (const auto &[n, c] : from)
        if (c < dist[n])
        {
            dist[n] = c;
            heap.push({c, n});
        }
    double best = inf;
    while (!heap.empty())
    {
        const double du = heap.top().first;  // not a structured binding: lambdas capture it (C++17)
        const std::size_t u = heap.top().second;
        heap.pop();
        if (du > dist[u])
            continue;
        if (du >= best)
            break;
        if (exitCost[u] < inf)
            best = std::min(best, du + exitCost[u]);
        const int i = static_cast<int>(u % nx_), j = static_cast<int>(u / nx_);
        auto relax = [&](std::size_t v)
        {
            if (du + h_ < dist[v])
            {
                dist[v] = du + h_;
                heap.push({dist[v], v});
            }
        };
        if (right_[u])
            relax(node(i + 1, j));
        if (i > 0 && right_[node(i - 1, j)])
            relax(node(i - 1, j));
        if (down_[u])
            relax(node(i, j + 1));
        if (j > 0 && down_[node(i, j - 1)])
            relax(node(i, j - 1));
    }
    return best;
}

double GridReference::shortestLength(const double *a, const double *b) const
{
    if (!space_.isValid(a) || !space_.isValid(b))
        return std::numeric_limits<double>::infinity();
    double len = planar(a[0], a[1], b[0], b[1]);
    if (space_.dimension() == 3)
        len += std::fabs(a[2] - b[2]);
    return len;
}
}  // namespace bolt
