// Fragments, filling factors and outcome numbers on hand-built configurations
// with known answers.
#include <gtest/gtest.h>

#include <cmath>

#include "analysis/filling_factor.hpp"
#include "analysis/fragments.hpp"
#include "analysis/outcome.hpp"

namespace dustsim {
namespace {

constexpr double R = 0.76e-6;
constexpr double kTouch = 1.99 * R;  // centre distance of touching grains (overlapping)
const Box kBox{1e-4};

Particles grains(const std::vector<Vec3>& at, const std::vector<int>& origin = {}) {
  Particles p;
  for (std::size_t i = 0; i < at.size(); ++i)
    p.add(at[i], {}, R, 2000, origin.empty() ? 0 : static_cast<std::uint8_t>(origin[i]));
  return p;
}

// A straight chain of `count` touching grains along x from `start`, its
// first `from_a` grains from cluster a (origin 0), the rest from b.
void add_chain(std::vector<Vec3>& at, std::vector<int>& origin, const Vec3& start, int count, int from_a) {
  for (int k = 0; k < count; ++k) {
    at.push_back(start + Vec3{k * kTouch, 0, 0});
    origin.push_back(k < from_a ? 0 : 1);
  }
}

TEST(Fragments, ChainPairAndSingleton) {
  const Vec3 o{5e-5, 5e-5, 5e-5};
  // 0-1-2 a chain; 3-4 a pair; 5 alone; the chain's ends are 2 x 1.99 R apart (no contact).
  const Particles p = grains({o, o + Vec3{kTouch, 0, 0}, o + Vec3{2 * kTouch, 0, 0}, o + Vec3{0, 10 * R, 0},
                              o + Vec3{kTouch, 10 * R, 0}, o + Vec3{0, 0, 10 * R}});
  const ContactList c = find_contacts(p, kBox);
  EXPECT_EQ(c.size(), 3u);
  const Fragments f = find_fragments(p.size(), c);
  EXPECT_EQ(f.sizes, (std::vector<std::size_t>{3, 2, 1}));
  EXPECT_EQ(f.label, (std::vector<std::uint32_t>{0, 0, 0, 1, 1, 2}));
  const auto m = f.members();
  EXPECT_EQ(m[1], (std::vector<std::uint32_t>{3, 4}));
}

TEST(Fragments, ContactAcrossThePeriodicBoundaryJoins) {
  const Particles p = grains({{0.2 * R, 3e-5, 3e-5}, {kBox.side - 1.79 * R, 3e-5, 3e-5}});
  EXPECT_EQ(find_fragments(2, find_contacts(p, kBox)).sizes, (std::vector<std::size_t>{2}));
}

TEST(Fragments, EqualSizesNumberedByFirstGrain) {
  const Vec3 o{5e-5, 5e-5, 5e-5};
  const Particles p = grains({o, o + Vec3{0, 20 * R, 0}, o + Vec3{kTouch, 20 * R, 0}, o + Vec3{kTouch, 0, 0}});
  const Fragments f = find_fragments(p.size(), find_contacts(p, kBox));
  EXPECT_EQ(f.label, (std::vector<std::uint32_t>{0, 1, 1, 0}));
}

// With the grains' ids, equal sizes go by their smallest id: the same grains
// in another order (as the engine re-sorts them, or a grain file lists them
// by id) make the same fragments in the same order.
TEST(Fragments, EqualSizesNumberedBySmallestIdWhateverTheOrder) {
  const Vec3 o{5e-5, 5e-5, 5e-5};
  // Pair {0, 3} holds ids 7 and 2, pair {1, 2} ids 5 and 1: the second pair comes first.
  const Particles p = grains({o, o + Vec3{0, 20 * R, 0}, o + Vec3{kTouch, 20 * R, 0}, o + Vec3{kTouch, 0, 0}});
  const std::vector<std::uint32_t> ids{7, 5, 1, 2};
  const Fragments f = find_fragments(p.size(), find_contacts(p, kBox), ids);
  EXPECT_EQ(f.label, (std::vector<std::uint32_t>{1, 0, 0, 1}));
  // Reversed: grain k here is grain 3 - k above.
  const Particles r = grains({p.position[3], p.position[2], p.position[1], p.position[0]});
  const Fragments g = find_fragments(r.size(), find_contacts(r, kBox), {2, 1, 5, 7});
  EXPECT_EQ(g.label, (std::vector<std::uint32_t>{1, 0, 0, 1}));
  EXPECT_THROW(find_fragments(p.size(), {}, {1, 2}), std::invalid_argument);
}

TEST(FillingFactor, CountsCentresWithinFiveRadii) {
  const Vec3 o{5e-5, 5e-5, 5e-5};
  // Grain 0 with three grains at 3 R, one just inside 5 R and one just outside.
  const Particles p = grains({o, o + Vec3{3 * R, 0, 0}, o + Vec3{0, 3 * R, 0}, o + Vec3{0, 0, 3 * R},
                              o + Vec3{-4.99 * R, 0, 0}, o + Vec3{0, -5.01 * R, 0}});
  const std::vector<double> phi = local_filling_factors(p.position, p.radius, kBox);
  EXPECT_NEAR(phi[0], 5.0 / 125.0, 1e-15);  // itself + 4 centres inside
  // Grain 5: grain 0 is 5.01 R away, just outside its probe; only itself counts.
  EXPECT_NEAR(phi[5], 1.0 / 125.0, 1e-15);
  // Members restrict the count.
  const std::vector<double> sub = local_filling_factors(p.position, p.radius, kBox, {0, 1});
  EXPECT_NEAR(sub[0], 2.0 / 125.0, 1e-15);
}

TEST(FillingFactor, PolydisperseUsesVolumes) {
  Particles p;
  const Vec3 o{5e-5, 5e-5, 5e-5};
  p.add(o, {}, R, 2000);
  p.add(o + Vec3{3 * R, 0, 0}, {}, 0.5 * R, 2000);
  const std::vector<double> phi = local_filling_factors(p.position, p.radius, kBox);
  EXPECT_NEAR(phi[0], (1.0 + 0.125) / 125.0, 1e-15);
  // The small grain's probe is 2.5 R: the big grain's centre at 3 R is outside.
  EXPECT_NEAR(phi[1], 1.0 / 125.0, 1e-15);
}

TEST(ClusterStructure, TwoTouchingGrains) {
  const Vec3 o{5e-5, 5e-5, 5e-5};
  const Particles p = grains({o, o + Vec3{kTouch, 0, 0}});
  const ClusterStructure s = measure_structure(p.position, p.radius, kBox);
  EXPECT_EQ(s.contacts, 1u);
  EXPECT_NEAR(s.radius, kTouch / 2 + R, 1e-18);
  EXPECT_NEAR(s.radius_of_gyration, kTouch / 2, 1e-18);
  EXPECT_NEAR(s.filling_factor_global, 2 * R * R * R / std::pow(kTouch / 2 + R, 3), 1e-12);
  EXPECT_NEAR(s.filling_factor, 2.0 / 125.0, 1e-15);
  EXPECT_NEAR(s.centre.x, o.x + kTouch / 2, 1e-18);
}

TEST(ClusterStructure, UnwrapsAcrossTheBoundary) {
  const Particles p = grains({{0.2 * R, 3e-5, 3e-5}, {kBox.side - 1.79 * R, 3e-5, 3e-5}});
  const ClusterStructure s = measure_structure(p.position, p.radius, kBox);
  EXPECT_NEAR(s.radius_of_gyration, 0.995 * R, 1e-15);
}

TEST(Outcome, DestructionAsymmetryAndMixing) {
  // A 6-grain chain (4 from cluster A, 2 from B), a 3-grain chain from B, and one loose B grain.
  std::vector<Vec3> at;
  std::vector<int> origin;
  const Vec3 o{5e-5, 5e-5, 5e-5};
  add_chain(at, origin, o, 6, 4);
  add_chain(at, origin, o + Vec3{0, 20 * R, 0}, 3, 0);
  at.push_back(o + Vec3{0, 0, 20 * R});
  origin.push_back(1);
  const Particles p = grains(at, origin);
  const CollisionOutcome out = analyze_outcome(p, kBox, find_contacts(p, kBox));
  EXPECT_EQ(out.n1, 6u);
  EXPECT_EQ(out.n2, 3u);
  EXPECT_NEAR(out.destruction, 1.0 - 9.0 / 10.0, 1e-15);  // N_s = 1 - (N1 + N2) / 2N, 2N = 10
  EXPECT_NEAR(out.asymmetry, 3.0 / 10.0, 1e-15);           // X = (N1 - N2) / 2N
  EXPECT_EQ(out.outcome, "sticking");                        // X > 0.15
  EXPECT_EQ(out.fragment_sizes, (std::vector<std::size_t>{6, 3, 1}));
  // Fragments of 10 grains or fewer are pooled: all three here.
  EXPECT_TRUE(out.large_fragments.empty());
  EXPECT_EQ(out.small_fragment_grains_from, (std::vector<std::size_t>{4, 6}));
  EXPECT_EQ(out.contacts, 7u);
}

TEST(Outcome, LargeFragmentGetsTemperatureAndMixing) {
  std::vector<Vec3> at;
  std::vector<int> origin;
  const Vec3 o{5e-5, 5e-5, 5e-5};
  for (int k = 0; k < 12; ++k) {
    at.push_back(o + Vec3{k * kTouch, 0, 0});
    origin.push_back(k % 3 == 0 ? 1 : 0);
  }
  Particles p = grains(at, origin);
  // Alternate velocities +-u along y about a drift w along x: T_g = <|v - V|^2>/3 = u^2/3.
  const double u = 0.3, w = 2.0;
  for (std::size_t i = 0; i < p.size(); ++i) p.velocity[i] = {w, i % 2 ? u : -u, 0};
  const CollisionOutcome out = analyze_outcome(p, kBox, find_contacts(p, kBox));
  ASSERT_EQ(out.large_fragments.size(), 1u);
  const FragmentSummary& f = out.large_fragments[0];
  EXPECT_EQ(f.grains_from, (std::vector<std::size_t>{8, 4}));
  EXPECT_NEAR(f.velocity.x, w, 1e-12);
  EXPECT_NEAR(f.velocity.y, 0.0, 1e-12);
  EXPECT_NEAR(f.granular_temperature, u * u / 3.0, 1e-12);
  EXPECT_EQ(out.outcome, "sticking");  // X = (12 - 0) / 12 = 1
}

// The three readings of the reference's global filling factor, by closed
// form. Local filling factors count grain centres within 5 R (each grain
// counts itself), so in a straight chain of n >= 5 grains spaced 1.99 R the
// grains see 5 centres, the two ends 3 and the two next to them 4: a mean of
// (5 n - 6) / (125 n). A 3-chain: 3 each; a pair: 2 each; a single grain: 1.
// 200 + 3 + 2 + 48 x 1 = 253 grains: the 3-chain is at least 1 % of them
// (2.53 grains), the pair is not.
TEST(Outcome, FillingFactorReadingsAreMeansOverTheirGrains) {
  const Box box{1e-3};
  std::vector<Vec3> at;
  std::vector<int> origin;
  const Vec3 o{1e-4, 1e-4, 1e-4};
  add_chain(at, origin, o, 200, 100);
  add_chain(at, origin, o + Vec3{0, 20 * R, 0}, 3, 3);
  add_chain(at, origin, o + Vec3{0, 40 * R, 0}, 2, 0);
  for (int k = 0; k < 48; ++k) {
    at.push_back(o + Vec3{k * 12 * R, 0, 60 * R});
    origin.push_back(k % 2);
  }
  const Particles p = grains(at, origin);
  const CollisionOutcome out = analyze_outcome(p, box, find_contacts(p, box));
  ASSERT_EQ(out.grains, 253u);
  const FillingFactorReadings& r = out.filling_readings;
  EXPECT_NEAR(r.largest_fragment, 994.0 / 125.0 / 200.0, 1e-12);
  EXPECT_DOUBLE_EQ(r.largest_fragment, out.filling_factor);
  EXPECT_EQ(r.significant_grains, 203u);
  EXPECT_NEAR(r.significant_fragments, (994.0 + 9.0) / 125.0 / 203.0, 1e-12);
  EXPECT_NEAR(r.all_grains, (994.0 + 9.0 + 4.0 + 48.0) / 125.0 / 253.0, 1e-12);
}

// Fragments that left an open box count in every reading with their size and
// their filling factor when they left.
TEST(Outcome, FillingFactorReadingsCountEscapedFragments) {
  std::vector<Vec3> at;
  std::vector<int> origin;
  add_chain(at, origin, {5e-5, 5e-5, 5e-5}, 12, 6);  // (60 - 6) / 125 / 12
  const Particles p = grains(at, origin);
  EscapedFragment e;
  e.summary.size = 88;
  e.summary.grains_from = {44, 44};
  e.summary.filling_factor = 0.3;
  const CollisionOutcome out = analyze_outcome(p, kBox, find_contacts(p, kBox), {e});
  const double chain = 54.0 / 125.0 / 12.0;
  EXPECT_DOUBLE_EQ(out.filling_readings.largest_fragment, 0.3);  // the escaped fragment is the largest
  EXPECT_EQ(out.filling_readings.significant_grains, 100u);
  EXPECT_NEAR(out.filling_readings.all_grains, (12 * chain + 88 * 0.3) / 100.0, 1e-12);
  EXPECT_NEAR(out.filling_readings.significant_fragments, (12 * chain + 88 * 0.3) / 100.0, 1e-12);
}

// Partners' growth (docs/collision.md, "Unequal partners"): N1 / N_larger,
// e = (N1 - N_larger) / N_smaller (Wada et al. 2013) and the smaller's grains in the largest fragment.
TEST(PartnerGrowth, ClosedFormsForUnequalPartners) {
  // 7200 + 1000 grains; the largest fragment holds 7000 of a's and 400 of b's.
  const auto g = partner_growth(7200, 1000, 7400, {7000, 400});
  ASSERT_TRUE(g.has_value());
  EXPECT_EQ(g->larger, 0u);
  EXPECT_EQ(g->smaller, 1u);
  EXPECT_DOUBLE_EQ(g->largest_over_larger, 7400.0 / 7200.0);
  EXPECT_DOUBLE_EQ(g->growth_efficiency, 0.2);  // (7400 - 7200) / 1000
  EXPECT_EQ(g->transfer_grains, 400u);
  EXPECT_DOUBLE_EQ(*g->transfer_fraction, 0.4);
  // The smaller partner as cluster a; erosion: the largest fragment lost grains, e < 0.
  const auto eroded = partner_growth(100, 600, 540, {0, 540});
  ASSERT_TRUE(eroded.has_value());
  EXPECT_EQ(eroded->smaller, 0u);
  EXPECT_DOUBLE_EQ(eroded->largest_over_larger, 0.9);
  EXPECT_DOUBLE_EQ(eroded->growth_efficiency, -0.6);  // (540 - 600) / 100
  EXPECT_EQ(eroded->transfer_grains, 0u);
  // No large fragment: no transfer, the rest still defined; a partner without grains: nothing.
  const auto shattered = partner_growth(600, 100, 8, {});
  ASSERT_TRUE(shattered.has_value());
  EXPECT_FALSE(shattered->transfer_grains.has_value());
  EXPECT_FALSE(shattered->transfer_fraction.has_value());
  EXPECT_DOUBLE_EQ(shattered->growth_efficiency, -5.92);  // (8 - 600) / 100
  EXPECT_FALSE(partner_growth(600, 0, 600, {600, 0}).has_value());
}

TEST(PartnerGrowth, EqualPartnersTheSmallerIsTheOneWithLessInTheLargest) {
  EXPECT_EQ(smaller_partner(500, 500, {300, 200}), 1u);
  EXPECT_EQ(smaller_partner(500, 500, {200, 300}), 0u);
  EXPECT_EQ(smaller_partner(500, 500, {250, 250}), 1u);  // a tie: b
  const auto g = partner_growth(500, 500, 800, {300, 500});
  EXPECT_EQ(g->smaller, 0u);
  EXPECT_DOUBLE_EQ(g->largest_over_larger, 1.6);
  EXPECT_DOUBLE_EQ(g->growth_efficiency, 0.6);
  EXPECT_EQ(g->transfer_grains, 300u);
}

TEST(Outcome, PartnersCountEveryGrainEscapedOnesIncluded) {
  // A 15-grain chain (12 from a, 3 from b), 3 loose b grains, and an escaped
  // 2-grain fragment of b: N_a = 12, N_b = 3 + 3 + 2 = 8.
  std::vector<Vec3> at;
  std::vector<int> origin;
  const Vec3 o{5e-5, 5e-5, 5e-5};
  add_chain(at, origin, o, 15, 12);
  for (int k = 0; k < 3; ++k) {
    at.push_back(o + Vec3{0, (10.0 + 5 * k) * R, 10 * R});
    origin.push_back(1);
  }
  const Particles p = grains(at, origin);
  EscapedFragment e;
  e.summary.size = 2;
  e.summary.grains_from = {0, 2};
  e.contacts = 1;
  const CollisionOutcome out = analyze_outcome(p, kBox, find_contacts(p, kBox), {e});
  ASSERT_TRUE(out.partners.has_value());
  const PartnerGrowth& g = *out.partners;
  EXPECT_EQ(g.grains_a, 12u);
  EXPECT_EQ(g.grains_b, 8u);
  EXPECT_EQ(out.n1, 15u);
  EXPECT_EQ(g.smaller, 1u);
  EXPECT_DOUBLE_EQ(g.largest_over_larger, 15.0 / 12.0);
  EXPECT_DOUBLE_EQ(g.growth_efficiency, 3.0 / 8.0);  // (15 - 12) / 8
  EXPECT_EQ(g.transfer_grains, out.large_fragments[0].grains_from[1]);
  EXPECT_EQ(g.transfer_grains, 3u);
  EXPECT_DOUBLE_EQ(*g.transfer_fraction, 3.0 / 8.0);
}

}  // namespace
}  // namespace dustsim
