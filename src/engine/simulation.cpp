#include "engine/simulation.hpp"

#include <fmt/format.h>
#include <omp.h>

#include <algorithm>
#include <stdexcept>
#include <unordered_map>

#include "core/error.hpp"
#include "core/validate.hpp"
#include "engine/spatial_order.hpp"

namespace dustsim {

Simulation::AnyRun Simulation::run_of(const ContactLaw& law) {
  return std::visit([](const auto& l) -> AnyRun { return LawRun<std::decay_t<decltype(l)>>{l, {}}; }, law);
}

Simulation::Simulation(Particles particles, Box box, ContactLaw law, SimulationSettings settings)
    : particles_(std::move(particles)), box_(box), run_(run_of(law)), settings_(settings),
      neighbors_(settings.skin) {
  start();
  refresh();
}

Simulation::Simulation(Particles particles, Box box, ContactLaw law, SimulationSettings settings,
                       const Restart& restart)
    : particles_(std::move(particles)), box_(box), run_(run_of(law)), settings_(settings),
      neighbors_(settings.skin), steps_(restart.steps), dissipated_(restart.dissipated) {
  start();
  restore_neighbors(restart);
  reschedule();
  restore_history(restart.history);
  drift_.forget(forces_.parts());
}

void Simulation::start() {
  if (settings_.threads <= 0) settings_.threads = omp_get_max_threads();
  std::visit(
      [&](const auto& run) {
        using Law = std::decay_t<decltype(run.law)>;
        time_step_ = run.law.time_step();
        books_losses_ = settings_.energy_by_mechanism;
        double largest = 0.0;
        for (const double r : particles_.radius) largest = std::max(largest, r);
        const double range = run.law.holding_range(0.5 * largest);  // grows with R_red
        if (range > 0.0 && !(settings_.skin > range))
          throw InputError("engine.skin", format_value(settings_.skin),
                           "must exceed the " + std::string(Law::kName) + " law's critical separation " +
                               format_value(range) + " m, which a formed contact may stretch to beyond touching");
      },
      run_);
}

std::string Simulation::law_name() const {
  return std::visit([](const auto& run) { return std::string(std::decay_t<decltype(run.law)>::kName); }, run_);
}

bool Simulation::keeps_pair_state() const {
  return std::visit([](const auto& run) { return dustsim::keeps_pair_state<std::decay_t<decltype(run.law)>>; },
                    run_);
}

void Simulation::restore_neighbors(const Restart& restart) {
  if (restart.reference_positions.size() != particles_.size())
    throw std::invalid_argument("restart: reference positions do not match the grains");
  neighbors_.build(restart.reference_positions, particles_.radius, box_);
  if (restart.neighbor_builds > 0) neighbors_.continue_count(restart.neighbor_builds);
}

void Simulation::restore_history(const std::vector<HistoryEntry>& entries) {
  std::visit(
      [&](auto& run) {
        using Law = std::decay_t<decltype(run.law)>;
        if constexpr (dustsim::keeps_pair_state<Law>) {
          std::vector<PairEntry<typename Law::PairState>> states;
          states.reserve(entries.size());
          for (const HistoryEntry& e : entries) {
            if (e.values.size() != Law::kStateValues)
              throw InputError("checkpoint history", fmt::format("a contact of {} values", e.values.size()),
                               fmt::format("the {} law keeps {} per contact", Law::kName, Law::kStateValues));
            states.push_back({e.id_lo, e.id_hi, Law::read_state(e.values.data())});
          }
          if (!run.history.place(states).empty())
            throw std::invalid_argument("a formed contact of the checkpoint is not among the listed pairs");
          // Each contact's state completed at the checkpoint's positions.
          for (std::size_t k = 0; k < run.history.slots(); ++k) {
            if (!run.history.formed(k)) continue;
            const std::uint32_t i = run.history.grain_i(k), j = run.history.grain_j(k);
            const Vec3 d = box_.minimum_image(particles_.position[i] - particles_.position[j]);
            const ContactGeometry g = make_contact_geometry(d, norm(d), particles_.radius[i], particles_.radius[j],
                                                            particles_.velocity[i], particles_.velocity[j],
                                                            particles_.spin[i], particles_.spin[j]);
            run.history.states()[k] = run.law.restored(g, run.history.states()[k]);
          }
          contacts_ = run.history.formed_count();
        } else if (!entries.empty()) {
          throw std::invalid_argument("restart: contact history given for a law that keeps none");
        }
      },
      run_);
}

void Simulation::refresh() {
  rebuild();
  std::visit([&](auto& run) { compute_forces(run); }, run_);
}

void Simulation::remove_grains(const std::vector<unsigned char>& remove) {
  if (remove.size() != particles_.size()) throw std::invalid_argument("remove_grains: one flag per grain expected");
  std::vector<std::uint32_t> kept;
  kept.reserve(particles_.size());
  for (std::uint32_t i = 0; i < particles_.size(); ++i)
    if (!remove[i]) kept.push_back(i);
  if (kept.size() == particles_.size()) return;
  permute(particles_, kept);
  rebuild();
}

void Simulation::rebuild() {
  if (settings_.sort_grains) {
    // Cells of the neighbour cut-off: grains in one cell end up next to each other.
    double max_radius = 0.0;
    for (const double r : particles_.radius) max_radius = std::max(max_radius, r);
    const std::vector<std::uint32_t> order = spatial_order(particles_.position, box_, 2.0 * max_radius + settings_.skin);
    bool sorted = true;
    for (std::size_t k = 0; k < order.size() && sorted; ++k) sorted = order[k] == k;
    if (!sorted) permute(particles_, order);
  }
  neighbors_.build(particles_, box_);
  reschedule();
}

void Simulation::reschedule() {
  forces_.build(neighbors_, box_, particles_, settings_.threads);
  drift_.reset(forces_.parts());
  std::visit([&](auto& run) { carry_history(run); }, run_);
}

template <class Law>
void Simulation::carry_history(LawRun<Law>& run) {
  if constexpr (dustsim::keeps_pair_state<Law>) {
    const std::vector<PairEntry<typename Law::PairState>> unlisted = run.history.build(forces_.schedule(), particles_);
    if (unlisted.empty()) return;
    // Contacts of grains taken out go with them; any other broke in the drift.
    std::unordered_map<std::uint32_t, std::uint32_t> index_of;
    for (std::uint32_t g = 0; g < particles_.size(); ++g) index_of.emplace(particles_.id[g], g);
    for (const auto& e : unlisted) {
      const auto lo = index_of.find(e.id_lo), hi = index_of.find(e.id_hi);
      if (lo == index_of.end() || hi == index_of.end()) continue;
      const std::uint32_t i = lo->second, j = hi->second;  // the entry's orientation: the lower id as i
      const Vec3 d = box_.minimum_image(particles_.position[i] - particles_.position[j]);
      const ContactGeometry g = make_contact_geometry(d, norm(d), particles_.radius[i], particles_.radius[j],
                                                      particles_.velocity[i], particles_.velocity[j],
                                                      particles_.spin[i], particles_.spin[j]);
      if (g.overlap >= -run.law.holding_range(g.reduced_radius))
        throw std::logic_error("a formed contact left the neighbour list (the skin must exceed the law's "
                               "holding range)");
      if (books_losses_) dissipated_ += run.law.break_up(g, e.contact);
    }
  } else {
    run.history.build(forces_.schedule(), particles_);
  }
}

template <class Law>
void Simulation::compute_forces(LawRun<Law>& run) {
  const LawStep<Law> law{run.law, run.history, 0.0, books_losses_};
  const int parts = forces_.parts();
  if constexpr (dustsim::keeps_pair_state<Law>)
    for (int t = 0; t < parts; ++t) forces_.evaluate_periodic_ahead(t, particles_, law);
  std::size_t contacts = 0;
  for (int t = 0; t < parts; ++t) contacts += forces_.evaluate(t, particles_, law, forces_.stored(particles_, t), false);
  for (int t = 0; t < parts; ++t) forces_.complete(t, forces_.stored(particles_, t));
  contacts_ = contacts;
  if constexpr (dustsim::keeps_pair_state<Law>) {
    // A set-up's evaluation has no second kick to wait for: what it lost (a
    // contact stretched past its range breaks) is booked now.
    if (!books_losses_) return;
    for (int t = 0; t < parts; ++t) forces_.prepare_full_step(t, particles_, 0.0);
    for (int t = 0; t < parts; ++t) forces_.book_losses(t, particles_, law, dissipated_);
  }
}

void Simulation::step() { run(1); }

// Within a run the second half kick of one step and the first of the next use
// the same forces, so they share one pass over the grains (the same additions
// in the same order as two passes: the same bits); the full-step velocities
// exist only between runs, where nothing else needs them. Between runs the
// force arrays hold every grain's complete force.
//
// A step is one sweep over the parts: part t's forces, then, where the
// schedule allows (SweepPlan), t's kicks and drift to the next step while its
// grains are still in cache; the remaining parts move after the sweep. On
// threads each thread sweeps its own run of parts; the pairs between two
// threads' runs (face pairs, force_schedule.hpp) are evaluated before the
// sweep, so only a part that another thread reads through a periodic pair
// moves after every thread is done with its forces. Each part goes through the
// same operations in the same order as in "drift all, then forces of all", on
// the same data: the same bits for any thread count. For large systems the
// sweep saves a pass over memory per step (docs/performance.md).
void Simulation::run(std::uint64_t steps) {
  if (steps == 0) return;
  std::visit([&](auto& run) { run_law(run, steps); }, run_);
}

template <class Law>
void Simulation::run_law(LawRun<Law>& run, std::uint64_t steps) {
  const LawStep<Law> law{run.law, run.history, time_step_, books_losses_};
  // The part count depends on the grain count only, which a run does not change.
  const int parts = forces_.parts();
  flags_.fit(parts);
  ThreadTeam team;
  if (settings_.threads > 1 && parts > 1) {
#pragma omp parallel num_threads(settings_.threads)
    run_steps(law, steps, team, flags_);
  } else {
    run_steps(law, steps, team, flags_);  // one thread, no parallel region: the same parts in order, the same bits
  }
  team.rethrow();
  steps_ += steps;
  std::size_t total = 0;
  for (const std::size_t c : flags_.contacts) total += c;
  contacts_ = total;
  for (const Dissipation& d : flags_.lost) dissipated_ += d;
}

template <class Law>
void Simulation::run_steps(const LawStep<Law>& law, std::uint64_t steps, ThreadTeam& team, RunFlags& flags) {
  const int me = ThreadTeam::me();
  team.once([&] {
    threads_.start(forces_.parts(), ThreadTeam::size());
    forces_.find_faces(threads_.split());
  });
  if (team.failed()) return;
  // The first half kick and drift, with the complete forces left by the set-up
  // or the previous run.
  threads_.each_part(me, [&](int t) { flags.moved[1][t] = kick_and_drift(t, forces_.stored(particles_, t), false); });
  team.wait_for_all();
  for (std::uint64_t s = 0; s < steps; ++s) {
    // A grain beyond skin/2 since the last build: a new list and schedule.
    const std::vector<unsigned char>& moved_before = flags.moved[(s + 1) % 2];
    if (std::find(moved_before.begin(), moved_before.end(), 1) != moved_before.end())
      team.once([&] {
        rebuild();
        if (forces_.parts() != static_cast<int>(moved_before.size()))
          throw std::logic_error("the part count changed within a run");
        forces_.find_faces(threads_.split());
      });
    if (team.failed()) return;
    // Forces from x(t + dt) and the half-step velocities, the half kick that
    // ends the step and, but in the last step, the next one's first half kick
    // and drift.
    evaluate_ahead(law, team);
    if (books_losses_)
      sweep_booking_losses(law, s + 1 == steps, team, flags.moved[s % 2], flags.contacts, flags.lost);
    else
      sweep(law, s + 1 == steps, team, flags.moved[s % 2], flags.contacts);
    if ((s + 1) % ThreadSchedule::kBalanceInterval == 0) {
      team.wait_for_all();  // every thread's work is timed
      team.once([&] {
        threads_.balance();
        forces_.find_faces(threads_.split());
      });
      if (team.failed()) return;
    }
  }
  // The half kick that ends the run's last step.
  // (Booking losses, the last sweep completed the forces already.)
  threads_.each_part(me, [&](int t) { final_kick(t, forces_.stored(particles_, t), books_losses_); });
}

template <class Law>
void Simulation::evaluate_ahead(const LawStep<Law>& law, ThreadTeam& team) {
  const int me = ThreadTeam::me();
  bool periodic = false;
  if constexpr (dustsim::keeps_pair_state<Law>) periodic = forces_.periodic_pairs() > 0;
  if (forces_.face_pairs() == 0 && !periodic) return;
  // The pairs between the threads' runs (each thread its share).
  if (forces_.face_pairs() > 0)
    threads_.each_face_share(me, forces_.face_pairs(), [&](std::size_t begin, std::size_t end) {
      forces_.evaluate_faces(begin, end, particles_, law);
    });
  if (periodic) threads_.each_part(me, [&](int t) { forces_.evaluate_periodic_ahead(t, particles_, law); });
  team.wait_for_all();
}

template <class Law>
void Simulation::sweep(const LawStep<Law>& law, bool last, ThreadTeam& team, std::vector<unsigned char>& moved,
                       std::vector<std::size_t>& contacts) {
  const int me = ThreadTeam::me();
  const SweepPlan plan = threads_.plan(me, forces_.schedule());
  const auto moves_now = [&](int t) { return !last && plan.moves_right_after_forces(t, forces_.schedule()); };
  threads_.each_part(me, [&](int t) {
    moved[t] = 0;
    if (moves_now(t)) {
      const ForceSlice scratch = forces_.scratch(me);
      contacts[t] = forces_.evaluate(t, particles_, law, scratch, true);
      moved[t] = kick_and_drift(t, scratch, true);
    } else {
      contacts[t] = forces_.evaluate(t, particles_, law, forces_.stored(particles_, t), true);
    }
  });
  if (last || plan.any_waits) {
    // The forces are complete before the other parts move or their cross shares are read.
    team.wait_for_all();
    if (!last)
      threads_.each_part(me, [&](int t) {
        if (!moves_now(t)) moved[t] = kick_and_drift(t, forces_.stored(particles_, t), true);
      });
  }
  // Every grain has moved before the next step's forces read them.
  if (!last) team.wait_for_all();
}

// The same step with every part's forces stored and completed before any
// grain moves (the sweep's other order: the same operations on the same data,
// the same bits), so that the losses can be booked with both grains' forces
// at hand; a run's last step leaves its forces complete for final_kick.
template <class Law>
void Simulation::sweep_booking_losses(const LawStep<Law>& law, bool last, ThreadTeam& team,
                                      std::vector<unsigned char>& moved, std::vector<std::size_t>& contacts,
                                      std::vector<Dissipation>& lost) {
  const int me = ThreadTeam::me();
  threads_.each_part(me, [&](int t) {
    moved[t] = 0;
    contacts[t] = forces_.evaluate(t, particles_, law, forces_.stored(particles_, t), true);
  });
  team.wait_for_all();
  threads_.each_part(me, [&](int t) {
    forces_.complete(t, forces_.stored(particles_, t));
    forces_.prepare_full_step(t, particles_, time_step_);
  });
  team.wait_for_all();
  threads_.each_part(me, [&](int t) { forces_.book_losses(t, particles_, law, lost[t]); });
  team.wait_for_all();
  if (last) return;
  threads_.each_part(me, [&](int t) { moved[t] = kick_and_drift(t, forces_.stored(particles_, t), true, true); });
  team.wait_for_all();
}

bool Simulation::kick_and_drift(int t, ForceSlice forces, bool finish_step, bool completed) {
  const ForcePart& part = forces_.schedule().part(t);
  if (finish_step && !completed) forces_.complete(t, forces);
  const AxisSpeeds speed = advance(particles_, part.first_grain, part.last_grain, forces, time_step_,
                                   finish_step ? 2 : 1, true, forces_.like_grains());
  return drift_.may_exceed(t, speed, time_step_, neighbors_.rebuild_distance2()) &&
         neighbors_.moved_beyond_skin(particles_.position, part.first_grain, part.last_grain);
}

void Simulation::final_kick(int t, ForceSlice forces, bool completed) {
  const ForcePart& part = forces_.schedule().part(t);
  if (!completed) forces_.complete(t, forces);
  advance(particles_, part.first_grain, part.last_grain, forces, time_step_, 1, false, forces_.like_grains());
}

std::vector<HistoryEntry> Simulation::history_entries() const {
  return std::visit(
      [](const auto& run) -> std::vector<HistoryEntry> {
        using Law = std::decay_t<decltype(run.law)>;
        std::vector<HistoryEntry> out;
        if constexpr (dustsim::keeps_pair_state<Law>) {
          for (const auto& e : run.history.entries()) {
            HistoryEntry h{e.id_lo, e.id_hi, std::vector<double>(Law::kStateValues)};
            Law::write_state(e.contact, h.values.data());
            out.push_back(std::move(h));
          }
        }
        return out;
      },
      run_);
}

std::vector<std::pair<std::uint32_t, std::uint32_t>> Simulation::contact_pairs() const {
  const Particles& p = particles_;
  std::vector<std::pair<std::uint32_t, std::uint32_t>> pairs;
  std::visit(
      [&](const auto& run) {
        if constexpr (dustsim::keeps_pair_state<std::decay_t<decltype(run.law)>>) {
          for (std::size_t k = 0; k < run.history.slots(); ++k)
            if (run.history.formed(k)) pairs.emplace_back(run.history.grain_i(k), run.history.grain_j(k));
          std::sort(pairs.begin(), pairs.end());
        } else {
          for (std::size_t i = 0; i < p.size(); ++i)
            for (const std::uint32_t j : neighbors_.neighbors_of(i)) {
              const double reach = p.radius[i] + p.radius[j];
              if (norm2(box_.minimum_image(p.position[i] - p.position[j])) < reach * reach)
                pairs.emplace_back(static_cast<std::uint32_t>(i), j);
            }
        }
      },
      run_);
  return pairs;
}

template <class Law>
double Simulation::contact_energy(const LawRun<Law>& run) const {
  const Particles& p = particles_;
  double u = 0.0;
  if constexpr (dustsim::keeps_pair_state<Law>) {
    for (std::size_t k = 0; k < run.history.slots(); ++k) {
      if (!run.history.formed(k)) continue;
      const std::uint32_t i = run.history.grain_i(k), j = run.history.grain_j(k);
      const Vec3 d = box_.minimum_image(p.position[i] - p.position[j]);
      u += run.law.contact_energy(make_contact_geometry(d, norm(d), p.radius[i], p.radius[j], p.velocity[i],
                                                        p.velocity[j], p.spin[i], p.spin[j]),
                                  run.history.states()[k]);
    }
  } else {
    for (std::size_t i = 0; i < p.size(); ++i)
      for (const std::uint32_t j : neighbors_.neighbors_of(i)) {
        const PairRadii radii = PairRadii::of(p.radius[i], p.radius[j]);
        const double d = norm(box_.minimum_image(p.position[i] - p.position[j]));
        if (d >= radii.reach) continue;
        u += run.law.contact_energy(radii.reach - d, radii.reduced_radius);
      }
  }
  return u;
}

Energies Simulation::energies() const {
  const Particles& p = particles_;
  Energies e;
  for (std::size_t i = 0; i < p.size(); ++i) {
    e.translational += 0.5 * p.mass[i] * norm2(p.velocity[i]);
    e.rotational += 0.5 / p.inv_inertia[i] * norm2(p.spin[i]);
  }
  e.contact = std::visit([&](const auto& run) { return contact_energy(run); }, run_);
  return e;
}

}  // namespace dustsim
