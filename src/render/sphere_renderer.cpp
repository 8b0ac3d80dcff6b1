#include "render/sphere_renderer.hpp"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <limits>
#include <stdexcept>

#include <fmt/core.h>

namespace dustsim::render {

namespace {

// Orthonormal camera frame: `forward` is the viewing direction, `right` and
// `up` span the screen.
struct Camera {
  Vec3 right, up, forward;
};

// A kept sphere on the screen: first in world units along the camera axes,
// then (after fitting) in pixels, with x to the right, y down and depth
// growing away from the camera.
struct Disc {
  double x, y, depth, radius;
  std::uint32_t index;  // into the caller's arrays
};

constexpr std::uint32_t kNoDisc = std::numeric_limits<std::uint32_t>::max();

// Shading: intensity = kAmbient + kDiffuse * max(0, n.L), plus a white
// Blinn-Phong highlight kSpecular * max(0, n.H)^32. Light and normals are in
// camera coordinates (right, up, towards the camera); the light comes from
// the upper left, in front.
constexpr double kAmbient = 0.25;
constexpr double kDiffuse = 0.75;
constexpr double kSpecular = 0.3;

bool finite(const Vec3& v) { return std::isfinite(v.x) && std::isfinite(v.y) && std::isfinite(v.z); }

void check_options(const RenderOptions& o) {
  if (o.width < 1 || o.height < 1) {
    throw std::invalid_argument(fmt::format("render_spheres: size {}x{}: both must be at least 1", o.width, o.height));
  }
  if (o.right_panel < 0) {
    throw std::invalid_argument(fmt::format("render_spheres: right_panel = {}: must be >= 0", o.right_panel));
  }
  if (!(o.margin >= 0.0 && o.margin < 0.5)) {
    throw std::invalid_argument(fmt::format("render_spheres: margin = {}: must be in [0, 0.5)", o.margin));
  }
  if (!finite(o.cut_centre)) throw std::invalid_argument("render_spheres: cut_centre must be finite");
}

Camera make_camera(const RenderOptions& o) {
  const double n = norm(o.view_direction);
  if (!finite(o.view_direction) || !(n > 0.0)) {
    throw std::invalid_argument("render_spheres: view_direction must be finite and non-zero");
  }
  Camera c;
  c.forward = o.view_direction / n;
  const Vec3 up = o.up - dot(o.up, c.forward) * c.forward;
  const double nu = norm(up);
  if (!finite(o.up) || !(nu > 1e-9 * norm(o.up))) {
    throw std::invalid_argument("render_spheres: up must be finite and not parallel to view_direction");
  }
  c.up = up / nu;
  c.right = cross(c.forward, c.up);
  return c;
}

int floor_to_int(double v) { return static_cast<int>(std::floor(v)); }
int ceil_to_int(double v) { return static_cast<int>(std::ceil(v)); }

// Per pixel, the depth of the nearest sphere surface seen there and which disc it is.
struct DepthBuffer {
  int width, height;
  std::vector<float> depth;
  std::vector<std::uint32_t> owner;

  DepthBuffer(int w, int h)
      : width(w), height(h), depth(static_cast<std::size_t>(w) * h, std::numeric_limits<float>::infinity()),
        owner(static_cast<std::size_t>(w) * h, kNoDisc) {}

