// @file embedded_compare.cpp: checks the Cortex-M4 firmware's output against the same routines
// run on this host (examples/cortex_m4/impact_cases.hpp, built with -ffp-contract=off):
//   1. every embedded state is admissible up to its rounding to float (or built for another
//      status), and every routine returns the state's expected status in float and in double;
//   2. firmware float == host float, bit for bit, for routines whose arithmetic is + - * / and
//      sqrt only (IEEE 754 rounds each correctly on both targets); routines given with
//      --inexact (they call sinf, cosf, ...: newlib and glibc may differ in the last bit)
//      instead agree within twice the float error bound below;
//   3. float agrees with double within kFactor * n * conditioning * FLT_EPSILON, relative to
//      the scale of each group of values (impact_cases.hpp's Group), where n is the model's
//      number of coordinates and conditioning the float routine's own estimate; for a model in
//      generalized coordinates (format v2) velocities and normal velocities are measured in the
//      norms of its mass matrix M(q) (state_scales).
//
// Usage: embedded_compare <firmware log> [--inexact <routine>]... [--verbose]
//        embedded_compare --print     (the host float results in the firmware's line format)
#include <algorithm>
#include <array>
#include <cfloat>
#include <cinttypes>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <fstream>
#include <limits>
#include <map>
#include <set>
#include <sstream>
#include <string>
#include <utility>
#include <vector>

#include "impact_cases.hpp"
#include "model_eval.hpp"

// Bit-identity needs every float operation rounded to float, as on the Cortex-M4F (SSE does;
// x87 excess precision would not).
static_assert(FLT_EVAL_METHOD == 0, "the host must evaluate float in float");

