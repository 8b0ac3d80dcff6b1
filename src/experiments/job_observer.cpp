#include "experiments/job_observer.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <csignal>

#include "core/interrupt.hpp"
#include "engine/guards.hpp"
#include "io/json_report.hpp"

namespace dustsim {

nlohmann::json summary_json(const CollisionOutcome& o, const Simulation& sim) {
  return {{"step", sim.steps()},       {"time", sim.time()},           {"n1", o.n1},
          {"n2", o.n2},                {"n_s", o.destruction},         {"x", o.asymmetry},
          {"outcome", o.outcome},      {"filling_factor", o.filling_factor},
          {"fragment_count", o.fragment_sizes.size()}, {"fragment_sizes", o.fragment_sizes},
          {"contacts", o.contacts}};
}

JobObserver::JobObserver(const std::string& dir, const Config& config, const JobOptions& options, RunContext& ctx,
                         const SettleSettings& settle, std::uint64_t total, const Simulation& sim)
    : dir_(dir), config_(config), options_(options), ctx_(ctx), total_(total),
      series_(path_in(dir, "timeseries.csv"), time_series_header(sim.books_losses()), options.resume, sim.steps()),
      settle_log_(path_in(dir, "settle.csv"), kSettleHeader, options.resume, sim.steps()),
      tracker_(settle, ctx.settle), escaped_grains_(path_in(dir, "escaped.grains"), options.resume, sim.particles()),
      last_checkpoint_(Clock::now()) {}

void JobObserver::on_thermo(const Simulation& sim, const ThermoRow& in) {
  check_health(sim, ctx_.initial_energy, ctx_.initial_kinetic);
  const ThermoRow row = without_escaped(in, ctx_);
  series_.append(thermo_csv(row));
  last_row_ = row;
  if (options_.progress) options_.progress(row, total_);
}

bool JobObserver::on_settle_check(Simulation& sim) {
  if (!sim.box().periodic) take_out_escaped(sim);
  const bool before = tracker_.settled();
  const ContactList contacts = sim.contact_pairs();
  ctx_.touched = ctx_.touched || clusters_touch(sim.particles(), contacts);
  const double remaining = static_cast<double>(total_ - std::min(total_, sim.steps())) * sim.time_step();
  EscapedCensus census;
  for (const EscapedFragment& e : ctx_.escaped) {
    census.sizes.push_back(e.summary.size);
    census.contacts += e.contacts;
  }
  const SettleSample sample =
      tracker_.check(sim.particles(), sim.box(), contacts, sim.steps(), sim.time(), remaining, census);
  settle_log_.append(settle_csv(sample));
  ctx_.settle = tracker_.state();
  const bool now_settled = !before && tracker_.settled();
  if (now_settled && !tracker_.settings().stop) {
    ctx_.at_settle = summary_json(analyze_outcome(sim.particles(), sim.box(), contacts, ctx_.escaped), sim);
    if (!ctx_.touched) ctx_.at_settle["outcome"] = kNoContact;
  }
  return now_settled && tracker_.settings().stop;
}

void JobObserver::take_out_escaped(Simulation& sim) {
  const Particles& p = sim.particles();
  const ContactList contacts = sim.contact_pairs();
  const Fragments fragments = find_fragments(p.size(), contacts);
  const auto members = fragments.members();
  std::vector<unsigned char> leaving(members.size(), 0), remove(p.size(), 0);
  bool any = false;
  for (std::size_t f = 0; f < members.size(); ++f) {
    double mass = 0.0;
    Vec3 centre;
    for (const auto i : members[f]) {
      mass += p.mass[i];
      centre += p.mass[i] * p.position[i];
    }
    if (sim.box().contains(centre / mass)) continue;
    leaving[f] = 1;
    any = true;
  }
  if (!any) return;
  std::vector<std::size_t> internal(members.size(), 0);
  for (const auto& [i, j] : contacts)
    if (leaving[fragments.label[i]]) ++internal[fragments.label[i]];
  for (std::size_t f = 0; f < members.size(); ++f) {
    if (!leaving[f]) continue;
    ctx_.escaped.push_back({summarize_fragment(p, sim.box(), members[f], 2), internal[f], sim.steps(), sim.time()});
    for (const auto i : members[f]) {
      remove[i] = 1;
      escaped_grains_.add(p, i);
    }
  }
  nlohmann::json meta = state_metadata(sim, config_.material);
  meta["kind"] = "escaped";
  // The law (state_metadata) without the fragments' contacts: `analyze` refuses a jkr-dt file without them.
  meta["fragments"] = to_json(ctx_.escaped);
  escaped_grains_.write(meta);
  const double before = sim.energies().total();
  sim.remove_grains(remove);
  ctx_.escaped_energy += before - sim.energies().total();
}

void JobObserver::on_snapshot(const Simulation& sim, double time) {
  const CollisionOutcome o = analyze_outcome(sim.particles(), sim.box(), sim.contact_pairs(), ctx_.escaped);
  write_snapshot_files(dir_, fmt::format("snapshot-{:09d}", sim.steps()), sim.particles(), sim.box(), sim.steps(),
                       time, config_.output, config_.material, o);
}

void JobObserver::on_poll(const Simulation& sim) {
  // Clusters that meet stay in contact far longer than a poll's kPollSteps
  // steps (at 5 m/s they move one grain radius, 0.76 um, in 150 ns: 3000 steps
  // of 50 ps); only a lone grain pair's rebound of a few ns, the clusters'
  // one touch, could fall between two polls.
  if (!ctx_.touched) ctx_.touched = clusters_touch(sim.particles(), sim.contact_pairs());
  int sig = interrupt_signal();
  if (sig == 0 && options_.stop_requested && options_.stop_requested()) sig = SIGINT;
  if (sig != 0) {
    check_health(sim, ctx_.initial_energy, ctx_.initial_kinetic);  // never checkpoint a broken state
    save_checkpoint(dir_, sim, config_.material, ctx_);
    throw Interrupted(sig, fmt::format("interrupted by signal {} at step {}: checkpoint written; continue with "
                                       "`dustsim collide --resume {}`",
                                       sig, sim.steps(), dir_),
                      sim.steps());
  }
  if (sim.steps() >= total_) return;
  const auto& o = config_.output;
  const bool by_steps = o.checkpoint_every > 0 && sim.steps() % static_cast<std::uint64_t>(o.checkpoint_every) == 0;
  const bool by_time = o.checkpoint_minutes > 0 && Clock::now() - last_checkpoint_ >=
                                                       std::chrono::duration<double, std::ratio<60>>(o.checkpoint_minutes);
  if (by_steps || by_time) {
    check_health(sim, ctx_.initial_energy, ctx_.initial_kinetic);
    save_checkpoint(dir_, sim, config_.material, ctx_);
    last_checkpoint_ = Clock::now();
  }
}

}  // namespace dustsim