  void offer(int i, int j, double z, std::uint32_t disc) {
    const std::size_t p = static_cast<std::size_t>(j) * width + i;
    const auto zf = static_cast<float>(z);
    if (zf < depth[p]) {
      depth[p] = zf;
      owner[p] = disc;
    }
  }
};

// Offers every pixel whose centre lies inside the disc, with the depth of the
// sphere's front surface there. A disc that covers no pixel centre offers the
// pixel holding its centre, so that tiny spheres stay visible.
void splat(const Disc& d, std::uint32_t id, DepthBuffer& buf) {
  const double r2 = d.radius * d.radius;
  bool covered = false;
  const int j0 = std::max(0, ceil_to_int(d.y - d.radius - 0.5));
  const int j1 = std::min(buf.height - 1, floor_to_int(d.y + d.radius - 0.5));
  for (int j = j0; j <= j1; ++j) {
    const double dy = j + 0.5 - d.y;
    const double h2 = r2 - dy * dy;
    if (h2 < 0.0) continue;
    const double half = std::sqrt(h2);
    const int i0 = std::max(0, ceil_to_int(d.x - half - 0.5));
    const int i1 = std::min(buf.width - 1, floor_to_int(d.x + half - 0.5));
    for (int i = i0; i <= i1; ++i) {
      const double dx = i + 0.5 - d.x;
      buf.offer(i, j, d.depth - std::sqrt(std::max(0.0, h2 - dx * dx)), id);
      covered = true;
    }
  }
  if (!covered) {
    const int i = floor_to_int(d.x), j = floor_to_int(d.y);
    if (i >= 0 && j >= 0 && i < buf.width && j < buf.height) buf.offer(i, j, d.depth - d.radius, id);
  }
}

Rgb shade(Rgb base, double nx, double ny, double nz) {
  static const Vec3 light = Vec3{-1.0, 1.0, 1.0} / std::sqrt(3.0);
  static const Vec3 half = [] {
    const Vec3 h = light + Vec3{0.0, 0.0, 1.0};
    return h / norm(h);
  }();
  const Vec3 n{nx, ny, nz};
  const double intensity = kAmbient + kDiffuse * std::max(0.0, dot(n, light));
  double spec = std::max(0.0, dot(n, half));
  for (int k = 0; k < 5; ++k) spec *= spec;  // ^32
  const double white = 255.0 * kSpecular * spec;
  auto channel = [&](std::uint8_t c) {
    return static_cast<std::uint8_t>(std::lround(std::min(255.0, c * intensity + white)));
  };
  return {channel(base.r), channel(base.g), channel(base.b)};
}


// The inputs' sizes and the options (std::invalid_argument).
void check_inputs(const std::vector<Vec3>& centres, const std::vector<double>& radii,
                  const std::vector<Rgb>& colours, const RenderOptions& options) {
  if (centres.size() != radii.size() || centres.size() != colours.size()) {
    throw std::invalid_argument(fmt::format("render_spheres: {} centres, {} radii and {} colours: sizes must be equal",
                                            centres.size(), radii.size(), colours.size()));
  }
  if (centres.size() >= kNoDisc) {
    throw std::invalid_argument(fmt::format("render_spheres: {} spheres: at most {}", centres.size(), kNoDisc - 1));
  }
  check_options(options);
  if (!options.fit_to.empty() && options.fit_to.size() != centres.size()) {
    throw std::invalid_argument(fmt::format("render_spheres: fit_to has {} flags for {} spheres", options.fit_to.size(),
                                            centres.size()));
  }
}

}  // namespace

Image render_spheres(const std::vector<Vec3>& centres, const std::vector<double>& radii,
                     const std::vector<Rgb>& colours, const RenderOptions& options) {
  check_inputs(centres, radii, colours, options);
  const Camera cam = make_camera(options);

  // Project the kept spheres onto the camera axes and find their screen bounding box.
  std::vector<Disc> discs;
  discs.reserve(centres.size());
  double xmin = std::numeric_limits<double>::infinity(), xmax = -xmin;
  double ymin = xmin, ymax = -xmin, zmin = xmin;
  for (std::size_t k = 0; k < centres.size(); ++k) {
    const Vec3& c = centres[k];
    const double r = radii[k];
    if (!finite(c)) throw std::invalid_argument(fmt::format("render_spheres: centre {} is not finite", k));
    if (!(r >= 0.0) || !std::isfinite(r)) {
      throw std::invalid_argument(fmt::format("render_spheres: radius {} = {}: must be finite and >= 0", k, r));
    }
    if (options.cut_away && dot(c - options.cut_centre, cam.forward) < 0.0) continue;
    const Disc d{dot(c, cam.right), dot(c, cam.up), dot(c, cam.forward), r, static_cast<std::uint32_t>(k)};
    zmin = std::min(zmin, d.depth - r);
    discs.push_back(d);
    if (!options.fit_to.empty() && !options.fit_to[k]) continue;
    xmin = std::min(xmin, d.x - r);
    xmax = std::max(xmax, d.x + r);
    ymin = std::min(ymin, d.y - r);
    ymax = std::max(ymax, d.y + r);
  }

  Image image(options.width + options.right_panel, options.height, options.background);
  if (discs.empty() || !(xmin <= xmax)) return image;  // nothing kept, or nothing kept to fit to

  // Fit the box into the picture less its margins, same scale on both axes.
  const double fill = 1.0 - 2.0 * options.margin;
  const double bw = xmax - xmin, bh = ymax - ymin;
  const double sx = bw > 0.0 ? fill * options.width / bw : std::numeric_limits<double>::infinity();
  const double sy = bh > 0.0 ? fill * options.height / bh : std::numeric_limits<double>::infinity();
  double scale = std::min(sx, sy);
  if (!std::isfinite(scale)) scale = 1.0;  // every sphere is a point at one place
  const double cx = 0.5 * (xmin + xmax), cy = 0.5 * (ymin + ymax);
  for (Disc& d : discs) {
    d.x = 0.5 * options.width + (d.x - cx) * scale;
    d.y = 0.5 * options.height - (d.y - cy) * scale;
    d.depth = (d.depth - zmin) * scale;
    d.radius *= scale;
  }

  DepthBuffer buf(options.width, options.height);
  for (std::size_t k = 0; k < discs.size(); ++k) splat(discs[k], static_cast<std::uint32_t>(k), buf);

  // Shade each pixel once, from the normal of the sphere it shows.
  for (int j = 0; j < buf.height; ++j) {
    for (int i = 0; i < buf.width; ++i) {
      const std::uint32_t id = buf.owner[static_cast<std::size_t>(j) * buf.width + i];
      if (id == kNoDisc) continue;
      const Disc& d = discs[id];
      double nx = 0.0, ny = 0.0, nz = 1.0;
      if (d.radius > 0.0) {
        const double ux = (i + 0.5 - d.x) / d.radius, uy = (d.y - (j + 0.5)) / d.radius;
        const double q = ux * ux + uy * uy;
        if (q < 1.0) {  // else a sub-pixel sphere painted at its centre: seen face-on
          nx = ux;
          ny = uy;
          nz = std::sqrt(1.0 - q);
        }
      }
      image.set(i, j, shade(colours[d.index], nx, ny, nz));
    }
  }
  return image;
}

}  // namespace dustsim::render
