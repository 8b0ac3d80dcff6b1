// The settle test (docs/collision.md, "Settled outcomes") on states whose
// answer is known: separating clusters, a resting cluster, a pair that meets
// through the periodic box, a census that changes, a fragment still moving inside.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "contact/derived_constants.hpp"
#include "analysis/settle.hpp"
#include "core/material.hpp"
#include "experiments/settle_tracker.hpp"
#include "support/grain_systems.hpp"

namespace dustsim {
namespace {

const Material kSilica = silica_printed();  // E_roll = 1.125e-16 J, the numbers quoted below

// A clump of `n` touching grains (a simple-cubic block) at `centre`, every
// grain moving with `velocity` plus the rigid rotation `omega` about the centre.
Particles rigid_clump(int n, const Vec3& centre, const Vec3& velocity, const Vec3& omega = {}) {
  Particles p = test::random_clump(kSilica, n, centre, 0.0, 0.0);
  Vec3 c;
  for (const Vec3& x : p.position) c += x;
  c = c / static_cast<double>(p.size());
  for (std::size_t i = 0; i < p.size(); ++i) {
    p.velocity[i] = velocity + cross(omega, p.position[i] - c);
    p.spin[i] = omega;
  }
  return p;
}

Particles joined(const Particles& a, const Particles& b) {
  Particles p = a;
  for (std::size_t i = 0; i < b.size(); ++i) p.add(b.position[i], b.velocity[i], b.radius[i], kSilica.density, 1, b.spin[i]);
  return p;
}

SettleSettings settings(bool periodic) {
  SettleSettings s;
  s.window = 1e-6;
  s.event_energy = derive(kSilica).rolling_energy;
  s.margin = 2 * kSilica.grain_radius;
  s.periodic = periodic;
  return s;
}

// Checks the same state every 1e-7 s for 1.5 windows (the state does not move:
// what matters is what the tracker sees), returning the last sample.
SettleSample track(SettleTracker& tracker, const Particles& p, const Box& box, double remaining) {
  const ContactList contacts = find_contacts(p, box);
  SettleSample last;
  for (int k = 0; k <= 15; ++k) last = tracker.check(p, box, contacts, 2000u * k, 1e-7 * k, remaining);
  return last;
}

TEST(Settle, CensusHashSeesEverySizeButNotSingles) {
  EXPECT_EQ(census_hash({100, 20, 1, 1}), census_hash({100, 20, 1}));
  EXPECT_NE(census_hash({100, 20}), census_hash({100, 19}));
  EXPECT_NE(census_hash({100, 20}), census_hash({100, 20, 2}));
  EXPECT_NE(census_hash({120}), census_hash({100, 20}));
}

TEST(Settle, RigidMotionHoldsNoInternalEnergy) {
  const Box box{1e-3};
  const Particles p = rigid_clump(27, {5e-4, 5e-4, 5e-4}, {3, -1, 2}, {2e5, -1e5, 3e5});
  const Fragments f = find_fragments(p.size(), find_contacts(p, box));
  ASSERT_EQ(f.sizes.size(), 1u);
  const FragmentMotion m = fragment_motions(p, box, f.members())[0];
  double kinetic = 0;
  for (std::size_t i = 0; i < p.size(); ++i)
    kinetic += 0.5 * p.mass[i] * norm2(p.velocity[i]) + 0.5 / p.inv_inertia[i] * norm2(p.spin[i]);
  EXPECT_LT(m.internal_energy, 1e-9 * kinetic);  // round-off of the 3x3 solve
  EXPECT_NEAR(m.velocity.x, 3.0, 1e-12);
  // Random velocities on top: their energy about the centre of mass is internal.
  Particles shaken = p;
  shaken.velocity[3] += Vec3{0.01, 0, 0};
  const FragmentMotion s = fragment_motions(shaken, box, f.members())[0];
  EXPECT_GT(s.internal_energy, 0.25 * 0.5 * p.mass[3] * 1e-4);
}

TEST(Settle, ARestingClusterSettlesAfterOneWindow) {
  const Box box{1e-3};
  SettleTracker tracker(settings(true));
  const Particles p = rigid_clump(64, {5e-4, 5e-4, 5e-4}, {});
  const ContactList contacts = find_contacts(p, box);
  for (int k = 0; k < 10; ++k) {
    const SettleSample s = tracker.check(p, box, contacts, 2000u * k, 1e-7 * k, 1e-4);
    EXPECT_FALSE(s.settled) << k;  // less than a window seen
  }
  EXPECT_EQ(tracker.state().waiting_for, "window");
  const SettleSample s = tracker.check(p, box, contacts, 20000, 1e-6, 1e-4);
  EXPECT_TRUE(s.settled);
  EXPECT_DOUBLE_EQ(tracker.state().settled_time, 1e-6);
}

TEST(Settle, TwoSeparatingClustersSettleInTheOpenAndMeetThroughThePeriodicBox) {
  // Two clusters 20 um apart, separating at 20 m/s along x: in open space they
  // never meet; in a periodic box of 0.1 mm they meet through the boundary
  // within 5 us (they close the other 80 um at 20 m/s in 4 us).
  const Box box{1e-4};
  const Particles p = joined(rigid_clump(27, {4e-5, 5e-5, 5e-5}, {-10, 0, 0}),
                             rigid_clump(27, {6e-5, 5e-5, 5e-5}, {10, 0, 0}));
  SettleTracker open(settings(false)), periodic(settings(true));
  EXPECT_TRUE(track(open, p, box, 5e-6).settled);
  const SettleSample s = track(periodic, p, box, 5e-6);
  EXPECT_FALSE(s.settled);
  EXPECT_EQ(s.meeting, 1);
  EXPECT_EQ(periodic.state().waiting_for, "fragments on course to meet");
  // With less time left than the trip through the box, nothing can meet.
  SettleTracker soon(settings(true));
  EXPECT_TRUE(track(soon, p, box, 2e-6).settled);
}

TEST(Settle, ApproachingClustersAreOnCourseToMeet) {
  const Box box{1e-3};
  const Particles p = joined(rigid_clump(27, {4e-4, 5e-4, 5e-4}, {5, 0, 0}),
                             rigid_clump(27, {6e-4, 5e-4, 5e-4}, {-5, 0, 0}));
  SettleTracker tracker(settings(false));
  const SettleSample s = track(tracker, p, box, 1e-4);  // 200 um apart, closing at 10 m/s: 20 us
  EXPECT_FALSE(s.settled);
  EXPECT_EQ(s.meeting, 1);
  // Not within the 10 us left.
  SettleTracker soon(settings(false));
  EXPECT_TRUE(track(soon, p, box, 1e-5).settled);
}

TEST(Settle, AFragmentInsideAnotherOnesBoundingSphereMeetsIfItsGrainsCome) {
  // A resting 27-grain cube and a dimer (along y) facing its +x face across a
  // surface gap of 1.8 R (1.37 um, more than the grains' margin of R, half
  // the spheres' 2 R), the dimer's centre 5.9 R from the cube's centre of
  // mass: inside the 8.5 R reach of the two bounding spheres, so the grains
  // decide, both fragments moving rigidly.
  const Box box{1e-3};
  const double r = kSilica.grain_radius, s = 1.995 * r;  // test::random_clump's spacing
  const Vec3 c{5e-4, 5e-4, 5e-4};
  const auto with_dimer = [&](const Vec3& drift, double counter_speed) {
    Particles p = rigid_clump(27, c, {});
    double x_max = -INFINITY;
    for (const Vec3& x : p.position) x_max = std::max(x_max, x.x);
    const double x = x_max + 2 * r + 1.8 * r, z = c.z - 0.5 * s;
    // Its grains touch (1.995 R apart); +-counter_speed along x turns it about z.
    p.add({x, c.y - 0.5 * s, z}, drift + Vec3{counter_speed, 0, 0}, r, kSilica.density, 1);
    p.add({x, c.y + 0.5 * s, z}, drift - Vec3{counter_speed, 0, 0}, r, kSilica.density, 1);
    return p;
  };
  const auto meets = [&](const Particles& p, double horizon) {
    const Fragments f = find_fragments(p.size(), find_contacts(p, box));
    EXPECT_EQ(f.sizes.size(), 2u);
    const auto members = f.members();
    return first_meeting(fragment_motions(p, box, members), members, p, box, false, horizon, 2 * r).has_value();
  };
  // At rest, or drifting off at 0.04 m/s: the gap stays.
  EXPECT_FALSE(meets(with_dimer({}, 0.0), 1e-4));
  EXPECT_FALSE(meets(with_dimer({0.04, 0, 0}, 0.0), 1e-4));
  // Drifting in at 0.01 m/s: 1 um (1.3 R) closer in 1e-4 s, under the margin (0.13 R in 1e-5 s: not).
  EXPECT_TRUE(meets(with_dimer({-0.01, 0, 0}, 0.0), 1e-4));
  EXPECT_FALSE(meets(with_dimer({-0.01, 0, 0}, 0.0), 1e-5));
  // Turning in place at Omega = 0.715 x 0.02 m/s / R = 1.9e4 rad/s: a quarter
  // turn (83 us) brings a grain 1 R nearer the face, 0.8 R from it (in 1e-5 s, 0.19 rad: not).
  EXPECT_TRUE(meets(with_dimer({}, 0.02), 1e-4));
  EXPECT_FALSE(meets(with_dimer({}, 0.02), 1e-5));
}

TEST(Settle, ACensusChangeRestartsTheWindow) {
  const Box box{1e-3};
  SettleTracker tracker(settings(true));
  const Particles whole = rigid_clump(27, {5e-4, 5e-4, 5e-4}, {});
  Particles broken = whole;
  broken.position[26] += Vec3{5e-6, 0, 0};  // one grain off: census {26} instead of {27}
  const ContactList a = find_contacts(whole, box), b = find_contacts(broken, box);
  for (int k = 0; k <= 15; ++k) tracker.check(k < 8 ? whole : broken, box, k < 8 ? a : b, 2000u * k, 1e-7 * k, 1e-4);
  EXPECT_FALSE(tracker.settled());
  EXPECT_EQ(tracker.state().waiting_for, "census");
  for (int k = 16; k <= 18; ++k) tracker.check(broken, box, b, 2000u * k, 1e-7 * k, 1e-4);
  EXPECT_TRUE(tracker.settled());  // a window after the change
  EXPECT_DOUBLE_EQ(tracker.state().settled_time, 1.8e-6);
}

TEST(Settle, InternalMotionAboveTheEventEnergyKeepsItOpen) {
  const Box box{1e-3};
  // One grain moving at v inside a resting clump of 27: its (1/2) m v^2
  // (m = 3.67e-15 kg), less the share the whole takes (1/27), over 27 grains,
  // against the default 0.3 E_roll = 3.4e-17 J allowed per grain. At 2 m/s that
  // is 2.6e-16 J per grain (7.7 times the limit); at 0.5 m/s 1.6e-17 J (0.48).
  ASSERT_DOUBLE_EQ(settings(true).internal_energy, 0.3);
  Particles fast = rigid_clump(27, {5e-4, 5e-4, 5e-4}, {});
  fast.velocity[13] = {2.0, 0, 0};
  SettleTracker open_tracker(settings(true));
  const SettleSample s = track(open_tracker, fast, box, 1e-4);
  EXPECT_FALSE(s.settled);
  EXPECT_NEAR(s.internal_energy, 7.7, 0.2);
  EXPECT_EQ(open_tracker.state().waiting_for, "internal motion");

  Particles slow = rigid_clump(27, {5e-4, 5e-4, 5e-4}, {});
  slow.velocity[13] = {0.5, 0, 0};
  SettleTracker settling_tracker(settings(true));
  const ContactList contacts = find_contacts(slow, box);
  SettleSample verdict;  // the sample that settled it: the last one evaluated
  for (int k = 0; k <= 15 && !settling_tracker.settled(); ++k)
    verdict = settling_tracker.check(slow, box, contacts, 2000u * k, 1e-7 * k, 1e-4);
  EXPECT_TRUE(verdict.settled);
  EXPECT_NEAR(verdict.internal_energy, 0.48, 0.02);
}

TEST(Settle, StateSurvivesJson) {
  const Box box{1e-3};
  SettleTracker a(settings(true));
  const Particles p = rigid_clump(27, {5e-4, 5e-4, 5e-4}, {});
  const ContactList c = find_contacts(p, box);
  for (int k = 0; k < 7; ++k) a.check(p, box, c, 2000u * k, 1e-7 * k, 1e-4);
  SettleTracker b(settings(true), SettleState::from_json(a.state().to_json()));
  for (int k = 7; k <= 11; ++k) {
    const SettleSample sa = a.check(p, box, c, 2000u * k, 1e-7 * k, 1e-4);
    const SettleSample sb = b.check(p, box, c, 2000u * k, 1e-7 * k, 1e-4);
    EXPECT_EQ(sa.settled, sb.settled) << k;
  }
  EXPECT_TRUE(b.settled());
  EXPECT_EQ(a.state().settled_step, b.state().settled_step);
}

}  // namespace
}  // namespace dustsim
