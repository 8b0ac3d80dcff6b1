#include "law_setup.hpp"

#include <fmt/format.h>

#include <cmath>

#include "core/error.hpp"
#include "core/validate.hpp"
#include "io/config.hpp"

namespace dustsim::lammps {
namespace {

const char* const kStyle = "pair_style dustsim/ringl2012";

bool parse_switch(const std::string& key, const std::string& word) {
  if (word == "yes") return true;
  if (word == "no") return false;
  throw InputError(fmt::format("{} {}", kStyle, key), word, "must be yes or no");
}

}  // namespace

StyleOptions parse_style_options(const std::vector<std::string>& words) {
  StyleOptions o;
  for (std::size_t k = 0; k < words.size(); k += 2) {
    const std::string& key = words[k];
    if (k + 1 == words.size())
      throw InputError(fmt::format("{} {}", kStyle, key), "", "needs a value (yes or no; speed: m/s)");
    const std::string& word = words[k + 1];
    if (key == "adhesion") {
      o.adhesion = parse_switch(key, word);
    } else if (key == "damping") {
      o.damping = parse_switch(key, word);
    } else if (key == "friction") {
      o.friction = parse_switch(key, word);
    } else if (key == "clip") {
      o.clip = parse_switch(key, word);
    } else if (key == "speed") {
      const std::optional<double> v = parse_number(word);
      if (!v || !(*v > 0.0) || !std::isfinite(*v))
        throw InputError(fmt::format("{} speed", kStyle), word, "must be a relative speed > 0 [m/s]");
      o.speed = *v;
    } else {
      throw InputError(kStyle, key, "keywords are adhesion, damping, friction, clip (yes|no) and speed (m/s)");
    }
  }
  return o;
}

LawSettings parse_coeff(const std::string& source, const std::vector<std::string>& overrides) {
  for (const std::string& o : overrides) {
    const std::string key = o.substr(0, o.find('='));
    if (o.find('=') == std::string::npos)
      throw InputError("pair_coeff", o,
                       "after the source come key=value overrides, e.g. material.surface_energy=0.05");
    if (!key.starts_with("material.") && !key.starts_with("model."))
      throw InputError(key, o.substr(key.size() + 1),
                       "only material.* and model.* keys apply to the contact law; LAMMPS's own commands set "
                       "the box, the grains and the run");
  }
  std::vector<std::string> all;
  std::optional<std::string> file;
  if (source.ends_with(".toml")) {
    file = source;
  } else {
    all.push_back("material.preset=" + source);  // an unknown name: InputError naming the presets
  }
  all.insert(all.end(), overrides.begin(), overrides.end());
  const Config c = load_config(file, all);
  LawSettings law{c.material, c.model};
  if (law.model.contact != kRingl2012Law)
    throw InputError("model.contact", "\"" + law.model.contact + "\"",
                     "pair dustsim/ringl2012 runs the \"ringl2012\" law only: the \"jkr-dt\" law keeps a history "
                     "per contact, which needs LAMMPS's neighbour-history API (fix NEIGH_HISTORY), absent from "
                     "the LAMMPS headers this adapter is built against");
  return law;
}

ModelSettings model_for_run(const LawSettings& law, const StyleOptions& style, double dt, double speed,
                            double smallest_radius, double smallest_density) {
  ModelSettings model = law.model;
  if (style.adhesion) model.adhesion = *style.adhesion;
  if (style.damping) model.damping = *style.damping;
  if (style.friction) model.friction = *style.friction;
  if (style.clip) model.clip_repulsion = *style.clip;
  model.time_step = dt;
  Material grains = law.material;
  grains.grain_radius = smallest_radius;
  grains.density = smallest_density;
  grains.grain_radius_spread = 0.0;
  check_time_step(grains, model, speed);
  return model;
}

}  // namespace dustsim::lammps
