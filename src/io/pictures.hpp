#pragma once
// PNG pictures of grain sets, rendered by dustsim itself (src/render/).
#include <string>
#include <vector>

#include "engine/box.hpp"
#include "engine/particles.hpp"

namespace dustsim {

struct PictureSpec {
  int size = 800;          // width and height of the grain view [pixels]
  bool cut_away = false;   // remove the half nearer the camera, through the centre of mass
  std::string title;       // drawn at the top left
};

// Grains coloured by their original cluster (A blue, B orange), with a legend.
void render_by_origin(const std::string& path, const Particles& p, const Box& box, const PictureSpec& spec);

// Grains coloured by a per-grain value (e.g. local filling factor) on viridis,
// with a colour bar from vmin to vmax labelled `label`.
void render_by_value(const std::string& path, const Particles& p, const Box& box, const std::vector<double>& value,
                     double vmin, double vmax, const std::string& label, const PictureSpec& spec);

}  // namespace dustsim
