#include "engine/contact_kernel.hpp"

#include <algorithm>
#include <cfloat>
#include <cmath>
#include <limits>
#include <numbers>

namespace dustsim {

GrainArrays GrainArrays::of(const Particles& p) {
  static_assert(sizeof(Vec3) == 3 * sizeof(double), "the kernel reads Vec3 arrays as packed doubles");
  return {&p.position.data()->x, &p.velocity.data()->x, &p.spin.data()->x,
          p.radius.data(),       p.inv_mass.data(),       p.inv_inertia.data()};
}

KernelConstants KernelConstants::of(const ContactModel& model) {
  const auto& normal = model.normal_params();
  const double pi = std::numbers::pi;
  return {4.0 / 3.0 * normal.reduced_modulus,
          normal.damping_time,
          normal.clip_at_zero ? 0.0 : -std::numeric_limits<double>::infinity(),
          4.0 * pi * model.adhesion_params().surface_energy,
          model.adhesion_on() ? 1.0 : 0.0,
          model.friction_on() ? 1.0 : 0.0,
          0.5 * model.sliding_params().shear_modulus * pi,
          model.sliding_params().regularization_rate,
          2.0 * model.rolling_params().yield_distance,
          model.rolling_params().regularization_rate,
          model.twisting_params().shear_modulus / (3.0 * pi),
          model.twisting_params().regularization_rate};
}

std::optional<UniformPair> UniformPair::detect(const Particles& p) {
  if (p.size() == 0) return std::nullopt;
  const double r = p.radius[0], im = p.inv_mass[0], ii = p.inv_inertia[0];
  for (std::size_t k = 1; k < p.size(); ++k)
    if (p.radius[k] != r || p.inv_mass[k] != im || p.inv_inertia[k] != ii) return std::nullopt;
  // The same expressions as for unlike grains, so both paths give the same bits.
  return UniformPair{r, r + r, r * r / (r + r), 2.0 / (im + im), 2.0 / (ii + ii)};
}

namespace {

// -min(eta, cap/|u|): the factor that turns a rate u into the capped linear
// resistance -min(eta |u|, cap) u/|u| (SPEC 2.3-2.5). |u| is floored at the
// smallest normal double, so u = 0 gives a finite factor and a zero result.
inline double resistance_factor(double eta, double cap, double speed) {
  return -std::min(eta, cap / std::max(speed, DBL_MIN));
}

// Pairs between a prefetch and its use: about a memory latency of gather work
// (measured at 2 x 250,000 grains, one thread: 12 to 64 all gain 25 % over none, 24-40 best;
// no change at 2 x 7200, where everything is in cache).
constexpr std::size_t kPrefetchAhead = 32;

template <bool Uniform>
std::size_t gather(const GrainArrays& g, const UniformPair& u, const std::uint32_t* __restrict pair_i,
                   const std::uint32_t* __restrict pair_j, std::size_t next, std::size_t end,
                   ContactBlock& __restrict in) {
  const double* __restrict x = g.position;
  const double* __restrict v = g.velocity;
  const double* __restrict w = g.spin;
  int m = 0;
  // Every pair is written to slot m; only a touching one advances m (no branch).
  for (; next < end && m < kPairBlock; ++next) {
    const std::uint32_t a = pair_i[next], b = pair_j[next];
    // Partner j of a pair kPrefetchAhead places on: in a large cluster it is often
    // far away in memory (where the space-filling curve jumps); ask for its lines now.
    // A 24-byte record straddles two 64-byte lines for one grain in four (offsets
    // 48 and 56 mod 64): its first and its last double. Asking for the last one
    // too gains 6-7 % at 2 x 250,000 grains (one thread) and costs 1-2 % at 2 x 7200.
    const std::size_t ahead = 3 * std::size_t{pair_j[std::min(next + kPrefetchAhead, end - 1)]};
    for (const double* array : {x, v, w}) {
      __builtin_prefetch(array + ahead);
      __builtin_prefetch(array + ahead + 2);
    }
    const std::size_t i = 3 * std::size_t{a}, j = 3 * std::size_t{b};
    const double dx = x[i] - x[j], dy = x[i + 1] - x[j + 1], dz = x[i + 2] - x[j + 2];
    double reach;
    if constexpr (Uniform) {
      reach = u.reach;
    } else {
      in.ri[m] = g.radius[a];
      in.rj[m] = g.radius[b];
      reach = in.ri[m] + in.rj[m];
      // 2 m_i m_j / (m_i + m_j) = 2 / (1/m_i + 1/m_j); the same for the moments of inertia.
      in.mass[m] = 2.0 / (g.inv_mass[a] + g.inv_mass[b]);
      in.inertia[m] = 2.0 / (g.inv_inertia[a] + g.inv_inertia[b]);
    }
    in.i[m] = a;
    in.j[m] = b;
    in.pair[m] = static_cast<std::uint32_t>(next);
    in.dx[m] = dx;
    in.dy[m] = dy;
    in.dz[m] = dz;
    in.dvx[m] = v[i] - v[j];
    in.dvy[m] = v[i + 1] - v[j + 1];
    in.dvz[m] = v[i + 2] - v[j + 2];
    in.wix[m] = w[i];
    in.wiy[m] = w[i + 1];
    in.wiz[m] = w[i + 2];
    in.wjx[m] = w[j];
    in.wjy[m] = w[j + 1];
    in.wjz[m] = w[j + 2];
    m += dx * dx + dy * dy + dz * dz < reach * reach ? 1 : 0;
  }
  in.count = m;
  return next;
}

// Copies lane `from` of every input array the law reads to lane `to`.
template <bool Uniform>
void copy_lane(ContactBlock& in, int from, int to) {
  for (double* a : {in.dx, in.dy, in.dz, in.dvx, in.dvy, in.dvz, in.wix, in.wiy, in.wiz, in.wjx, in.wjy, in.wjz})
    a[to] = a[from];
  if constexpr (!Uniform)
    for (double* a : {in.ri, in.rj, in.mass, in.inertia}) a[to] = a[from];
}

template <bool Uniform>
void evaluate(const KernelConstants& constants, const UniformPair& uniform, ContactBlock& __restrict in,
              BlockForces& __restrict out) {
  if (in.count == 0) return;
  // Whole vectors: the lanes up to the next multiple of 8 repeat lane 0.
  const int lanes = (in.count + 7) / 8 * 8;
  for (int k = in.count; k < lanes; ++k) copy_lane<Uniform>(in, 0, k);
  // The constants in locals: the compiler then knows the stores to `out` cannot
  // change them, and vectorizes.
  const KernelConstants c = constants;
  const UniformPair u = uniform;
#pragma omp simd
  for (int k = 0; k < lanes; ++k) {
    double ri, rj, reach, reduced_radius, pair_mass, pair_inertia;
    if constexpr (Uniform) {
      ri = rj = u.radius;
      reach = u.reach;
      reduced_radius = u.reduced_radius;
      pair_mass = u.mass;
      pair_inertia = u.inertia;
    } else {
      ri = in.ri[k];
      rj = in.rj[k];
      reach = ri + rj;
      reduced_radius = ri * rj / reach;
      pair_mass = in.mass[k];
      pair_inertia = in.inertia[k];
    }
    // Geometry: d = x_i - x_j, n = d/|d|, overlap delta = R_i + R_j - |d|.
    const double dx = in.dx[k], dy = in.dy[k], dz = in.dz[k];
    const double dist = std::sqrt(dx * dx + dy * dy + dz * dz);
    const double inv_dist = 1.0 / dist;
    const double nx = dx * inv_dist, ny = dy * inv_dist, nz = dz * inv_dist;
    // Gathered pairs have d^2 < (R_i + R_j)^2, yet sqrt may round d up to R_i + R_j
    // plus an ulp: floor the overlap at 0 so the contact radius is never sqrt(-x).
    const double overlap = std::max(reach - dist, 0.0);
    const double a = std::sqrt(overlap * reduced_radius);  // contact radius [m]

    // Normal force: Hertz + damping, f = 4/3 M sqrt(R_red delta) (delta + A d(delta)/dt),
    // d(delta)/dt = -(v_i - v_j) . n; minus the adhesion f_adh = 4 pi gamma R_red.
    const double dvx = in.dvx[k], dvy = in.dvy[k], dvz = in.dvz[k];
    const double vn = dvx * nx + dvy * ny + dvz * nz;
    double f_rep = c.hertz * a * (overlap - c.damping_time * vn);
    f_rep = std::max(f_rep, c.repulsion_floor);
    const double f_adh = c.adhesion_per_radius * reduced_radius;
    const double fn = f_rep - c.adhesion_on * f_adh;
    double fx = fn * nx, fy = fn * ny, fz = fn * nz;

    // Contact point at lever R - delta/2 from each centre; its velocity (i relative to j)
    // v_c = dv - (l_i w_i + l_j w_j) x n, tangential part v_t = v_c - (v_c . n) n.
    const double li = ri - 0.5 * overlap, lj = rj - 0.5 * overlap;
    const double wix = in.wix[k], wiy = in.wiy[k], wiz = in.wiz[k];
    const double wjx = in.wjx[k], wjy = in.wjy[k], wjz = in.wjz[k];
    const double sx = li * wix + lj * wjx, sy = li * wiy + lj * wjy, sz = li * wiz + lj * wjz;
    const double vcx = dvx - (sy * nz - sz * ny), vcy = dvy - (sz * nx - sx * nz), vcz = dvz - (sx * ny - sy * nx);
    const double vcn = vcx * nx + vcy * ny + vcz * nz;
    const double vtx = vcx - vcn * nx, vty = vcy - vcn * ny, vtz = vcz - vcn * nz;

    // Sliding: f_t = -min(eta_t |v_t|, 1/2 G pi a^2) v_t/|v_t|, eta_t = c m_pair / dt.
    const double slide = c.friction_on * resistance_factor(c.sliding_rate * pair_mass, c.sliding_cap_per_area * a * a,
                                                           std::sqrt(vtx * vtx + vty * vty + vtz * vtz));
    const double ftx = slide * vtx, fty = slide * vty, ftz = slide * vtz;
    fx += ftx;
    fy += fty;
    fz += ftz;
    // Its torques about the centres: -l_i n x f_t on i, -l_j n x f_t on j.
    const double cx = ny * ftz - nz * fty, cy = nz * ftx - nx * ftz, cz = nx * fty - ny * ftx;

    // Rolling: w_r = dw - (dw . n) n, torque -min(eta_r |w_r|, 2 f_adh xi) w_r/|w_r|.
    // Twisting: w_tw = (dw . n) n, torque -min(eta_tw |w_tw|, G a^3 / (3 pi)) w_tw/|w_tw|.
    const double dwx = wix - wjx, dwy = wiy - wjy, dwz = wiz - wjz;
    const double dwn = dwx * nx + dwy * ny + dwz * nz;
    const double wrx = dwx - dwn * nx, wry = dwy - dwn * ny, wrz = dwz - dwn * nz;
    const double roll =
        c.friction_on * resistance_factor(c.rolling_rate * pair_inertia, c.rolling_cap_per_adhesion * f_adh,
                                          std::sqrt(wrx * wrx + wry * wry + wrz * wrz));
    const double twist = c.friction_on * resistance_factor(c.twisting_rate * pair_inertia,
                                                           c.twisting_cap_per_volume * a * a * a, std::fabs(dwn)) *
                         dwn;
    const double kx = roll * wrx + twist * nx, ky = roll * wry + twist * ny, kz = roll * wrz + twist * nz;

    out.fx[k] = fx;
    out.fy[k] = fy;
    out.fz[k] = fz;
    out.tix[k] = kx - li * cx;
    out.tiy[k] = ky - li * cy;
    out.tiz[k] = kz - li * cz;
    out.tjx[k] = -kx - lj * cx;
    out.tjy[k] = -ky - lj * cy;
    out.tjz[k] = -kz - lj * cz;
  }
}

}  // namespace

std::size_t gather_contacts(const GrainArrays& grains, const UniformPair* uniform, const std::uint32_t* pair_i,
                            const std::uint32_t* pair_j, std::size_t next, std::size_t end, ContactBlock& block) {
  return uniform ? gather<true>(grains, *uniform, pair_i, pair_j, next, end, block)
                 : gather<false>(grains, UniformPair{}, pair_i, pair_j, next, end, block);
}

void evaluate_contacts(const KernelConstants& constants, const UniformPair* uniform, ContactBlock& block,
                       BlockForces& out) {
  if (uniform) evaluate<true>(constants, *uniform, block, out);
  else evaluate<false>(constants, UniformPair{}, block, out);
}

}  // namespace dustsim
