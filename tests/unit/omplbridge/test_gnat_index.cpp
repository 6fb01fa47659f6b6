// GnatIndex (OMPL's GNAT behind omplbridge) answers radius queries like a scan, sorted by
// (distance, id), and finds the k nearest distances.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <vector>

#include "bolt/omplbridge/gnat_index.hpp"
#include "bolt/util/rng.hpp"

using namespace bolt;

TEST(GnatIndex, MatchesAScan)
{
    for (std::size_t d : {2u, 6u, 12u})
    {
        Rng rng(4 + d, 0);
        GnatIndex gnat(d);
        std::vector<double> points;
        std::vector<double> q(d);
        for (int i = 0; i < 700; ++i)
        {
            for (auto &x : q)
                x = rng.uniform(-M_PI, M_PI);
            gnat.add(q.data());
            points.insert(points.end(), q.begin(), q.end());
        }
        ASSERT_EQ(gnat.size(), 700u);
        for (int t = 0; t < 30; ++t)
        {
            for (auto &x : q)
                x = rng.uniform(-M_PI, M_PI);
            std::vector<Neighbor> all;
            for (VertexId v = 0; v < 700; ++v)
            {
                double s = 0.0;
                for (std::size_t i = 0; i < d; ++i)
                    s += std::fabs(points[v * d + i] - q[i]);
                all.push_back({s, v});
            }
            std::sort(all.begin(), all.end());
            const double r = all[20].distance;  // exactly on the radius: included
            const auto got = gnat.withinRadius(q.data(), r);
            ASSERT_EQ(got.size(), 21u);
            for (std::size_t i = 0; i < got.size(); ++i)
            {
                EXPECT_EQ(got[i].id, all[i].id);
                EXPECT_EQ(got[i].distance, all[i].distance);
            }
            const auto k = gnat.nearestK(q.data(), 5);
            ASSERT_EQ(k.size(), 5u);
            for (std::size_t i = 0; i < k.size(); ++i)
                EXPECT_EQ(k[i].distance, all[i].distance);
        }
    }
}
