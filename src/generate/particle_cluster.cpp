#include "generate/particle_cluster.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>
#include <optional>
#include <string>

#include "core/error.hpp"
#include "core/interrupt.hpp"

namespace dustsim {

namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();
constexpr double kTwoPi = 2.0 * std::numbers::pi;

// x wrapped into [0, 2 pi).
double wrap(double x) { return x - kTwoPi * std::floor(x / kTwoPi); }

// The first migration: p touches grain a (|p - x_a| = d). Rolls p over a along
// the great circle toward the nearest cap |x - x_b| < d of a neighbour b (caps
// of angular radius theta_b, cos theta_b = |x_b - x_a| / 2d, about the
// direction of b), to the cap's edge, where it touches b. Returns b, or
// nullopt if a has no neighbour within 2d (a one-grain aggregate).
std::optional<std::uint32_t> roll_to_second(const ContactGrid& grid, std::uint32_t a, double d, Vec3& p) {
  const std::vector<Vec3>& x = grid.positions();
  const Vec3 from = (p - x[a]) / d;
  double gap = kInf;  // the angle to roll through
  Vec3 toward;        // unit direction from a to the chosen neighbour
  std::uint32_t onto = a;
  grid.for_each_near(x[a], 2.0 * d, [&](std::uint32_t j) {
    if (j == a) return;
    const Vec3 w = x[j] - x[a];
    const double s = norm(w);
    if (!(s < 2.0 * d)) return;
    const Vec3 b = w / s;
    const double g = std::acos(std::clamp(dot(from, b), -1.0, 1.0)) - std::acos(s / (2.0 * d));
    if (g < gap) {
      gap = g;
      toward = b;
      onto = j;
    }
  });
  if (gap == kInf) return std::nullopt;
  if (gap <= 0.0) return onto;  // it landed touching two grains
  Vec3 t = toward - dot(toward, from) * from;  // along the great circle, toward b
  const double tn = norm(t);
  if (tn == 0.0) {  // b straight opposite: every great circle leads there
    Vec3 e2;
    perpendicular_basis(from, t, e2);
  } else {
    t = t / tn;
  }
  p = x[a] + d * (std::cos(gap) * from + std::sin(gap) * t);
  return onto;
}

// The second migration: p touches a and b. Rolls p round the circle of points
// d from both (centre m, radius rho, in the plane across a-b), by the shorter
// way, to the first point where it touches a third grain; false if no third
// grain comes within d of the circle.
bool roll_to_third(const ContactGrid& grid, std::uint32_t a, std::uint32_t b, double d, Vec3& p) {
  const std::vector<Vec3>& x = grid.positions();
  const Vec3 m = 0.5 * (x[a] + x[b]);
  const Vec3 axis = (x[b] - x[a]) / norm(x[b] - x[a]);
  Vec3 e1 = p - m;
  e1 -= dot(e1, axis) * axis;
  const double rho = norm(e1);
  if (rho == 0.0) return false;
  e1 = e1 / rho;
  const Vec3 e2 = cross(axis, e1);
  // Points on the circle: m + rho (cos alpha e1 + sin alpha e2); p is alpha = 0.
  double turn = kInf;  // signed angle to roll through, smallest |turn| wins
  grid.for_each_near(m, rho + d, [&](std::uint32_t j) {
    if (j == a || j == b) return;
    const Vec3 w = x[j] - m;
    const double w1 = dot(w, e1), w2 = dot(w, e2), s = std::hypot(w1, w2);
    if (s == 0.0) return;  // on the axis: as far from every point of the circle
    // |x(alpha) - x_j| < d on the arc |alpha - beta| < gamma.
    const double k = (rho * rho + norm2(w) - d * d) / (2.0 * rho * s);
    if (k >= 1.0) return;
    const double gamma = std::acos(std::max(k, -1.0)), beta = std::atan2(w2, w1);
    if (std::abs(std::remainder(beta, kTwoPi)) <= gamma) {  // touching it already
      turn = 0.0;
      return;
    }
    const double forward = wrap(beta - gamma), backward = wrap(-(beta + gamma));
    if (forward < std::abs(turn)) turn = forward;
    if (backward < std::abs(turn)) turn = -backward;
  });
  if (turn == kInf) return false;
  p = m + rho * (std::cos(turn) * e1 + std::sin(turn) * e2);
  return true;
}

}  // namespace

ParticleCluster grow_particle_cluster(const BallisticSpec& spec, int migrations) {
  check_ballistic_spec(spec);
  if (migrations < 0 || migrations > 2)
    throw InputError("migrations", std::to_string(migrations), "must be 0 (BPCA), 1 (BAM1) or 2 (BAM2)");
  const double d = spec.contact_distance;
  Random rng(spec.seed);
  ContactGrid grid(d);
  ParticleCluster out;
  grid.insert({0, 0, 0});
  out.arrival_contacts[0] = 1;
  // The centre of mass, and a bound on every grain's distance from it: raised
  // by how far the centre moves, recomputed exactly each time N doubles.
  Vec3 sum;
  double reach = 0.0;
  std::size_t exact_at = 2;
  while (grid.size() < spec.grains) {
    throw_if_interrupted("growing a cluster");
    const double n = static_cast<double>(grid.size());
    const Vec3 com = sum / n;
    const Vec3 u = rng.unit_vector();
    Vec3 e1, e2;
    perpendicular_basis(u, e1, e2);
    // Every line that can touch a grain passes within reach + d of the centre;
    // the start lies 2d beyond every grain.
    const double disc = reach + d;
    const Vec3 start = com + uniform_in_disc(rng, e1, e2, disc) - (disc + d) * u;
    ++out.trajectories;
    const std::optional<RayHit> hit = grid.first_hit(start, u);
    if (!hit) continue;
    const std::uint32_t a = hit->grain;
    const Vec3& xa = grid.positions()[a];
    const Vec3 landed = start + hit->distance * u;
    Vec3 p = xa + d * ((landed - xa) / norm(landed - xa));  // exactly d from a
    int contacts = 1;
    if (migrations >= 1) {
      if (const std::optional<std::uint32_t> b = roll_to_second(grid, a, d, p)) {
        contacts = 2;
        if (migrations == 2 && roll_to_third(grid, a, *b, d, p)) contacts = 3;
      }
    }
    ++out.arrival_contacts[contacts];
    grid.insert(p);
    sum += p;
    const Vec3 new_com = sum / (n + 1.0);
    reach = std::max(reach + norm(new_com - com), norm(p - new_com));
    if (grid.size() >= exact_at) {
      reach = 0.0;
      for (const Vec3& x : grid.positions()) reach = std::max(reach, norm(x - new_com));
      exact_at *= 2;
    }
  }
  const Vec3 com = sum / static_cast<double>(grid.size());
  out.positions = grid.positions();
  for (Vec3& x : out.positions) x -= com;
  return out;
}

}  // namespace dustsim
