// The vectorized block kernel against the one-contact path (ContactModel::evaluate
// on make_contact_geometry), contact by contact, for like and unlike grains, both
// friction regimes, and every model switch; and the force schedule's bookkeeping.
#include <gtest/gtest.h>

#include <algorithm>
#include <numbers>
#include <random>
#include <set>

#include "contact/jkr_dt_model.hpp"
#include "engine/contact_kernel.hpp"
#include "engine/force_schedule.hpp"
#include "engine/spatial_order.hpp"
#include "support/grain_systems.hpp"

namespace dustsim {
namespace {

// Pairs of grains at random separations around contact (60 % overlapping,
// overlaps up to 20 x delta_equ), random velocities up to 2 m/s and spins up to
// 3e6 rad/s: across the pairs both the linear and the capped friction regimes occur.
struct RandomPairs {
  Particles grains;
  std::vector<std::uint32_t> i, j;
};

RandomPairs random_pairs(int count, bool unlike, std::uint64_t seed) {
  const Material m = silica();
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> u(-1.0, 1.0), unit(0.0, 1.0);
  RandomPairs out;
  const Vec3 centre{2.5e-4, 2.5e-4, 2.5e-4};
  for (int k = 0; k < count; ++k) {
    const double ri = m.grain_radius * (unlike ? 0.5 + unit(rng) : 1.0);
    const double rj = m.grain_radius * (unlike ? 0.5 + unit(rng) : 1.0);
    Vec3 dir{u(rng), u(rng), u(rng)};
    dir = dir / norm(dir);
    const double overlap = unit(rng) < 0.6 ? 20 * 4.8e-10 * unit(rng) : -1e-7 * unit(rng);
    const Vec3 xi = centre + Vec3{1e-5 * k, 0, 0};
    const Vec3 xj = xi - (ri + rj - overlap) * dir;
    const double spin = unit(rng) < 0.2 ? 0.0 : 3e6;  // some pairs with no spin at all
    out.grains.add(xi, 2.0 * Vec3{u(rng), u(rng), u(rng)}, ri, m.density, 0, spin * Vec3{u(rng), u(rng), u(rng)});
    out.grains.add(xj, 2.0 * Vec3{u(rng), u(rng), u(rng)}, rj, m.density, 0, spin * Vec3{u(rng), u(rng), u(rng)});
    out.i.push_back(static_cast<std::uint32_t>(2 * k));
    out.j.push_back(static_cast<std::uint32_t>(2 * k + 1));
  }
  return out;
}

// |a - b| <= tol * scale, componentwise.
void expect_close(const Vec3& a, const Vec3& b, double scale, double tol, const char* what, int k) {
  EXPECT_NEAR(a.x, b.x, tol * scale) << what << " pair " << k;
  EXPECT_NEAR(a.y, b.y, tol * scale) << what << " pair " << k;
  EXPECT_NEAR(a.z, b.z, tol * scale) << what << " pair " << k;
}

// Runs the kernel over the pairs and compares every lane with the reference law.
// Both evaluate the same inline law; what is tested is the kernel's gathering,
// lanes, padding and like-grain constants. Tolerance: the two may differ in
// rounding where the compiler fuses a multiply and an add into one FMA in the
// vector loop but not in the scalar code (g++ contracts across statements), a
// few ulp of each term; 1e-12 of the pair's largest force or torque component
// is a thousand times that and a millionth of any physical effect.
void check_against_reference(const ModelSettings& settings, bool unlike, std::uint64_t seed) {
  const ContactModel model(silica(), settings);
  const RandomPairs pairs = random_pairs(3 * kPairBlock, unlike, seed);
  const Particles& p = pairs.grains;
  const auto uniform = UniformPair::detect(p);
  ASSERT_EQ(uniform.has_value(), !unlike);
  const GrainArrays grains = GrainArrays::of(p);
  const auto touching = [&](std::uint32_t i, std::uint32_t j) {
    return norm(p.position[i] - p.position[j]) < p.radius[i] + p.radius[j];
  };
  std::size_t expected = 0;
  for (std::size_t k = 0; k < pairs.i.size(); ++k) expected += touching(pairs.i[k], pairs.j[k]) ? 1 : 0;

  std::size_t gathered = 0;
  int blocks = 0;
  for (std::size_t next = 0; next < pairs.i.size(); ++blocks) {
    ContactBlock in;
    BlockForces out;
    next = gather_contacts(grains, uniform ? &*uniform : nullptr, pairs.i.data(), pairs.j.data(), next,
                           pairs.i.size(), in);
    evaluate_contacts(model, uniform ? &*uniform : nullptr, in, out);
    gathered += static_cast<std::size_t>(in.count);
    for (int k = 0; k < in.count; ++k) {
      const std::uint32_t i = in.i[k], j = in.j[k];
      ASSERT_TRUE(touching(i, j)) << "pair " << i << " " << j << " is apart";
      const Vec3 d = p.position[i] - p.position[j];
      const Vec3 f{out.fx[k], out.fy[k], out.fz[k]}, ti{out.tix[k], out.tiy[k], out.tiz[k]},
          tj{out.tjx[k], out.tjy[k], out.tjz[k]};
      const ContactGeometry g = make_contact_geometry(d, norm(d), p.radius[i], p.radius[j], p.velocity[i],
                                                      p.velocity[j], p.spin[i], p.spin[j]);
      const PairInertia inertia = PairInertia::of(p.inv_mass[i], p.inv_mass[j], p.inv_inertia[i], p.inv_inertia[j]);
      const ContactForces ref = model.evaluate(g, inertia);
      const double fscale = std::max({std::fabs(ref.force_i.x), std::fabs(ref.force_i.y), std::fabs(ref.force_i.z)});
      const double tscale = std::max({std::fabs(ref.torque_i.x), std::fabs(ref.torque_i.y), std::fabs(ref.torque_i.z),
                                      std::fabs(ref.torque_j.x), std::fabs(ref.torque_j.y), std::fabs(ref.torque_j.z),
                                      1e-300});
      expect_close(f, ref.force_i, fscale, 1e-12, "force", k);
      expect_close(ti, ref.torque_i, tscale, 1e-12, "torque_i", k);
      expect_close(tj, ref.torque_j, tscale, 1e-12, "torque_j", k);
    }
  }
  EXPECT_EQ(gathered, expected);    // no touching pair skipped
  EXPECT_GT(expected, kPairBlock);  // the random set really exercises contacts, over several blocks
  EXPECT_GE(blocks, 2);
}

TEST(ContactKernel, MatchesReferenceLawForLikeGrains) { check_against_reference(ModelSettings{}, false, 1); }

TEST(ContactKernel, MatchesReferenceLawForUnlikeGrains) { check_against_reference(ModelSettings{}, true, 2); }

TEST(ContactKernel, MatchesReferenceLawWithEverySwitch) {
  ModelSettings unclipped;
  unclipped.clip_repulsion = false;
  check_against_reference(unclipped, false, 3);
  ModelSettings no_adhesion;
  no_adhesion.adhesion = false;
  check_against_reference(no_adhesion, true, 4);
  ModelSettings no_friction;
  no_friction.friction = false;
  check_against_reference(no_friction, false, 5);
  ModelSettings no_damping;
  no_damping.damping = false;
  check_against_reference(no_damping, true, 6);
}

// A full block stops the gathering; the next call resumes where it stopped.
// The jkr-dt law on the kernel's lanes (evaluate_with_state, then
// work_lost_with_state) against its one-contact form (JkrSpringsModel::evaluate,
// work_lost), contact by contact, over random pairs in every case a lane can
// be in: a contact forming (touching, not formed), formed and holding (its
// springs stretched at random, so that some yield) and breaking (formed,
// pulled past -delta_c); a pair apart and not formed is not gathered, and
// enters lanes only as the padding. Both paths run the same evaluate_lane:
// what is tested is the lanes' load, store and padding, the slots, and the
// vector loop against scalar code (the law itself: test_jkr.cpp,
// test_dt_springs.cpp, tests/physics/test_jkr_dt_pair.cpp). Tolerance: the same inline
// arithmetic, rounded differently only where the compiler fuses a multiply
// and an add in one but not the other (as for the reference law above); the
// forces and torques to 1e-12 of the pair's largest component, the springs'
// pointers to 1e-12, the booked energies, differences of spring energies
// (their yields), to 1e-9 of the pair's largest stored energy.
void check_jkr_lanes(bool unlike, std::uint64_t seed) {
  ModelSettings settings;
  settings.contact = kJkrSpringsLaw;
  const Material m = silica();
  const JkrSpringsModel law(m, settings);
  const RandomPairs pairs = random_pairs(3 * kPairBlock, unlike, seed);
  const Particles& p = pairs.grains;
  const std::size_t n = pairs.i.size();
  const auto uniform = UniformPair::detect(p);
  std::mt19937_64 rng(seed + 100);
  std::uniform_real_distribution<double> u(-1.0, 1.0), unit(0.0, 1.0);
  // Slot k is pair k's: half formed, with pointers tilted off -n, +n by up
  // to 3 zeta_crit / R and a twist up to 3 phi_crit.
  std::vector<unsigned char> flags(n, 0);
  std::vector<JkrSpringsContact> states(n);
  const double tilt = 3.0 * (2.0 - m.poisson_ratio) * like_grain_scales(m).equilibrium_radius / (16.0 * std::numbers::pi) /
                      m.grain_radius;
  for (std::size_t k = 0; k < n; ++k) {
    if (unit(rng) < 0.5) continue;
    const Vec3 d = p.position[pairs.i[k]] - p.position[pairs.j[k]];
    const Vec3 normal = d / norm(d);
    const auto tilted = [&](const Vec3& v) {
      const Vec3 t = v + tilt * Vec3{u(rng), u(rng), u(rng)};
      return t / norm(t);
    };
    flags[k] = kSlotFormed;
    states[k].springs = {tilted(-normal), tilted(normal), 3.0 / (16.0 * std::numbers::pi) * u(rng)};
    const ContactGeometry g = make_contact_geometry(d, norm(d), p.radius[pairs.i[k]], p.radius[pairs.j[k]],
                                                    p.velocity[pairs.i[k]], p.velocity[pairs.j[k]],
                                                    p.spin[pairs.i[k]], p.spin[pairs.j[k]]);
    states[k] = law.restored(g, states[k]);
  }
  const std::vector<unsigned char> flags_before = flags;
  const std::vector<JkrSpringsContact> states_before = states;
  const double dt = law.time_step();
  const GrainArrays grains = GrainArrays::of(p);
  const PairSlots slots{flags.data(), nullptr, 0};
  int forming = 0, breaking = 0, yielding = 0, held = 0, compared = 0;
  JkrSpringsModel::Lanes<kPairBlock> lanes;
  for (std::size_t next = 0; next < n;) {
    ContactBlock in;
    BlockForces out;
    next = gather_contacts(grains, uniform ? &*uniform : nullptr, pairs.i.data(), pairs.j.data(), next, n, slots, in);
    const ContactBlock gathered = in;
    evaluate_with_state(law, uniform ? &*uniform : nullptr, in, flags.data(), states.data(), dt, lanes, out);
    // The booking of the contacts still formed, at the same velocities (any will do here).
    ContactBlock formed;
    formed.count = 0;
    for (int k = 0; k < gathered.count; ++k)
      if (flags[gathered.slot[k]] & kSlotFormed) {
        const int f = formed.count++;
        for (auto [to, from] : {std::pair{formed.dx, gathered.dx}, {formed.dy, gathered.dy}, {formed.dz, gathered.dz},
                                {formed.dvx, gathered.dvx}, {formed.dvy, gathered.dvy}, {formed.dvz, gathered.dvz},
                                {formed.wix, gathered.wix}, {formed.wiy, gathered.wiy}, {formed.wiz, gathered.wiz},
                                {formed.wjx, gathered.wjx}, {formed.wjy, gathered.wjy}, {formed.wjz, gathered.wjz},
                                {formed.ri, gathered.ri}, {formed.rj, gathered.rj}, {formed.mass, gathered.mass},
                                {formed.inertia, gathered.inertia}})
          to[f] = from[k];
        formed.slot[f] = gathered.slot[k];
      }
    const Dissipation booked =
        work_lost_with_state(law, uniform ? &*uniform : nullptr, formed, states.data(), dt, lanes);
    Dissipation booked_one;
    for (int k = 0; k < gathered.count; ++k) {
      const std::uint32_t s = gathered.slot[k], i = pairs.i[s], j = pairs.j[s];
      const Vec3 d = p.position[i] - p.position[j];
      const ContactGeometry g = make_contact_geometry(d, norm(d), p.radius[i], p.radius[j], p.velocity[i],
                                                      p.velocity[j], p.spin[i], p.spin[j]);
      bool was = (flags_before[s] & kSlotFormed) != 0, now = was;
      JkrSpringsContact one = states_before[s];
      const ContactForces ref = law.evaluate(g, PairInertia::of(p.inv_mass[i], p.inv_mass[j], p.inv_inertia[i],
                                                                p.inv_inertia[j]),
                                             dt, now, one);
      ASSERT_EQ((flags[s] & kSlotFormed) != 0, now) << "pair " << s;
      EXPECT_TRUE(flags[s] & kSlotLossPending) << "pair " << s;
      forming += !was && now;
      breaking += was && !now;
      held += was && now;
      yielding += one.lost.sliding > 0.0 || one.lost.rolling > 0.0 || one.lost.twisting > 0.0;
      const Vec3 f{out.fx[k], out.fy[k], out.fz[k]}, ti{out.tix[k], out.tiy[k], out.tiz[k]},
          tj{out.tjx[k], out.tjy[k], out.tjz[k]};
      const double fscale =
          std::max({std::fabs(ref.force_i.x), std::fabs(ref.force_i.y), std::fabs(ref.force_i.z), 1e-300});
      const double tscale = std::max({std::fabs(ref.torque_i.x), std::fabs(ref.torque_i.y), std::fabs(ref.torque_i.z),
                                      std::fabs(ref.torque_j.x), std::fabs(ref.torque_j.y), std::fabs(ref.torque_j.z),
                                      1e-300});
      expect_close(f, ref.force_i, fscale, 1e-12, "force", static_cast<int>(s));
      expect_close(ti, ref.torque_i, tscale, 1e-12, "torque_i", static_cast<int>(s));
      expect_close(tj, ref.torque_j, tscale, 1e-12, "torque_j", static_cast<int>(s));
      const double escale = std::max({states_before[s].stored.total(), one.stored.total(),
                                      std::fabs(one.lost.forming), std::fabs(one.lost.breaking), 1e-300});
      EXPECT_NEAR(states[s].lost.total(), one.lost.total(), 1e-9 * escale) << "pair " << s;
      EXPECT_NEAR(states[s].lost.sliding, one.lost.sliding, 1e-9 * escale) << "pair " << s;
      EXPECT_NEAR(states[s].lost.breaking, one.lost.breaking, 1e-9 * escale) << "pair " << s;
      EXPECT_NEAR(states[s].damping_force, one.damping_force, 1e-12 * fscale) << "pair " << s;
      if (now) {
        expect_close(states[s].springs.pointer_i, one.springs.pointer_i, 1.0, 1e-12, "pointer_i", static_cast<int>(s));
        expect_close(states[s].springs.pointer_j, one.springs.pointer_j, 1.0, 1e-12, "pointer_j", static_cast<int>(s));
        booked_one += law.work_lost(g, one, dt);
      }
      ++compared;
    }
    const double wscale = std::max({std::fabs(booked_one.damping), std::fabs(booked_one.sliding),
                                    std::fabs(booked_one.rolling), std::fabs(booked_one.twisting), 1e-300});
    EXPECT_NEAR(booked.damping, booked_one.damping, 1e-12 * wscale);
    EXPECT_NEAR(booked.sliding, booked_one.sliding, 1e-12 * wscale);
    EXPECT_NEAR(booked.rolling, booked_one.rolling, 1e-12 * wscale);
    EXPECT_NEAR(booked.twisting, booked_one.twisting, 1e-12 * wscale);
  }
  // Every case occurred.
  EXPECT_GT(forming, 10);
  EXPECT_GT(breaking, 10);
  EXPECT_GT(held, 10);
  EXPECT_GT(yielding, 10);
  EXPECT_GT(compared, kPairBlock);
}

TEST(ContactKernel, JkrLanesMatchTheOneContactPathForLikeGrains) { check_jkr_lanes(false, 3); }

TEST(ContactKernel, JkrLanesMatchTheOneContactPathForUnlikeGrains) { check_jkr_lanes(true, 4); }

TEST(ContactKernel, GatheringStopsAtAFullBlockAndResumes) {
  const RandomPairs pairs = random_pairs(4 * kPairBlock, false, 7);
  const auto uniform = UniformPair::detect(pairs.grains);
  const GrainArrays grains = GrainArrays::of(pairs.grains);
  ContactBlock first, second;
  const std::size_t n = pairs.i.size();
  const std::size_t stop = gather_contacts(grains, &*uniform, pairs.i.data(), pairs.j.data(), 0, n, first);
  EXPECT_EQ(first.count, kPairBlock);
  EXPECT_LT(stop, n);
  EXPECT_EQ(first.i[kPairBlock - 1], pairs.i[stop - 1]);  // the last pair examined was the block's last contact
  gather_contacts(grains, &*uniform, pairs.i.data(), pairs.j.data(), stop, n, second);
  EXPECT_GT(second.i[0], first.i[kPairBlock - 1]);
  ContactBlock none;
  EXPECT_EQ(gather_contacts(grains, &*uniform, pairs.i.data(), pairs.j.data(), n, n, none), n);
  EXPECT_EQ(none.count, 0);
}

TEST(ContactKernel, UniformPairNeedsEveryGrainAlike) {
  Particles p = test::random_clump(silica(), 8, {1e-5, 1e-5, 1e-5}, 0.0, 0.0);
  const auto u = UniformPair::detect(p);
  ASSERT_TRUE(u.has_value());
  EXPECT_EQ(u->radii.reach, 2 * silica().grain_radius);
  EXPECT_DOUBLE_EQ(u->radii.reduced_radius, 0.5 * silica().grain_radius);
  EXPECT_DOUBLE_EQ(u->inertia.mass, p.mass[0]);
  p.inv_mass[5] *= 1.0 + 1e-15;
  EXPECT_FALSE(UniformPair::detect(p).has_value());
}

// A clump in the order the simulation stores it (along the space-filling curve):
// a part's neighbours then lie in several parts, in no particular order.
Particles curve_ordered_clump(int n, const Box& box) {
  Particles p = test::random_clump(silica(), n, {5e-5, 5e-5, 5e-5}, 0.0, 0.0, 3);
  permute(p, spatial_order(p.position, box, 2 * silica().grain_radius + 0.2e-6));
  return p;
}

// Every listed pair lands exactly once in `both` or in `own_i` of the part that
// owns i; each own_i pair's cross slot is incoming to exactly the part owning j,
// for grain j; parts tile the grains.
TEST(ForceSchedule, EveryPairOnceAndGrainsTiled) {
  const Box box{1e-4};
  const Particles p = curve_ordered_clump(1000, box);
  VerletList list(0.2e-6);
  list.build(p, box);
  for (const int parts : {1, 2, 3, 5}) {
    ForceSchedule s;
    s.build(list, p.position, box, parts);
    ASSERT_EQ(s.parts(), parts);
    std::size_t covered = 0, slots = 0;
    std::multiset<std::pair<std::uint32_t, std::uint32_t>> once;
    std::vector<std::uint32_t> slot_grain(s.cross_slots(), ~0u), slot_taken(s.cross_slots(), 0);
    for (int t = 0; t < parts; ++t) {
      const ForcePart& part = s.part(t);
      EXPECT_EQ(part.first_grain, covered);
      covered = part.last_grain;
      for (std::size_t g = part.first_grain; g < part.last_grain; ++g) ASSERT_EQ(s.owner_of(g), t);
      const auto owned = [&](std::uint32_t g) { return g >= part.first_grain && g < part.last_grain; };
      for (std::size_t k = 0; k < part.both.size(); ++k) {
        EXPECT_TRUE(owned(part.both.i[k]) && owned(part.both.j[k]));
        once.insert({part.both.i[k], part.both.j[k]});
      }
      EXPECT_EQ(part.first_cross, slots);
      ASSERT_EQ(part.own_j_part.size(), part.own_i.size());
      for (std::size_t k = 0; k < part.own_i.size(); ++k) {
        EXPECT_TRUE(owned(part.own_i.i[k]) && !owned(part.own_i.j[k]));
        once.insert({part.own_i.i[k], part.own_i.j[k]});
        slot_grain[slots++] = part.own_i.j[k];
        // This (earlier) part reads j's grain, before the sweep reaches the part owning j.
        EXPECT_EQ(part.own_j_part[k], s.owner_of(part.own_i.j[k]));
        EXPECT_LT(t, part.own_j_part[k]);
        // Sorted by j's part, in grain order within one.
        if (k > 0) {
          EXPECT_LE(part.own_j_part[k - 1], part.own_j_part[k]);
          if (part.own_j_part[k - 1] == part.own_j_part[k]) {
            EXPECT_LE(part.own_i.i[k - 1], part.own_i.i[k]);
          }
        }
      }
      for (int later = t + 1; later <= parts; ++later) {
        const std::size_t into = part.own_i_into(later);
        for (std::size_t k = 0; k < part.own_i.size(); ++k) EXPECT_EQ(k >= into, part.own_j_part[k] >= later);
      }
      // No periodic pairs here: nothing holds a part back, whichever part a thread's sweep starts from.
      EXPECT_EQ(part.highest_periodic_reader, t);
      EXPECT_EQ(part.lowest_periodic_reader, t);
      EXPECT_TRUE(part.moves_after_forces(t, 0));
      EXPECT_TRUE(part.moves_after_forces(t, t));
      for (std::size_t k = 0; k < part.incoming_grain.size(); ++k) {
        EXPECT_TRUE(owned(part.incoming_grain[k]));
        ++slot_taken.at(part.incoming_slot[k]);
      }
      EXPECT_TRUE(part.periodic.empty());
    }
    EXPECT_EQ(covered, p.size());
    EXPECT_EQ(slots, s.cross_slots());
    std::multiset<std::pair<std::uint32_t, std::uint32_t>> listed;
    for (std::size_t i = 0; i < p.size(); ++i)
      for (const std::uint32_t j : list.neighbors_of(i)) listed.insert({static_cast<std::uint32_t>(i), j});
    EXPECT_EQ(once, listed);
    if (parts == 1) EXPECT_EQ(s.cross_slots(), 0u);
    else EXPECT_GT(s.cross_slots(), 0u);
    // Every slot is read exactly once, by its pair's grain j.
    for (std::size_t k = 0; k < s.cross_slots(); ++k) EXPECT_EQ(slot_taken[k], 1u) << "slot " << k;
    for (int t = 0; t < parts; ++t)
      for (std::size_t k = 0; k < s.part(t).incoming_grain.size(); ++k)
        EXPECT_EQ(s.part(t).incoming_grain[k], slot_grain[s.part(t).incoming_slot[k]]);
  }
  EXPECT_EQ(ForceSchedule::parts_for(14400), 14);
  EXPECT_EQ(ForceSchedule::parts_for(10), 1);
}

// The face pairs of a split into threads' runs are exactly the listed pairs
// whose grains lie in different runs, each with its cross slot; for each part
// they are the tail of its own_i from cut on, numbered from first on.
TEST(ForceSchedule, FacePairsAreThePairsBetweenTheThreadsRuns) {
  const Box box{1e-4};
  const Particles p = curve_ordered_clump(3000, box);
  VerletList list(0.2e-6);
  list.build(p, box);
  ForceSchedule s;
  s.build(list, p.position, box, 7);
  for (const std::vector<int>& split : {std::vector<int>{0, 7}, {0, 3, 7}, {0, 1, 2, 7}, {0, 2, 4, 6, 7}}) {
    const auto run_of = [&](std::size_t grain) {
      return std::upper_bound(split.begin(), split.end(), s.owner_of(grain)) - split.begin() - 1;
    };
    std::set<std::pair<std::uint32_t, std::uint32_t>> expected;
    for (std::size_t i = 0; i < p.size(); ++i)
      for (const std::uint32_t j : list.neighbors_of(i))
        if (run_of(i) != run_of(j)) expected.insert({static_cast<std::uint32_t>(i), j});
    ThreadFaces faces;
    s.find_faces(split, faces);
    ASSERT_EQ(faces.size(), expected.size());
    ASSERT_EQ(faces.slot.size(), faces.size());
    if (split.size() > 2) {
      EXPECT_GT(faces.size(), 0u);
    }
    std::set<std::pair<std::uint32_t, std::uint32_t>> found;
    for (int t = 0; t < s.parts(); ++t) {
      const ForcePart& part = s.part(t);
      ASSERT_LE(faces.cut[t], part.own_i.size());
      for (std::size_t k = 0; k < part.own_i.size(); ++k) {
        const bool face = run_of(part.own_i.i[k]) != run_of(part.own_i.j[k]);
        EXPECT_EQ(face, k >= faces.cut[t]);
        if (!face) continue;
        const std::size_t f = faces.first[t] + (k - faces.cut[t]);
        ASSERT_LT(f, faces.size());
        EXPECT_EQ(faces.pairs.i[f], part.own_i.i[k]);
        EXPECT_EQ(faces.pairs.j[f], part.own_i.j[k]);
        EXPECT_EQ(faces.slot[f], part.first_cross + k);
        found.insert({faces.pairs.i[f], faces.pairs.j[f]});
      }
    }
    EXPECT_EQ(found, expected);
  }
}

// A clump straddling a corner of the periodic box: its pairs go to the periodic
// list with the image shift that makes them touch.
TEST(ForceSchedule, PairsAcrossTheBoxFacesKeepTheirImageShift) {
  const Material m = silica();
  const double side = 1e-4;
  Particles p = test::random_clump(m, 64, {0, 0, 0}, 0.0, 0.0, 5);
  for (Vec3& x : p.position) x = Vec3{Box{side}.fold(x.x), Box{side}.fold(x.y), Box{side}.fold(x.z)};
  VerletList list(0.2e-6);
  list.build(p, Box{side});
  ForceSchedule s;
  s.build(list, p.position, Box{side}, 2);
  std::size_t periodic_i = 0, periodic_j = 0;
  for (int t = 0; t < 2; ++t)
    for (const PeriodicPair& q : s.part(t).periodic) {
      periodic_i += q.write_i;
      periodic_j += q.write_j;
      const Vec3 d = p.position[q.i] - p.position[q.j] - q.shift;
      EXPECT_LT(norm(d), 2 * m.grain_radius + 0.2e-6);
      EXPECT_FALSE(q.shift == Vec3{});
    }
  EXPECT_GT(periodic_i, 0u);
  EXPECT_EQ(periodic_i, periodic_j);  // each periodic pair written once on each side
  // A periodic pair across the two parts is read by both: part 0 must wait for part 1.
  bool across = false;
  for (const PeriodicPair& q : s.part(0).periodic) across = across || !q.write_j;
  ASSERT_TRUE(across);
  EXPECT_EQ(s.part(0).highest_periodic_reader, 1);
  EXPECT_EQ(s.part(1).lowest_periodic_reader, 0);
  EXPECT_FALSE(s.part(0).moves_after_forces(0, 0));
  EXPECT_TRUE(s.part(1).moves_after_forces(1, 0));
  EXPECT_FALSE(s.part(1).moves_after_forces(1, 1));  // a thread sweeping from part 1 on: part 0 reads it
}

}  // namespace
}  // namespace dustsim
