// The builder's interface records (bolt/spanner/interface_store.hpp): sorted slots per vertex,
// sides stored once and shared, released when the last record holding one lets it go.
#include <gtest/gtest.h>

#include <vector>

#include "bolt/spanner/interface_store.hpp"

using namespace bolt;

namespace
{
std::uint64_t key(VertexId r, VertexId rp)
{
    return (static_cast<std::uint64_t>(r) << 32) | rp;
}

InterfaceRecord record(VertexId v, VertexId r, VertexId rp, const std::vector<double> &a, const std::vector<double> &b)
{
    InterfaceRecord rec{v, r, rp, {}};
    const std::size_t d = (a.empty() ? b.size() : a.size()) / 2;
    if (!a.empty())
        rec.data.set(true, a.data(), a.data() + d, d);
    if (!b.empty())
        rec.data.set(false, b.data(), b.data() + d, d);
    rec.data.d = 0.25;
    return rec;
}
}  // namespace

TEST(InterfaceStore, SlotsAreSortedAndSidesSharedUntilTheLastHolderLetsGo)
{
    InterfaceStore s(2);
    s.reset(3);
    s.slot(1, key(5, 9));
    s.slot(1, key(2, 7));
    s.slot(1, key(2, 4));
    ASSERT_EQ(s.slots(1).size(), 3u);
    EXPECT_EQ(s.slots(1)[0].key, key(2, 4));
    EXPECT_EQ(s.slots(1)[1].key, key(2, 7));
    EXPECT_EQ(s.slots(1)[2].key, key(5, 9));
    EXPECT_EQ(s.find(1, key(2, 5)), nullptr);
    EXPECT_EQ(s.find(0, key(2, 4)), nullptr);
    ASSERT_NE(s.find(1, key(2, 7)), nullptr);
    EXPECT_FALSE(s.find(1, key(2, 7))->hasA());

    const double p[2] = {1, 2}, sigma[2] = {3, 4};
    const std::uint32_t side = s.addSide(p, sigma);
    for (std::uint64_t k : {key(2, 4), key(2, 7)})
        s.setSide(s.slot(1, k), true, side);
    s.setSide(s.slot(2, key(0, 1)), false, side);
    EXPECT_EQ(s.liveSides(), 1u);
    EXPECT_EQ(s.records(), 4u);
    const InterfaceData x = s.data(*s.find(1, key(2, 7)));
    EXPECT_TRUE(x.hasA);
    EXPECT_FALSE(x.hasB);
    EXPECT_EQ(std::vector<double>(x.values.begin(), x.values.end()), (std::vector<double>{1, 2, 3, 4, 0, 0, 0, 0}));

    // Another side replaces it in one record: still held by two.
    const double q[2] = {5, 6};
    const std::uint32_t other = s.addSide(q, sigma);
    s.setSide(s.slot(1, key(2, 4)), true, other);
    EXPECT_EQ(s.liveSides(), 2u);
    EXPECT_EQ(s.point(s.find(1, key(2, 4))->a)[0], 5);
    EXPECT_EQ(s.point(s.find(1, key(2, 7))->a)[0], 1);
    s.clear(1);  // drops `other` and one holder of `side`
    EXPECT_TRUE(s.empty(1));
    EXPECT_EQ(s.liveSides(), 1u);
    EXPECT_EQ(s.sigma(s.find(2, key(0, 1))->b)[1], 4);
    s.clear(2);
    EXPECT_EQ(s.liveSides(), 0u);
    EXPECT_EQ(s.records(), 0u);
    // A freed side is reused, not grown.
    const std::uint32_t again = s.addSide(q, q);
    EXPECT_TRUE(again == side || again == other);
}

TEST(InterfaceStore, AssignSharesEqualSidesAndReadsBackTheRecords)
{
    InterfaceStore s(2);
    s.reset(2);
    const std::vector<double> a = {1, 2, 3, 4}, b = {-1, 0.5, 7, 8}, a2 = {1, 2, 3, 4.0000001};
    const std::vector<InterfaceRecord> recs = {record(1, 0, 2, a, b), record(1, 0, 3, a, {}), record(1, 2, 3, {}, b),
                                               record(1, 4, 5, a2, a)};
    s.assign(1, recs.data(), recs.data() + recs.size());
    EXPECT_EQ(s.records(), 4u);
    EXPECT_EQ(s.liveSides(), 3u);  // a, b and a2 (equal to the bit only)
    for (std::size_t i = 0; i < recs.size(); ++i)
    {
        const InterfaceStore::Slot *x = s.find(1, key(recs[i].r, recs[i].rp));
        ASSERT_NE(x, nullptr);
        const InterfaceData d = s.data(*x);
        EXPECT_EQ(d.hasA, recs[i].data.hasA);
        EXPECT_EQ(d.hasB, recs[i].data.hasB);
        EXPECT_EQ(d.values, recs[i].data.values);
        EXPECT_EQ(d.d, 0.25);
    }
    // Assigning again replaces the table and frees what only it held.
    s.assign(1, recs.data() + 2, recs.data() + 3);
    EXPECT_EQ(s.records(), 1u);
    EXPECT_EQ(s.liveSides(), 1u);
    const std::vector<InterfaceRecord> unsorted = {recs[1], recs[0]};
    EXPECT_THROW(s.assign(1, unsorted.data(), unsorted.data() + 2), std::invalid_argument);
    EXPECT_EQ(s.records(), 1u);  // refused before anything changed
}
