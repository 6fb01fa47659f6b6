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

/// Appends (v, r, r') with sides a and b (2 x dim values each; empty: not set), d = 0.25.
void add(InterfaceRecords &t, VertexId v, VertexId r, VertexId rp, const std::vector<double> &a,
         const std::vector<double> &b)
{
    InterfaceData x;
    if (!a.empty())
        x.set(true, a.data(), a.data() + t.dim, t.dim);
    if (!b.empty())
        x.set(false, b.data(), b.data() + t.dim, t.dim);
    x.d = 0.25;
    t.add(v, r, rp, x);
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

TEST(InterfaceStore, AssignSharesEqualSidesAndAppendWritesEachOnce)
{
    InterfaceStore s(2);
    s.reset(2);
    const std::vector<double> a = {1, 2, 3, 4}, b = {-1, 0.5, 7, 8}, a2 = {1, 2, 3, 4.0000001};
    InterfaceRecords recs;
    recs.dim = 2;
    add(recs, 1, 0, 2, a, b);
    add(recs, 1, 0, 3, a, {});
    add(recs, 1, 2, 3, {}, b);
    add(recs, 1, 4, 5, a2, a);
    EXPECT_EQ(recs.numSides(), 6u);  // add gives every side its own
    s.assign(1, recs, 0, recs.size());
    EXPECT_EQ(s.records(), 4u);
    EXPECT_EQ(s.liveSides(), 3u);  // a, b and a2 (equal to the bit only)
    for (const InterfaceRecord &rec : recs.records)
    {
        const InterfaceStore::Slot *x = s.find(1, key(rec.r, rec.rp));
        ASSERT_NE(x, nullptr);
        const InterfaceData d = s.data(*x), want = recs.data(rec);
        EXPECT_EQ(d.hasA, want.hasA);
        EXPECT_EQ(d.hasB, want.hasB);
        EXPECT_EQ(d.values, want.values);
        EXPECT_EQ(d.d, 0.25);
    }
    // Written out, each side once; read back the same records.
    InterfaceRecords out;
    s.append(0, out);
    s.append(1, out);
    EXPECT_EQ(out.dim, 2u);
    ASSERT_EQ(out.size(), 4u);
    EXPECT_EQ(out.numSides(), 3u);
    for (std::size_t i = 0; i < out.size(); ++i)
    {
        EXPECT_EQ(out.records[i].r, recs.records[i].r);
        EXPECT_EQ(out.records[i].rp, recs.records[i].rp);
        EXPECT_EQ(out.data(out.records[i]).values, recs.data(recs.records[i]).values);
    }
    EXPECT_EQ(out.records[0].a, out.records[1].a);
    EXPECT_EQ(out.records[0].b, out.records[2].b);
    // Assigning again replaces the table and frees what only it held.
    s.assign(1, recs, 2, 3);
    EXPECT_EQ(s.records(), 1u);
    EXPECT_EQ(s.liveSides(), 1u);
    std::swap(recs.records[0], recs.records[1]);
    EXPECT_THROW(s.assign(1, recs, 0, 2), std::invalid_argument);
    EXPECT_EQ(s.records(), 1u);  // refused before anything changed
}

TEST(InterfaceStore, ReadersShareEqualSidesWithinAVertex)
{
    // InterfaceSideSharer (bolt/spanner/state.hpp), as the checkpoint readers use it.
    InterfaceRecords t;
    t.dim = 2;
    InterfaceSideSharer<InterfaceRecords> share(t, t.dim);
    const double a[4] = {1, 2, 3, 4}, b[4] = {1, 2, 3, -4};
    const std::uint32_t a1 = share.side(5, a), b1 = share.side(5, b), a2 = share.side(5, a);
    EXPECT_EQ(a1, a2);
    EXPECT_NE(a1, b1);
    EXPECT_EQ(t.numSides(), 2u);
    const std::uint32_t a3 = share.side(6, a);  // another vertex: its own
    EXPECT_NE(a3, a1);
    EXPECT_EQ(t.numSides(), 3u);
    EXPECT_EQ(std::vector<double>(t.point(a3), t.point(a3) + 4), std::vector<double>(a, a + 4));
    EXPECT_EQ(interfaceSideHash(a, 2), interfaceSideHash(t.point(a1), 2));
    EXPECT_NE(interfaceSideHash(a, 2), interfaceSideHash(b, 2));
}

TEST(InterfaceStore, BareSidesHoldNoPointsAndSurviveAppendAndAssign)
{
    InterfaceStore s(2);
    s.reset(2);
    const double p[2] = {1, 2}, sigma[2] = {3, 4};
    const std::uint32_t side = s.addSide(p, sigma);
    s.setSide(s.slot(1, key(0, 3)), true, side);
    s.setSide(s.slot(1, key(0, 4)), true, side);
    s.setSide(s.slot(1, key(0, 4)), false, InterfaceStore::kBare);
    EXPECT_EQ(s.liveSides(), 1u);
    // A bare side replaces a real one: the real one is released with its last holder.
    s.setSide(s.slot(1, key(0, 3)), true, InterfaceStore::kBare);
    EXPECT_EQ(s.liveSides(), 1u);
    s.setSide(s.slot(1, key(0, 4)), true, InterfaceStore::kBare);
    EXPECT_EQ(s.liveSides(), 0u);
    s.setSide(s.slot(1, key(0, 5)), false, s.addSide(p, sigma));
    const InterfaceStore::Slot &x = *s.find(1, key(0, 4));
    EXPECT_TRUE(x.hasA() && x.hasB());
    EXPECT_FALSE(x.pointsA() || x.pointsB());
    const InterfaceData dx = s.data(x);  // a bare side reads as not set
    EXPECT_FALSE(dx.hasA || dx.hasB);

    InterfaceRecords out;
    s.append(1, out);
    ASSERT_EQ(out.size(), 3u);
    EXPECT_EQ(out.numSides(), 1u);  // only (0, 5)'s B side has points
    EXPECT_EQ(out.records[0].a, kBareInterfaceSide);
    EXPECT_FALSE(out.records[0].hasB());
    EXPECT_EQ(out.records[1].a, kBareInterfaceSide);
    EXPECT_EQ(out.records[1].b, kBareInterfaceSide);
    EXPECT_TRUE(out.records[2].pointsB());
    EXPECT_FALSE(out.data(out.records[1]).hasA);

    InterfaceStore t(2);
    t.reset(2);
    t.assign(1, out, 0, out.size());
    EXPECT_EQ(t.liveSides(), 1u);
    EXPECT_EQ(t.find(1, key(0, 4))->a, InterfaceStore::kBare);
    EXPECT_EQ(t.find(1, key(0, 4))->b, InterfaceStore::kBare);
    EXPECT_EQ(t.sigma(t.find(1, key(0, 5))->b)[1], 4);
    t.clear(1);  // releases only the real side
    EXPECT_EQ(t.liveSides(), 0u);
}
