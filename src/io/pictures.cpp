#include "io/pictures.hpp"

#include <algorithm>

#include "render/sphere_renderer.hpp"

namespace dustsim {

namespace {

// The view: looking down -z on the collision plane (x right, y up), grains
// unwrapped around the centre of mass of all grains so a cluster that crossed
// the periodic boundary is drawn whole.
struct View {
  std::vector<Vec3> centres;
  Vec3 centre;
};

View unwrapped_view(const Particles& p, const Box& box) {
  View v;
  v.centres.resize(p.size());
  if (p.size() == 0) return v;
  // Reference: the first grain; every grain as its nearest image to it.
  const Vec3 ref = p.position[0];
  Vec3 sum;
  for (std::size_t i = 0; i < p.size(); ++i) {
    v.centres[i] = ref + box.minimum_image(p.position[i] - ref);
    sum += v.centres[i];
  }
  v.centre = sum / static_cast<double>(p.size());
  return v;
}

render::RenderOptions options(const PictureSpec& spec, const View& view, int right_panel) {
  render::RenderOptions o;
  o.width = spec.size;
  o.height = spec.size;
  o.view_direction = {0, 0, -1};
  o.up = {0, 1, 0};
  o.cut_away = spec.cut_away;
  o.cut_centre = view.centre;
  o.right_panel = right_panel;
  return o;
}

void title(render::Image& img, const PictureSpec& spec) {
  if (!spec.title.empty()) render::draw_text(img, 10, 10, spec.title, {0, 0, 0}, std::max(1, spec.size / 500));
}

}  // namespace

void render_by_origin(const std::string& path, const Particles& p, const Box& box, const PictureSpec& spec) {
  const View view = unwrapped_view(p, box);
  std::vector<render::Rgb> colours(p.size());
  for (std::size_t i = 0; i < p.size(); ++i) colours[i] = render::category_colour(p.origin[i]);
  const int scale = std::max(1, spec.size / 500);
  render::Image img = render::render_spheres(view.centres, p.radius, colours, options(spec, view, 0));
  title(img, spec);
  render::draw_legend(img, 10, spec.size - 30 * scale,
                      {{"cluster A", render::category_colour(0)}, {"cluster B", render::category_colour(1)}}, scale);
  render::write_png(img, path);
}

void render_by_value(const std::string& path, const Particles& p, const Box& box, const std::vector<double>& value,
                     double vmin, double vmax, const std::string& label, const PictureSpec& spec) {
  const View view = unwrapped_view(p, box);
  std::vector<render::Rgb> colours(p.size());
  const double span = vmax > vmin ? vmax - vmin : 1.0;
  for (std::size_t i = 0; i < p.size(); ++i) colours[i] = render::viridis((value[i] - vmin) / span);
  const int scale = std::max(1, spec.size / 500);
  const int panel = 130 * scale;
  render::Image img = render::render_spheres(view.centres, p.radius, colours, options(spec, view, panel));
  title(img, spec);
  render::draw_colour_bar(img, spec.size + 10 * scale, spec.size / 5, 16 * scale, spec.size * 3 / 5, vmin, vmax, label,
                          scale);
  render::write_png(img, path);
}

}  // namespace dustsim