namespace {

using cortex_m4::Group;
using cortex_m4::Values;

// The float error bound's factor. docs/generated-api.md gives the velocities' relative error as
// about n * conditioning * epsilon: a first-order estimate whose constant is of order 1. It is
// not a strict bound: v = v0 + mu R adds a correction up to 2 |v0| whose relative error is
// conditioning * epsilon times the few roundings of R and mu, and the other groups (multipliers,
// impulses, energies) take a few more operations. Measured: at most 1.4 (the cofactor pendulum's
// velocities; the format v2 routines, with M(q)'s norms for their velocities: 0.55, the compass
// gait's mu); 4 leaves a margin of about 3 and still catches any real defect, which costs
// digits (10^3 times the bound and more), not a last bit.
constexpr double kFactor = 4;
constexpr double kFloatEps = std::numeric_limits<float>::epsilon();
constexpr std::size_t kNumGroups = 7;
const char* const kGroupNames[kNumGroups] = {
    "velocity", "multiplier", "impulse", "normal_velocity", "energy", "conditioning", "flag"};

// One "result" line of the firmware.
struct FirmwareResult {
  std::string status, expected;
  std::vector<std::uint32_t> bits;
};

// the IEEE single bit pattern of x
std::uint32_t bits(float x) {
  std::uint32_t u = 0;
  std::memcpy(&u, &x, sizeof u);
  return u;
}

// the float of bit pattern u
float from_bits(std::uint32_t u) {
  float x = 0;
  std::memcpy(&x, &u, sizeof x);
  return x;
}

// the name of a status code
std::string status_name(int status) {
  return impactgen::to_string(static_cast<impactgen::ImpactStatus>(status));
}

// the firmware's results by (routine, state); `complete` tells whether the end line was seen
std::map<std::pair<std::string, std::size_t>, FirmwareResult> parse_log(const char* path,
                                                                        bool* complete) {
  std::map<std::pair<std::string, std::size_t>, FirmwareResult> out;
  std::ifstream in(path);
  std::string line;
  *complete = false;
  while (std::getline(in, line)) {
    if (line.rfind("impactgen cortex-m4 end", 0) == 0) *complete = true;
    if (line.rfind("result ", 0) != 0) continue;
    std::istringstream tokens(line.substr(7));
    std::string name, word;
    std::size_t state = 0, count = 0;
    FirmwareResult r;
    tokens >> name >> state >> r.status >> r.expected >> count;
    for (std::size_t i = 0; i < count && tokens >> word; ++i)
      r.bits.push_back(static_cast<std::uint32_t>(std::stoul(word.substr(0, 8), nullptr, 16)));
    out[{name, state}] = r;
  }
  return out;
}

// calls f(model, contacts) with the generated `struct Model` of the routine called `name` and
// the contacts its states close
template <typename F>
auto with_model(const std::string& name, F f) {
  using Contacts = std::vector<std::size_t>;
  if (name == "double_pendulum_wall.wall") return f(double_pendulum_wall::Model{}, Contacts{0});
  if (name == "pendulum_slanted_wall.wall") return f(pendulum_slanted_wall::Model{}, Contacts{0});
  if (name == "newtons_cradle.cradle") return f(newtons_cradle::Model{}, Contacts{0, 1, 2, 3});
  if (name == "skate_wall.wall") return f(skate_wall::Model{}, Contacts{0});
  if (name == "paddle_ball.paddle") return f(paddle_ball::Model{}, Contacts{0});
  if (name == "compass_gait_angles.heel") return f(compass_gait_angles::Model{}, Contacts{0});
  if (name == "rabbit_biped.strike") return f(rabbit_biped::Model{}, Contacts{0, 1});
  std::fprintf(stderr, "embedded_compare: no model for %s\n", name.c_str());
  std::exit(1);
}

// per group, the scale float errors are measured against: the largest magnitude of the double
// results, so that a value near 0 is not held to a relative bound; velocities also count v0, and
// normal velocities, rounded dot products b . v, count |b| max(|v0|, |v|) (Euclidean norms)
std::vector<double> group_scales(const Values<double>& d, const cortex_m4::State& s, std::size_t n,
                                 double normal_norm) {
  std::vector<double> scale(kNumGroups, 0.0);
  for (std::size_t i = 0; i < d.count; ++i) {
    const auto g = static_cast<std::size_t>(d.group[i]);
    scale[g] = std::max(scale[g], std::abs(d.value[i]));
  }
  double v0[cortex_m4::kMaxRecorded] = {};
  for (std::size_t i = 0; i < n; ++i) {
    v0[i] = static_cast<double>(s.v0[i]);
    scale[0] = std::max(scale[0], std::abs(v0[i]));
  }
  const double v_norm = std::max(embedded_test::norm(v0, n), embedded_test::norm(d.value, n));
  auto& normal = scale[static_cast<std::size_t>(Group::normal_velocity)];
  normal = std::max(normal, normal_norm * v_norm);
  return scale;
}

// What one state's float errors are measured against.
struct StateScales {
  embedded_test::Admissibility admissibility;  // of the state's inputs (in double)
  std::vector<double> value;                   // the scale of each recorded value, in order
};

// the admissibility of state `s` of the routine called `name` and the scale of each value of
// `d`, the double results on it: its group's scale (group_scales), except, for a format v2
// model, the velocities and normal velocities (see below)
StateScales state_scales(const std::string& name, const cortex_m4::State& s,
                         const Values<double>& d) {
  return with_model(name, [&](auto model, const std::vector<std::size_t>& contacts) {
    using Model = decltype(model);
    using E = embedded_test::Eval<Model>;
    constexpr std::size_t n = Model::kNumCoordinates;
    const cortex_m4::Inputs<Model, double> in(s);
    StateScales out;
    out.admissibility = embedded_test::admissibility<Model>(contacts, in.q, in.t, in.v0, in.params);
    const std::vector<double> group = group_scales(d, s, n, out.admissibility.normal_norm);
    for (std::size_t i = 0; i < d.count; ++i)
      out.value.push_back(group[static_cast<std::size_t>(d.group[i])]);
    if constexpr (impactgen_test::HasMassMatrix<Model>::value) {
      // Format v2: the routine is backward stable in the metric of M(q) (docs/generated-api.md,
      // format v2), so its bound n c u is on |v_float - v_double|_M relative to the largest
      // |v|_M of v0 and the results (twice the square root of a kinetic energy). Velocity i
      // takes that through |x_i| <= sqrt((M^-1)_ii) |x|_M (Cauchy-Schwarz): its scale is
      // sqrt((M^-1)_ii) max |v|_M, which also bounds every |v_i| of those vectors. Format v1's
      // componentwise max |v| would instead need the spread of M's eigenvalues in the bound
      // (RABBIT's hip position against its link angles). A normal velocity b . v errs by
      // |b . dv| <= |b|_{M^-1} |dv|_M besides the rounding of the dot product (v1's
      // |b| max |v|), so its scale also counts max_j |b_j|_{M^-1} max |v|_M. An M that is not
      // positive definite in double makes every such scale NaN, and the check fails.
      const embedded_test::Metric<n> metric(E::mass_matrix(in.q, in.t, in.params));
      const double nan = std::numeric_limits<double>::quiet_NaN();
      double v_metric = metric.norm(in.v0);
      std::vector<std::size_t> velocities;  // the indices of the velocity values: whole vectors
      for (std::size_t i = 0; i < d.count; ++i)
        if (d.group[i] == Group::velocity) velocities.push_back(i);
      for (std::size_t first = 0; first + n <= velocities.size(); first += n) {
        std::array<double, n> v{};
        for (std::size_t i = 0; i < n; ++i) v[i] = d.value[velocities[first + i]];
        v_metric = std::max(v_metric, metric.norm(v.data()));
      }
      for (std::size_t k = 0; k < velocities.size(); ++k)
        out.value[velocities[k]] =
            metric.positive_definite() ? metric.coordinate_reach(k % n) * v_metric : nan;
      double dual_normal_norm = 0;
      for (const std::size_t j : contacts) {
        std::array<double, n> b{};
        E::gradient(j, in.q, in.t, in.params, b.data());
        dual_normal_norm = std::max(dual_normal_norm, metric.dual_norm(b.data()));
      }
      for (std::size_t i = 0; i < d.count; ++i)
        if (d.group[i] == Group::normal_velocity)
          out.value[i] = metric.positive_definite()
                             ? std::max(out.value[i], dual_normal_norm * v_metric)
                             : nan;
    }
    return out;
  });
}

// The outcome of one routine over its states.
struct Summary {
  std::size_t states = 0, values = 0, identical = 0, failures = 0;
  double worst_ratio = 0;  // max |float - double| / (n cond eps scale)
  std::string worst_group = "-";
};

// checks routine `r` on every state against the firmware's results; prints failures
Summary check_routine(std::size_t r,
                      const std::map<std::pair<std::string, std::size_t>, FirmwareResult>& log,
                      bool exact, bool verbose) {
  const cortex_m4::RoutineCase<float> cf = cortex_m4::routine_case<float>(r);
  const cortex_m4::RoutineCase<double> cd = cortex_m4::routine_case<double>(r);
  Summary sum;
  auto fail = [&](std::size_t s, const char* what) {
    std::printf("FAIL %s state %zu: %s\n", cf.name, s, what);
    ++sum.failures;
  };
  for (std::size_t s = 0; s < cf.num_states; ++s) {
    const cortex_m4::State& state = cf.states[s];
    ++sum.states;
    Values<float> vf;
    Values<double> vd;
    const int status_f = cf.run(state, &vf);
    const int status_d = cd.run(state, &vd);
    if (status_f != state.expected) fail(s, ("host float status " + status_name(status_f)).c_str());
    if (status_d != state.expected)
      fail(s, ("host double status " + status_name(status_d)).c_str());
    const StateScales scales = state_scales(cf.name, state, vd);
    const embedded_test::Admissibility& a = scales.admissibility;
    if (state.expected == 0 &&
        (!(a.positions <= 2 * kFloatEps) || !(a.velocities <= 2 * kFloatEps) || !(a.approach < 0)))
      fail(s, "the state is not admissible");
    // firmware against host float
    const auto it = log.find({cf.name, s});
    if (it == log.end()) {
      fail(s, "no firmware result");
      continue;
    }
    const FirmwareResult& fw = it->second;
    if (fw.status != status_name(status_f)) fail(s, ("firmware status " + fw.status).c_str());
    if (fw.bits.size() != vf.count || vf.count > cortex_m4::kMaxRecorded) {
      fail(s, "firmware wrote a different number of values");
      continue;
    }
    const double bound = kFactor * static_cast<double>(cf.num_coordinates) *
                         static_cast<double>(vf.conditioning) * kFloatEps;
    const std::vector<double>& scale = scales.value;
    for (std::size_t i = 0; i < vf.count; ++i) {
      ++sum.values;
      const bool same = fw.bits[i] == bits(vf.value[i]);
      sum.identical += same ? 1 : 0;
      if (exact && !same) {
        std::printf("FAIL %s state %zu value %zu: firmware %08" PRIx32 " host %08" PRIx32 "\n",
                    cf.name, s, i, fw.bits[i], bits(vf.value[i]));
        ++sum.failures;
      } else if (!exact && !same) {
        const double diff =
            std::abs(static_cast<double>(from_bits(fw.bits[i])) - static_cast<double>(vf.value[i]));
        if (!(diff <= 2 * bound * scale[i])) {
          std::printf("FAIL %s state %zu value %zu: firmware and host differ by %g > %g\n", cf.name,
                      s, i, diff, 2 * bound * scale[i]);
          ++sum.failures;
        }
      }
    }
    // float against double, where the routine computed something
    if (status_f != 0 || status_d != 0) continue;
    for (std::size_t i = 0; i < vf.count; ++i) {
      const auto g = static_cast<std::size_t>(vf.group[i]);
      const double f = static_cast<double>(vf.value[i]), d = vd.value[i];
      const double err = g == static_cast<std::size_t>(Group::conditioning)
                             ? std::abs(f - d) / std::abs(d)
                             : std::abs(f - d) / (scale[i] > 0 ? scale[i] : 1.0);
      if (g == static_cast<std::size_t>(Group::flag) ? f != d : !(err <= bound)) {
        std::printf("FAIL %s state %zu value %zu (%s): float %.9g double %.17g, error %g > %g\n",
                    cf.name, s, i, kGroupNames[g], f, d, err, bound);
        ++sum.failures;
      }
      const double ratio = err / (bound / kFactor);
      if (verbose)
        std::printf("  %s state %zu value %zu (%s): error / (n cond eps) = %.3g\n", cf.name, s, i,
                    kGroupNames[g], ratio);
      if (g != static_cast<std::size_t>(Group::flag) && ratio > sum.worst_ratio) {
        sum.worst_ratio = ratio;
        sum.worst_group = kGroupNames[g];
      }
    }
  }
  return sum;
}

// prints the host float results in the firmware's "result" format
void print_host() {
  for (std::size_t r = 0; r < cortex_m4::kNumRoutines; ++r) {
    const cortex_m4::RoutineCase<float> c = cortex_m4::routine_case<float>(r);
    for (std::size_t s = 0; s < c.num_states; ++s) {
      Values<float> v;
      const int status = c.run(c.states[s], &v);
      std::printf("result %s %zu %s %s %zu", c.name, s, status_name(status).c_str(),
                  status_name(c.states[s].expected).c_str(), v.count);
      for (std::size_t i = 0; i < v.count; ++i) std::printf(" %08" PRIx32, bits(v.value[i]));
      std::printf("\n");
    }
  }
}

}  // namespace

