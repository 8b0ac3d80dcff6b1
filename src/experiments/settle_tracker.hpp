#pragma once
// The settle test run during a collision (docs/collision.md, "Settled
// outcomes"): every check_every steps it samples the fragment census and the
// contact count; the outcome is settled when, over the last window of
// simulated time,
//   1. the census (sizes of the fragments of 2 grains or more) has not changed,
//   2. the contact count has changed by at most contact_change of itself,
//   3. no fragment of more than kLargeFragment grains holds more internal
//      kinetic energy per grain than
//      internal_energy x min(E_roll, E_break), the cheapest irreversible event
//      of the contact law (at a hundredth, the chance that one contact gathers
//      enough to roll or break is negligible),
//   4. no two fragments are on course to meet before the run's end (t_end),
//      through the periodic box as well, if the box is periodic.
// The history lives in SettleState, which a checkpoint carries, so a resumed
// run decides at the same step as one that never stopped.
#include <cstdint>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "analysis/fragments.hpp"
#include "io/config.hpp"
#include "state/box.hpp"
#include "state/particles.hpp"

namespace dustsim {

struct SettleSettings {
  // The defaults are the run.* keys' (RunSpec).
  bool stop = RunSpec{}.stop_when_settled;                // end the run when settled (false: only record when)
  double window = kDefaultSettleWindow;                    // [s]
  double contact_change = RunSpec{}.settle_contact_change;  // largest relative change of the contacts over the window
  double internal_energy = RunSpec{}.settle_internal_energy;  // fraction of the event energy each fragment's
                                                              // internal motion per grain must stay below
  double event_energy = 0.0;      // min(E_roll, E_break) of the contact law [J]
  double margin = 0.0;            // bounding spheres closer than this meet [m] (two grain radii)
  bool periodic = true;           // images count in the meeting test
};

// One check's view of the state.
struct SettleSample {
  std::uint64_t step = 0;
  double time = 0.0;               // [s]
  std::uint64_t census = 0;        // census_hash
  std::size_t fragments = 0;       // of 2 grains or more
  std::size_t contacts = 0;
  double contact_change = -1.0;    // relative change since the window's first sample (-1: window not yet covered)
  double internal_energy = -1.0;   // largest internal energy per grain / (internal_energy x event_energy); -1: not evaluated
  int meeting = -1;                // 1: a pair is on course to meet, 0: none, -1: not evaluated
  bool settled = false;
};

// What the tracker carries between checks (and across a restart).
struct SettleState {
  std::vector<SettleSample> window;  // the samples of the last window, oldest first
  bool settled = false;
  std::uint64_t settled_step = 0;
  double settled_time = 0.0;
  std::uint64_t settled_census = 0;
  std::string waiting_for;           // the first criterion that failed at the last check
  bool changed_after_settle = false; // the census changed after the verdict (runs that go on)

  nlohmann::json to_json() const;
  static SettleState from_json(const nlohmann::json& j);
};

// What fragments and contacts left the simulation (open boundaries): their
// sizes and contacts count in the census as if they were still there.
struct EscapedCensus {
  std::vector<std::size_t> sizes;
  std::size_t contacts = 0;
};

class SettleTracker {
 public:
  SettleTracker(SettleSettings settings, SettleState state = {}) : settings_(settings), state_(std::move(state)) {}

  // Samples the state at `step` (time `time`, `remaining` seconds to t_end) and
  // updates the verdict; returns the sample (its `settled`: settled now or before).
  SettleSample check(const Particles& p, const Box& box, const ContactList& contacts, std::uint64_t step, double time,
                     double remaining, const EscapedCensus& escaped = {});

  bool settled() const { return state_.settled; }
  const SettleState& state() const { return state_; }
  const SettleSettings& settings() const { return settings_; }

 private:
  SettleSettings settings_;
  SettleState state_;
};

}  // namespace dustsim
