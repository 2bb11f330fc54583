// @file hard_cases.cpp: the hard-case families (see hard_cases.hpp): exact parametrisations of
// admissible states, rounded to the case's precision, with the lengths and offsets recomputed
// from the rounded positions and the velocities exact tangents of the rounded positions.
#include "hard_cases.hpp"

#include <cmath>
#include <fstream>
#include <limits>
#include <stdexcept>

namespace impactgen_hard {
namespace {

using LD = long double;
constexpr LD kPi = 3.141592653589793238462643383279502884L;

// rounds to the case's precision (the result is exactly representable in it)
struct Rounder {
  Precision precision;
  double operator()(LD x) const {
    return precision == Precision::float_ ? static_cast<double>(static_cast<float>(x))
                                          : static_cast<double>(x);
  }
};

// 10^(-j / per_decade) for j = 0, 1, ... from 10^from_exponent down to 10^to_exponent
// (or up, when to_exponent > from_exponent)
std::vector<double> log_sweep(int from_exponent, int to_exponent, int per_decade) {
  std::vector<double> out;
  const int steps = std::abs(to_exponent - from_exponent) * per_decade;
  const LD direction = to_exponent > from_exponent ? 1 : -1;
  for (int j = 0; j <= steps; ++j)
    out.push_back(static_cast<double>(
        std::pow(10.0L, static_cast<LD>(from_exponent) + direction * j / LD(per_decade))));
  return out;
}

// A planar pendulum chain pivoted at `pivot`: rod r has length lengths[r] and angle angles[r]
// from the downward vertical, and turns at rates[r]. Positions are rounded point by point, each
// from the rounded one above it; the lengths are then recomputed from the rounded positions (so
// the constraints hold to roundoff) and the velocities are the exact tangent
// v_r = v_r-1 + rates[r] perp(p_r - p_r-1) of the rounded positions, rounded.
struct Chain {
  std::vector<double> q, v0;
  std::vector<double> lengths;  // |p_r - p_r-1| of the rounded positions
};

Chain pendulum_chain(const Rounder& round, LD pivot_x, LD pivot_y, const std::vector<LD>& lengths,
                     const std::vector<LD>& angles, const std::vector<LD>& rates) {
  Chain c;
  LD px = round(pivot_x), py = round(pivot_y), vx = 0, vy = 0;
  for (std::size_t r = 0; r < lengths.size(); ++r) {
    const LD x = round(px + lengths[r] * std::sin(angles[r]));
    const LD y = round(py - lengths[r] * std::cos(angles[r]));
    const LD dx = x - px, dy = y - py;  // exact: both ends are in the precision
    c.lengths.push_back(round(std::sqrt(dx * dx + dy * dy)));
    vx += -rates[r] * dy;
    vy += rates[r] * dx;
    c.q.push_back(static_cast<double>(x));
    c.q.push_back(static_cast<double>(y));
    c.v0.push_back(round(vx));
    c.v0.push_back(round(vy));
    px = x;
    py = y;
  }
  return c;
}

// rod-length parameters l1, l2, ... and the wall offset d = x of the last point
void set_chain_parameters(HardCase& h, const Chain& c) {
  for (std::size_t r = 0; r < c.lengths.size(); ++r)
    h.parameters.emplace_back("l" + std::to_string(r + 1), c.lengths[r]);
  h.parameters.emplace_back("d", c.q[c.q.size() - 2]);
}

HardCase start(const char* model, const char* family, double parameter, Precision precision,
               const char* contact) {
  HardCase h;
  h.model = model;
  h.family = family;
  h.parameter = parameter;
  h.precision = precision;
  h.contact = contact;
  return h;
}

// --- the families ---------------------------------------------------------------------------

// A point on two spheres, centred at 0 and at c = 1.5 e on the axis e = (2, 1, -2)/3, at
// q = e + s (cos t f1 + sin t f2) (f1, f2 orthonormal, orthogonal to e): the spheres meet in a
// circle of radius s about the axis, and their normals q and q - c make an angle ~ s / 0.4 with
// antiparallel: cond(J) ~ 1/s. The axis is out of every coordinate plane, so no Gram entry is
// formed exactly. The plane's normal is 0.8 t + 0.6 e (t the circle's tangent as s -> 0, so
// nr ~ 0.64 and cond(J) carries the conditioning). v0 runs along the
// circle: c x q, exactly orthogonal to both sphere normals of the rounded q and c.
HardCase nearly_tangent_spheres(double s, Precision precision) {
  const Rounder round{precision};
  HardCase h = start("point_two_spheres", "nearly_tangent_spheres", s, precision, "plane");
  const LD e[3] = {LD(2) / 3, LD(1) / 3, LD(-2) / 3};
  const LD f1[3] = {LD(1) / std::sqrt(LD(5)), LD(-2) / std::sqrt(LD(5)), 0};  // e x (0, 0, 1)
  const LD f2[3] = {e[1] * f1[2] - e[2] * f1[1], e[2] * f1[0] - e[0] * f1[2],
                    e[0] * f1[1] - e[1] * f1[0]};
  const LD theta = 0.6L, ct = std::cos(theta), st = std::sin(theta);
  LD q[3], c[3];
  for (int i = 0; i < 3; ++i) {
    q[i] = round(e[i] + s * (ct * f1[i] + st * f2[i]));
    c[i] = round(1.5L * e[i]);
  }
  LD t[3] = {c[1] * q[2] - c[2] * q[1], c[2] * q[0] - c[0] * q[2], c[0] * q[1] - c[1] * q[0]};
  if (t[0] == 0 && t[1] == 0 && t[2] == 0) {  // q and c parallel: s is below the roundoff
    t[0] = c[1] * f1[2] - c[2] * f1[1];       // any direction orthogonal to both normals
    t[1] = c[2] * f1[0] - c[0] * f1[2];
    t[2] = c[0] * f1[1] - c[1] * f1[0];
  }
  LD n[3];  // 0.8 along the circle's tangent at s -> 0, 0.6 along the axis: nr ~ 0.64
  for (int i = 0; i < 3; ++i) n[i] = round(0.8L * (ct * f2[i] - st * f1[i]) + 0.6L * e[i]);
  const LD t_norm = std::sqrt(t[0] * t[0] + t[1] * t[1] + t[2] * t[2]);
  const LD speed = (n[0] * t[0] + n[1] * t[1] + n[2] * t[2]) > 0 ? -1.3L : 1.3L;
  LD r1 = 0, r2 = 0, along = 0;
  for (int i = 0; i < 3; ++i) {
    h.q.push_back(static_cast<double>(q[i]));
    h.v0.push_back(round(speed * t[i] / t_norm));
    r1 += q[i] * q[i];
    r2 += (q[i] - c[i]) * (q[i] - c[i]);
    along += n[i] * q[i];
  }
  h.parameters = {{"r1", round(std::sqrt(r1))},
                  {"r2", round(std::sqrt(r2))},
                  {"cx", static_cast<double>(c[0])},
                  {"cy", static_cast<double>(c[1])},
                  {"cz", static_cast<double>(c[2])},
                  {"nx", static_cast<double>(n[0])},
                  {"ny", static_cast<double>(n[1])},
                  {"nz", static_cast<double>(n[2])},
                  {"h", round(along)}};
  return h;
}

// A rigid triangle a, b, c with |ab| = 1 along the direction 0.3 rad and c at 0.35 of the way
// along ab, lifted by `height` (relative to |ab|): flat as height -> 0, where the three
// distance rows become dependent, cond(J) ~ 1/height. v0 is a rigid motion
// v_i = V + w perp(p_i - p_a), V = (0.3, -0.8), w = 0.5; vertex c strikes the floor y = h.
HardCase nearly_flat_triangle(double height, Precision precision) {
  const Rounder round{precision};
  HardCase h = start("rigid_triangle", "nearly_flat", height, precision, "floor");
  const LD phi = 0.3L, ex = std::cos(phi), ey = std::sin(phi);
  const LD ox = 0.2L, oy = 0.5L;
  const LD p[3][2] = {{round(ox), round(oy)},
                      {round(ox + ex), round(oy + ey)},
                      {round(ox + 0.35L * ex - height * ey), round(oy + 0.35L * ey + height * ex)}};
  const LD vx = 0.3L, vy = -0.8L, w = 0.5L;
  for (const auto& pi : p) {
    h.q.push_back(static_cast<double>(pi[0]));
    h.q.push_back(static_cast<double>(pi[1]));
    h.v0.push_back(round(vx - w * (pi[1] - p[0][1])));
    h.v0.push_back(round(vy + w * (pi[0] - p[0][0])));
  }
  auto dist = [&](int i, int j) {
    const LD dx = p[i][0] - p[j][0], dy = p[i][1] - p[j][1];
    return round(std::sqrt(dx * dx + dy * dy));
  };
  h.parameters = {{"lab", dist(0, 1)},
                  {"lbc", dist(1, 2)},
                  {"lca", dist(2, 0)},
                  {"h", static_cast<double>(p[2][1])}};
  return h;
}

// The double pendulum with a heavy lower bob (m2/m1 = 1e16) bent by `bend` at the middle
// joint: the rod rows of J are nearly parallel when the pendulum is straight and m1/m2 -> 0
// (cond(J) ~ 2/bend, floored at ~2.5 sqrt(m2/m1) = 2.5e8). With equal masses a straight double
// pendulum is not singular at all: the near-redundancy needs the mass ratio.
HardCase nearly_straight_double(double bend, Precision precision) {
  const Rounder round{precision};
  HardCase h = start("double_pendulum_wall", "nearly_straight", bend, precision, "wall");
  const Chain c = pendulum_chain(round, 0, 0, {1, 2}, {0.4L, 0.4L + bend}, {1, 0.7L});
  h.q = c.q;
  h.v0 = c.v0;
  h.parameters = {{"m1", round(1)}, {"m2", round(1e16L)}};
  set_chain_parameters(h, c);
  return h;
}

// The triple pendulum with masses 1e-8 : 1 : 1e8 and both joints bent by `bend`: two near
// dependencies (rod 1 with rod 2, rod 2 with rod 3) as the chain straightens.
HardCase nearly_straight_triple(double bend, Precision precision) {
  const Rounder round{precision};
  HardCase h = start("triple_pendulum_wall", "nearly_straight", bend, precision, "wall");
  const Chain c = pendulum_chain(round, 0, 0, {1, 0.8L, 0.6L},
                                 {0.35L, 0.35L + bend, 0.35L + 2 * bend}, {1, 0.7L, 0.5L});
  h.q = c.q;
  h.v0 = c.v0;
  h.parameters = {{"m1", round(1e-8L)}, {"m2", round(1)}, {"m3", round(1e8L)}};
  set_chain_parameters(h, c);
  return h;
}

// The double pendulum with m2/m1 = ratio, at a right angle (no near-dependency: a badly scaled
// J, harmless to scaling-invariant methods) or straight (the rod rows become dependent as
// m2/m1 -> infinity).
HardCase mass_ratio_double(double ratio, Precision precision, bool straight) {
  const Rounder round{precision};
  HardCase h = start("double_pendulum_wall", straight ? "mass_ratio_dependent" : "mass_ratio",
                     ratio, precision, "wall");
  const LD second = straight ? 0.4L : 0.4L + kPi / 2;
  const Chain c = pendulum_chain(round, 0, 0, {1, 2}, {0.4L, second}, {1, 0.7L});
  h.q = c.q;
  h.v0 = c.v0;
  h.parameters = {{"m1", round(1)}, {"m2", round(ratio)}};
  set_chain_parameters(h, c);
  return h;
}

// The double pendulum in joint angles (format v2, no bilateral rows) at th1 = 0.4,
// th2 = 0.4 + second (both rounded), rates (1, 0.7) (approaching: b.v0 = -(l1 cos th1 +
// 0.7 l2 cos th2) < 0 for both families), m1 = 1, m2 = m2, l1 = 1, l2 = 2 and the wall offset
// d = l1 sin th1 + l2 sin th2 of the rounded angles, rounded.
HardCase double_pendulum_angles(const char* family, double parameter, Precision precision,
                                LD second, LD m2) {
  const Rounder round{precision};
  HardCase h = start("double_pendulum_angles", family, parameter, precision, "wall");
  const LD th1 = round(0.4L), th2 = round(0.4L + second);
  h.q = {static_cast<double>(th1), static_cast<double>(th2)};
  h.v0 = {round(1), round(0.7L)};
  h.parameters = {{"m1", round(1)},
                  {"m2", round(m2)},
                  {"l1", round(1)},
                  {"l2", round(2)},
                  {"d", round(std::sin(th1) + 2 * std::sin(th2))}};
  return h;
}

// The v2 twin of nearly_straight_double (m2/m1 = 1e16, bent by `bend`): no bilateral rows, M
// itself becomes singular, its Hadamard ratio (m1 + m2 sin^2(bend)) / (m1 + m2) -> 1e-16 + bend^2.
HardCase nearly_straight_angles(double bend, Precision precision) {
  return double_pendulum_angles("nearly_straight", bend, precision, bend, 1e16L);
}

// The v2 twin of mass_ratio_double at a right angle (th2 = th1 + pi/2): nothing singular.
HardCase mass_ratio_angles(double ratio, Precision precision) {
  return double_pendulum_angles("mass_ratio", ratio, precision, kPi / 2, ratio);
}

// The double pendulum (angles 0.4, 1.1) moving almost parallel to the wall x = x2: the rates
// are (1, w2) with w2 solved so that the lower bob's x velocity is `ratio` |v0|; that
// component is then set to round(ratio |v0|) exactly (a change of the order of its rounding,
// so G v0 = 0 still holds to roundoff) so that gamma0 = -v0_x2 is exact.
HardCase grazing_double(double ratio, Precision precision) {
  const Rounder round{precision};
  HardCase h = start("double_pendulum_wall", "grazing", ratio, precision, "wall");
  const LD a = 0.4L, b = 1.1L, l1 = 1, l2 = 2;
  LD w2 = -l1 * std::cos(a) / (l2 * std::cos(b)), speed = 0;
  for (int it = 0; it < 8; ++it) {
    const LD v1x = l1 * std::cos(a), v1y = l1 * std::sin(a);
    const LD v2x = v1x + w2 * l2 * std::cos(b), v2y = v1y + w2 * l2 * std::sin(b);
    speed = std::sqrt(v1x * v1x + v1y * v1y + v2x * v2x + v2y * v2y);
    w2 = (ratio * speed - l1 * std::cos(a)) / (l2 * std::cos(b));
  }
  const Chain c = pendulum_chain(round, 0, 0, {l1, l2}, {a, b}, {1, w2});
  h.q = c.q;
  h.v0 = c.v0;
  h.v0[2] = round(ratio * speed);
  set_chain_parameters(h, c);
  return h;
}

// A point on the sphere |x| = 5 (polar angle 0.5, azimuth 0.3) striking the plane
// n.x = h through it, n = (0.3, 0.7, 1.9) (rounded: generic, so b.v sums rounded terms of size
// |b| |v0| that cancel), with v0 = e1 + kappa e2: e1 = q x n / |q x n| is tangent and parallel
// to the plane, e2 = q x e1 / |q x e1| tangent, and kappa sets b.v0 = -ratio |b| |v0|.
HardCase grazing_sphere(double ratio, Precision precision) {
  const Rounder round{precision};
  HardCase h = start("sphere_point_plane", "grazing", ratio, precision, "plane");
  const LD r = 5, alpha = 0.5L, beta = 0.3L;
  const LD q[3] = {round(r * std::sin(alpha) * std::cos(beta)),
                   round(r * std::sin(alpha) * std::sin(beta)), round(r * std::cos(alpha))};
  const LD n[3] = {round(0.3L), round(0.7L), round(1.9L)};
  auto cross = [](const LD* x, const LD* y, LD* out) {
    out[0] = x[1] * y[2] - x[2] * y[1];
    out[1] = x[2] * y[0] - x[0] * y[2];
    out[2] = x[0] * y[1] - x[1] * y[0];
    const LD norm = std::sqrt(out[0] * out[0] + out[1] * out[1] + out[2] * out[2]);
    for (int i = 0; i < 3; ++i) out[i] /= norm;
  };
  LD e1[3], e2[3];
  cross(q, n, e1);
  cross(q, e1, e2);
  const LD n_norm = std::sqrt(n[0] * n[0] + n[1] * n[1] + n[2] * n[2]),
           ne2 = n[0] * e2[0] + n[1] * e2[1] + n[2] * e2[2];
  const LD g = ratio * n_norm;
  const LD kappa = -(ne2 > 0 ? 1 : -1) * g / std::sqrt(ne2 * ne2 - g * g);
  const LD speed = 1.1L / std::sqrt(1 + kappa * kappa);
  for (int i = 0; i < 3; ++i) {
    h.q.push_back(static_cast<double>(q[i]));
    h.v0.push_back(round(speed * (e1[i] + kappa * e2[i])));
  }
  h.parameters = {{"r", round(std::sqrt(q[0] * q[0] + q[1] * q[1] + q[2] * q[2]))},
                  {"nx", static_cast<double>(n[0])},
                  {"ny", static_cast<double>(n[1])},
                  {"nz", static_cast<double>(n[2])},
                  {"h", round(n[0] * q[0] + n[1] * q[1] + n[2] * q[2])}};
  return h;
}

// The simple pendulum (angle 0.5) against a wall whose normal makes the angle `angle` with
// the rod: normal ratio sin^2(angle); the contact normal enters the span of the rod's row.
HardCase normal_in_span(double angle, Precision precision) {
  const Rounder round{precision};
  HardCase h = start("pendulum_slanted_wall", "normal_in_span", angle, precision, "wall");
  const LD a = 0.5L;
  const LD q[2] = {round(std::sin(a)), round(-std::cos(a))};
  const LD l = std::sqrt(q[0] * q[0] + q[1] * q[1]);
  const LD ux = q[0] / l, uy = q[1] / l;  // along the rod
  const LD nx = round(-ux * std::cos(LD(angle)) - uy * std::sin(LD(angle)));
  const LD ny = round(-uy * std::cos(LD(angle)) + ux * std::sin(LD(angle)));
  const LD w = -1.2L;  // v0 = w (-q_y, q_x): b.v0 = w l sin(angle) < 0
  h.q = {static_cast<double>(q[0]), static_cast<double>(q[1])};
  h.v0 = {round(-w * q[1]), round(w * q[0])};
  h.parameters = {{"l", round(l)},
                  {"nx", static_cast<double>(nx)},
                  {"ny", static_cast<double>(ny)},
                  {"c", round(-(nx * q[0] + ny * q[1]))}};
  return h;
}

// The double pendulum (angles 0.4, 1.1) pivoted at (X, -0.6 X).
HardCase large_offset(double offset, Precision precision) {
  const Rounder round{precision};
  HardCase h = start("offset_pendulum", "large_offset", offset, precision, "wall");
  const Chain c = pendulum_chain(round, offset, -0.6L * offset, {1, 2}, {0.4L, 1.1L}, {1, 0.7L});
  h.q = c.q;
  h.v0 = c.v0;
  h.parameters = {{"px", round(offset)}, {"py", round(-0.6L * offset)}};
  set_chain_parameters(h, c);
  return h;
}

}  // namespace

const char* to_string(Precision precision) {
  return precision == Precision::float_ ? "float" : "double";
}

double unit_roundoff(Precision precision) {
  return precision == Precision::float_ ? std::numeric_limits<float>::epsilon() / 2.0
                                        : std::numeric_limits<double>::epsilon() / 2;
}

const char* to_string(Method method) {
  switch (method) {
    case Method::generated_cofactor:
      return "generated_cofactor";
    case Method::generated_qr:
      return "generated_qr";
    case Method::generated_householder:
      return "generated_householder";
    case Method::generated_default:
      return "generated_default";
    case Method::generic_qr_dynamic:
      return "generic_qr_dynamic";
    case Method::generic_qr_fixed:
      return "generic_qr_fixed";
    case Method::dense_kkt_lu:
      return "dense_kkt_lu";
  }
  return "unknown";
}

const std::vector<HardFamily>& hard_families() {
  static const std::vector<HardFamily> families = [] {
    std::vector<HardFamily> f;
    f.push_back({"point_two_spheres", "nearly_tangent_spheres", "circle radius",
                 log_sweep(0, -16, 2), nearly_tangent_spheres});
    f.push_back({"rigid_triangle", "nearly_flat", "height / side", log_sweep(0, -16, 2),
                 nearly_flat_triangle});
    f.push_back({"double_pendulum_wall", "nearly_straight", "bend (rad), m2/m1 = 1e16",
                 log_sweep(0, -10, 2), nearly_straight_double});
    f.push_back({"triple_pendulum_wall", "nearly_straight", "bends (rad), m = 1e-8 : 1 : 1e8",
                 log_sweep(0, -10, 2), nearly_straight_triple});
    f.push_back({"double_pendulum_wall", "mass_ratio", "m2/m1 (rods at a right angle)",
                 log_sweep(-8, 8, 2),
                 [](double r, Precision p) { return mass_ratio_double(r, p, false); }});
    f.push_back({"double_pendulum_wall", "mass_ratio_dependent", "m2/m1 (straight)",
                 log_sweep(-8, 8, 2),
                 [](double r, Precision p) { return mass_ratio_double(r, p, true); }});
    f.push_back({"double_pendulum_angles", "nearly_straight", "bend (rad), m2/m1 = 1e16",
                 log_sweep(0, -10, 2), nearly_straight_angles});
    f.push_back({"double_pendulum_angles", "mass_ratio", "m2/m1 (rods at a right angle)",
                 log_sweep(-8, 8, 2), mass_ratio_angles});
    f.push_back({"double_pendulum_wall", "grazing", "|b.v0| / (|b| |v0|)", log_sweep(-2, -16, 2),
                 grazing_double});
    f.push_back({"sphere_point_plane", "grazing", "|b.v0| / (|b| |v0|)", log_sweep(-2, -16, 2),
                 grazing_sphere});
    f.push_back({"pendulum_slanted_wall", "normal_in_span", "angle of b to the rod (rad)",
                 log_sweep(0, -16, 2), normal_in_span});
    f.push_back({"offset_pendulum", "large_offset", "pivot offset / rod length",
                 log_sweep(0, 12, 2), large_offset});
    return f;
  }();
  return families;
}

std::string model_path(const std::string& stem) {
  std::string hard = std::string(IMPACTGEN_SOURCE_DIR) + "/models/hard/" + stem + ".toml";
  if (std::ifstream(hard).good()) return hard;
  return std::string(IMPACTGEN_SOURCE_DIR) + "/models/" + stem + ".toml";
}

}  // namespace impactgen_hard
