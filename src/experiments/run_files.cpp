#include "experiments/run_files.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <numbers>
#include <optional>
#include <stdexcept>
#include <unordered_map>
#include <unordered_set>

#include "contact/contact_laws.hpp"
#include "core/error.hpp"
#include "core/sphere.hpp"
#include "core/validate.hpp"
#include "engine/spatial_order.hpp"
#include "io/atomic_file.hpp"
#include "io/checkpoint.hpp"
#include "io/grain_file.hpp"
#include "io/json_report.hpp"
#include "io/pictures.hpp"
#include "io/snapshot_writers.hpp"
#include "experiments/history_json.hpp"

namespace dustsim {

std::string path_in(const std::string& dir, const std::string& name) { return (std::filesystem::path(dir) / name).string(); }

nlohmann::json state_metadata(const Simulation& sim, const Material& mat) {
  return {{"kind", "state"}, {"density", mat.density}, {"box", sim.box().side}, {"periodic", sim.box().periodic},
          {"step", sim.steps()}, {"time", sim.time()}, {"time_step", sim.time_step()},
          {"contact_law", sim.law_name()}};
}

nlohmann::json state_file_metadata(const Simulation& sim, const Material& mat) {
  nlohmann::json meta = state_metadata(sim, mat);
  if (sim.keeps_pair_state()) {
    const Particles& p = sim.particles();
    nlohmann::json contacts = nlohmann::json::array();
    for (const auto& [i, j] : sim.contact_pairs()) contacts.push_back({p.id[i], p.id[j]});
    meta["contacts"] = std::move(contacts);
  }
  return meta;
}

ContactList state_contacts(const GrainFile& file, const Box& box, const std::string& path) {
  const nlohmann::json& meta = file.metadata;
  const nlohmann::json law = meta.value("contact_law", nlohmann::json(kRingl2012Law));
  const std::optional<bool> with_state =
      law.is_string() ? law_keeps_pair_state(law.get<std::string>()) : std::optional<bool>{};
  if (!with_state) throw InputError(path, "contact_law " + law.dump(), "must be " + quoted_choices(contact_law_names()));
  if (!meta.contains("contacts")) {
    if (*with_state)
      throw InputError(path, "contact_law " + law.dump(),
                       "a state of a law with contact history needs its formed contacts (\"contacts\", written "
                       "with initial.grains and final.grains): the overlaps alone do not tell them");
    return find_contacts(file.particles, box);
  }
  const Particles& p = file.particles;
  std::unordered_map<std::uint32_t, std::uint32_t> index_of;
  for (std::uint32_t g = 0; g < p.size(); ++g) index_of.emplace(p.id[g], g);
  const nlohmann::json& list = meta["contacts"];
  if (!list.is_array()) throw InputError(path, "contacts", "an array of [id, id] pairs");
  ContactList out;
  out.reserve(list.size());
  std::unordered_set<std::uint64_t> seen;
  for (const nlohmann::json& pair : list) {
    const auto is_id = [](const nlohmann::json& v) {
      return v.is_number_unsigned() && v.get<std::uint64_t>() <= UINT32_MAX;
    };
    if (!pair.is_array() || pair.size() != 2 || !is_id(pair[0]) || !is_id(pair[1]))
      throw InputError(path, "contacts: " + pair.dump(), "each contact is a pair of grain ids [id, id]");
    const auto a = index_of.find(pair[0].get<std::uint32_t>()), b = index_of.find(pair[1].get<std::uint32_t>());
    if (a == index_of.end() || b == index_of.end() || a->second == b->second)
      throw InputError(path, "contacts: " + pair.dump(), "two different ids of the file's grains");
    const std::uint32_t lo = std::min(a->second, b->second), hi = std::max(a->second, b->second);
    if (!seen.insert((std::uint64_t{lo} << 32) | hi).second)
      throw InputError(path, "contacts: " + pair.dump(), "each contact once");
    out.emplace_back(a->second, b->second);
  }
  return out;
}

std::string time_series_header(bool by_mechanism) {
  std::string h =
      "step,time,kinetic_translational,kinetic_rotational,contact_energy,dissipated,contacts,fragments,largest_fragment";
  if (by_mechanism) h += ",lost_damping,lost_sliding,lost_rolling,lost_twisting,lost_forming,lost_breaking";
  return h + "\n";
}
const char* const kSettleHeader = "step,time,census,fragments,contacts,contact_change,internal_energy,meeting,settled\n";

std::string thermo_csv(const ThermoRow& r) {
  std::string row = fmt::format("{},{:.9g},{:.9g},{:.9g},{:.9g},{:.9g},{},{},{}", r.step, r.time,
                                r.kinetic_translational, r.kinetic_rotational, r.contact_energy, r.dissipated,
                                r.contacts, r.fragments, r.largest_fragment);
  if (const std::optional<Dissipation>& d = r.lost)
    row += fmt::format(",{:.9g},{:.9g},{:.9g},{:.9g},{:.9g},{:.9g}", d->damping, d->sliding, d->rolling, d->twisting,
                       d->forming, d->breaking);
  return row;
}

std::string settle_csv(const SettleSample& s) {
  return fmt::format("{},{:.9g},{:016x},{},{},{:.6g},{:.6g},{},{}", s.step, s.time, s.census, s.fragments,
                     s.contacts, s.contact_change, s.internal_energy, s.meeting, s.settled ? 1 : 0);
}

// The grains a picture of this state is fitted to (output.picture_frame).
std::vector<unsigned char> picture_frame(const OutputSpec& output, const CollisionOutcome& outcome) {
  if (output.picture_frame == "all") return {};
  return largest_fragments_frame(outcome.fragment_of, outcome.fragment_sizes);
}

void write_snapshot_files(const std::string& dir, const std::string& stem, const Particles& p, const Box& box,
                          std::uint64_t step, double time, const OutputSpec& output, const Material& material,
                          const CollisionOutcome& outcome) {
  if (output.dumps) {
    const SnapshotFields fields{outcome.fragment_of, outcome.local_filling_factor};
    write_lammps_dump(path_in(dir, stem + ".dump"), p, box, step, fields);
    write_extended_xyz(path_in(dir, stem + ".xyz"), p, box, time, element_symbol(material), fields);
  }
  if (output.pictures) {
    PictureSpec spec{static_cast<int>(output.image_size), false, fmt::format("t = {:.3g} s", time),
                     picture_frame(output, outcome)};
    render_by_origin(path_in(dir, stem + ".png"), p, box, spec);
  }
}

void write_trajectory_dump(const std::string& dir) {
  std::vector<std::string> frames;  // snapshot-<9-digit step>.dump: by name is by step
  for (const auto& e : std::filesystem::directory_iterator(dir)) {
    const std::string name = e.path().filename().string();
    if (name.starts_with("snapshot-") && name.ends_with(".dump")) frames.push_back(name);
  }
  std::sort(frames.begin(), frames.end());
  write_file_atomically(path_in(dir, "trajectory.dump"), [&](std::ostream& out) {
    for (const std::string& name : frames) {
      std::ifstream in(path_in(dir, name), std::ios::binary);
      if (!in) throw std::runtime_error("cannot read " + path_in(dir, name));
      out << in.rdbuf();
    }
  });
}

EscapedGrains::EscapedGrains(const std::string& path, bool resume, const Particles& in_run) : path_(path) {
  if (!resume || !std::filesystem::exists(path)) return;
  const std::unordered_set<std::uint32_t> running(in_run.id.begin(), in_run.id.end());
  grains_ = std::move(read_grain_file(path).particles);
  std::vector<std::uint32_t> kept;
  for (std::uint32_t k = 0; k < grains_.size(); ++k)
    if (!running.count(grains_.id[k])) kept.push_back(k);
  permute(grains_, kept);
}

void EscapedGrains::add(const Particles& p, std::size_t i) {
  const double density = p.mass[i] / sphere_mass(p.radius[i], 1.0);
  grains_.add(p.position[i], p.velocity[i], p.radius[i], density, p.origin[i], p.spin[i]);
  grains_.id.back() = p.id[i];
}

void EscapedGrains::write(const nlohmann::json& metadata) const { write_grain_file(path_, metadata, grains_); }

void save_checkpoint(const std::string& dir, const Simulation& sim, const Material& mat, const RunContext& ctx) {
  Checkpoint c;
  c.metadata = state_metadata(sim, mat);
  c.metadata["initial_energy"] = ctx.initial_energy;
  c.metadata["initial_kinetic"] = ctx.initial_kinetic;
  c.metadata["setup"] = ctx.setup;
  c.metadata["settle"] = ctx.settle.to_json();
  c.metadata["at_settle"] = ctx.at_settle;
  c.metadata["escaped"] = to_json(ctx.escaped);
  c.metadata["escaped_energy"] = ctx.escaped_energy;
  c.metadata["threads"] = sim.threads();
  c.metadata["code"] = version_json();
  c.metadata["trajectory"] = ctx.trajectory;
  c.metadata["touched"] = ctx.touched;
  const std::optional<double> wall = ctx.wall_seconds();
  c.metadata["wall_seconds"] = wall ? nlohmann::json(*wall) : nlohmann::json(nullptr);
  if (sim.keeps_pair_state()) c.metadata["history"] = history_to_json(sim.history_entries());
  if (sim.books_losses()) c.metadata["dissipated"] = to_json(sim.dissipated());
  c.particles = sim.particles();
  c.reference_positions = sim.neighbors().reference_positions();
  c.metadata["neighbor_builds"] = sim.neighbors().builds();
  write_checkpoint(path_in(dir, "checkpoint.bin"), c);
}


ThermoRow without_escaped(ThermoRow row, const RunContext& ctx) {
  row.dissipated -= ctx.escaped_energy;
  return row;
}

RunContext context_of(const nlohmann::json& m) {
  RunContext ctx;
  ctx.initial_energy = m.value("initial_energy", 0.0);
  ctx.initial_kinetic = m.value("initial_kinetic", 0.0);
  ctx.setup = m.value("setup", nlohmann::json::object());
  ctx.settle = SettleState::from_json(m.value("settle", nlohmann::json::object()));
  ctx.at_settle = m.value("at_settle", nlohmann::json());
  ctx.escaped = escaped_from_json(m.value("escaped", nlohmann::json::array()));
  ctx.escaped_energy = m.value("escaped_energy", 0.0);
  const nlohmann::json wall = m.value("wall_seconds", nlohmann::json(nullptr));
  ctx.wall_before = wall.is_number() ? std::optional<double>(wall.get<double>()) : std::nullopt;
  ctx.trajectory = m.value("trajectory", nlohmann::json(nullptr));
  ctx.touched = m.value("touched", true);
  return ctx;
}

}  // namespace dustsim