// parses the arguments, checks every routine, prints a summary table; 0 when all passed
int main(int argc, char** argv) {
  if (argc >= 2 && std::strcmp(argv[1], "--print") == 0) {
    print_host();
    return 0;
  }
  std::set<std::string> inexact;
  bool verbose = false;
  const char* log_path = nullptr;
  for (int i = 1; i < argc; ++i) {
    if (std::strcmp(argv[i], "--inexact") == 0 && i + 1 < argc) {
      inexact.insert(argv[++i]);
    } else if (std::strcmp(argv[i], "--verbose") == 0) {
      verbose = true;
    } else {
      log_path = argv[i];
    }
  }
  if (log_path == nullptr) {
    std::fprintf(stderr,
                 "usage: embedded_compare <firmware log> [--inexact <routine>]... [--verbose]\n"
                 "       embedded_compare --print\n");
    return 2;
  }
  bool complete = false;
  const auto log = parse_log(log_path, &complete);
  std::size_t failures = complete ? 0 : 1;
  if (!complete) std::printf("FAIL the firmware log has no end line (crashed or cut short)\n");
  std::printf("%-27s  %6s  %-27s  %s\n", "routine", "states", "firmware vs host float",
              "float vs double: worst e / (n c u)");
  for (std::size_t r = 0; r < cortex_m4::kNumRoutines; ++r) {
    const char* name = cortex_m4::routine_case<float>(r).name;
    const bool exact = inexact.count(name) == 0;
    const Summary s = check_routine(r, log, exact, verbose);
    char identical[64], worst[64];
    std::snprintf(identical, sizeof identical, "%zu/%zu identical%s", s.identical, s.values,
                  exact ? "" : " (bound)");
    std::snprintf(worst, sizeof worst, "%.2f (%s)", s.worst_ratio, s.worst_group.c_str());
    std::printf("%-27s  %6zu  %-27s  %s\n", name, s.states, identical, worst);
    failures += s.failures;
  }
  std::printf(
      "e: |float - double| / scale of the value's group; n: coordinates; c: the float routine's\n"
      "conditioning; u: FLT_EPSILON. Bound: e <= %g n c u. Bits compared for every routine\n"
      "not given with --inexact.\n",
      kFactor);
  std::printf("%s: %zu failures\n", failures == 0 ? "PASS" : "FAIL", failures);
  return failures == 0 ? 0 : 1;
}
