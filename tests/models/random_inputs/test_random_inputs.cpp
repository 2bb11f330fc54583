// @file test_random_inputs.cpp: the status contract of every generated impact routine over
// millions of random inputs, hostile ones included: every model of models/ (ExampleModelList,
// written at configure time from the folder) and the fixtures of this folder (contacts undefined
// or never real at some finite inputs), every contact's one-contact routine and every impact
// set's routine, in double and float.
//
// Inputs. Each draw sets q, t, v0 and every parameter from one of these families (in turn):
//   typical      values of size ~1 (parameters: their defaults scaled by [0.5, 2)), t likewise;
//   special      typical, then each value replaced, with probability ~2 / (number of values), by
//                NaN, +-inf, +-max, +-min, +-denorm_min, +-0, a huge (2^[e_max/2, e_max]), tiny
//                (2^[e_min, e_min/2]) or subnormal number;
//   wild         every value of random sign and magnitude 2^e, e uniform over the whole exponent
//                range of the scalar (subnormals included), 1 in 64 of them special;
//   huge_v0      typical q and default parameters, v0 zero but one huge component (the shape of
//                the overflowing energy of issue 10: v0 = {1e160, 0, 0, 0, 0}), or all huge;
//   defaults     typical q and v0, default parameters.
// Before them, per coordinate, the reproducer of issue 10 (run_model): one huge velocity whose
// kinetic energy overflows, at q = 0 and the default parameters.
// The contract (docs/generated-api.md, "The impact routine" and "Impact sets"):
//   - the status is one of the four;
//   - non_finite_input exactly when an input the routine takes (q, t for a moving model, v0, a
//     parameter) is NaN or infinite;
//   - degenerate and non_finite_input leave *out untouched (byte for byte);
//   - ok and not_approaching write only finite values (energies too);
//   - ok: some normal velocity before is < 0, 1 / conditioning^2 within the precision
//     (conditioning_within_precision), impulses of both LCP phases >= 0 and carried_impulse
//     their sum's sign (sets);
//   - not_approaching: every normal velocity before >= 0, the velocities v0 exactly, mu, the
//     multipliers and impulses 0, the normal velocity and the energy unchanged.
// The test counts the calls per model, routine kind and status, prints them and writes them as
// JSON to $IMPACTGEN_RANDOM_INPUTS_JSON (set by ctest to the build dir); the draws per model and
// scalar are $IMPACTGEN_RANDOM_INPUTS_DRAWS (default kDefaultDraws).
#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <fstream>
#include <limits>
#include <map>
#include <nlohmann/json.hpp>
#include <string>
#include <type_traits>

#include "impactgen/impact_types.hpp"
#include "impactgen/small_lcp.hpp"
#include "model_adapter.hpp"
#include "model_lists.hpp"
#include "random_input_fixtures.hpp"
#include "seeds.hpp"
#include "type_lists.hpp"

namespace {

using impactgen::ImpactStatus;
using namespace impactgen_test;

constexpr std::size_t kDefaultDraws = 2000000;  // per model and scalar type (~15 s in Release)
constexpr std::size_t kStatuses = 4;

// the draws per model and scalar type ($IMPACTGEN_RANDOM_INPUTS_DRAWS, else kDefaultDraws)
std::size_t draws() {
  const char* text = std::getenv("IMPACTGEN_RANDOM_INPUTS_DRAWS");
  const long value = text ? std::strtol(text, nullptr, 10) : 0;
  return value > 0 ? static_cast<std::size_t>(value) : kDefaultDraws;
}

// calls per status of one model and routine kind, and the contract violations seen
struct Tally {
  std::array<std::uint64_t, kStatuses> calls{};
  std::uint64_t violations = 0;
  std::string first_violation;

  // records a violation (the first one with its description)
  void violation(const std::string& what) {
    if (violations++ == 0) first_violation = what;
  }
};

// every model's tallies: model name -> kind ("one_contact", "impact_set") -> tally
std::map<std::string, std::map<std::string, Tally>>& tallies() {
  static std::map<std::string, std::map<std::string, Tally>> all;
  return all;
}

// xoshiro256** (fast, reproducible): the random source of the draws
class Random {
 public:
  explicit Random(std::uint64_t seed) {
    for (auto& s : s_) s = seed = splitmix(seed);
  }
  // 64 random bits
  std::uint64_t next() {
    const std::uint64_t result = rotl(s_[1] * 5, 7) * 9, t = s_[1] << 17;
    s_[2] ^= s_[0], s_[3] ^= s_[1], s_[1] ^= s_[2], s_[0] ^= s_[3], s_[2] ^= t;
    s_[3] = rotl(s_[3], 45);
    return result;
  }
  // uniform in [0, n)
  std::uint64_t below(std::uint64_t n) { return next() % n; }
  // uniform in [0, 1)
  double unit() { return static_cast<double>(next() >> 11) * 0x1.0p-53; }
  // uniform in [lo, hi)
  double uniform(double lo, double hi) { return lo + (hi - lo) * unit(); }

 private:
  static std::uint64_t rotl(std::uint64_t x, int k) { return (x << k) | (x >> (64 - k)); }
  static std::uint64_t splitmix(std::uint64_t x) {
    x += 0x9e3779b97f4a7c15ull;
    x = (x ^ (x >> 30)) * 0xbf58476d1ce4e5b9ull;
    x = (x ^ (x >> 27)) * 0x94d049bb133111ebull;
    return x ^ (x >> 31);
  }
  std::uint64_t s_[4];
};

// random sign and magnitude 2^e with e uniform in [e_lo, e_hi] (ldexp: overflow and subnormals
// as the scalar rounds them)
template <typename S>
S power_of_two_scale(Random& random, int e_lo, int e_hi) {
  const S mantissa = static_cast<S>(random.uniform(0.5, 1.0));
  const int e = e_lo + static_cast<int>(random.below(static_cast<std::uint64_t>(e_hi - e_lo) + 1));
  const S value = std::ldexp(mantissa, e);
  return random.below(2) ? value : -value;
}

// one of the hostile values: non-finite, extreme, signed zero, huge, tiny or subnormal
template <typename S>
S special_value(Random& random) {
  using L = std::numeric_limits<S>;
  const S sign = random.below(2) ? S(1) : S(-1);
  switch (random.below(12)) {
    case 0:
      return L::quiet_NaN();
    case 1:
      return sign * L::infinity();
    case 2:
      return sign * L::max();
    case 3:
      return sign * L::min();
    case 4:
      return sign * L::denorm_min();
    case 5:
      return sign * S(0);
    case 6:
    case 7:
      return power_of_two_scale<S>(random, L::max_exponent / 2, L::max_exponent - 1);
    case 8:
    case 9:
      return power_of_two_scale<S>(random, L::min_exponent, L::min_exponent / 2);
    default:
      return power_of_two_scale<S>(random, L::min_exponent - L::digits + 1, L::min_exponent - 1);
  }
}

// The inputs of one call: q, t, v0 and the parameters.
template <typename M, typename S>
struct Inputs {
  std::array<S, M::kNumCoordinates> q{}, v0{};
  S t = S(0);
  typename M::template Parameters<S> params{};

  // true when an input the routines take is NaN or infinite (t only for a moving model)
  bool non_finite() const {
    bool bad = M::kUsesTime && !std::isfinite(t);
    for (std::size_t i = 0; i < M::kNumCoordinates; ++i)
      bad = bad || !std::isfinite(q[i]) || !std::isfinite(v0[i]);
    auto copy = params;
    for_each_parameter<M::kNumParameters>(copy, [&](S& x) { bad = bad || !std::isfinite(x); });
    return bad;
  }
};

constexpr int kFamilies = 5;

// draws the inputs of family `family` (the file comment lists them)
template <typename M, typename S>
Inputs<M, S> draw(Random& random, int family) {
  using L = std::numeric_limits<S>;
  constexpr std::size_t n = M::kNumCoordinates, p = M::kNumParameters;
  Inputs<M, S> in;
  auto typical = [&] { return static_cast<S>(random.uniform(-2.0, 2.0)); };
  for (std::size_t i = 0; i < n; ++i) in.q[i] = typical(), in.v0[i] = typical();
  in.t = typical();
  if (family == 0 || family == 1)
    for_each_parameter<p>(in.params, [&](S& x) { x *= static_cast<S>(random.uniform(0.5, 2.0)); });
  if (family == 1) {  // special values sprinkled over typical ones
    const std::uint64_t values = 2 * n + 1 + p;
    auto maybe = [&](S& x) {
      if (random.below(values) < 2) x = special_value<S>(random);
    };
    for (std::size_t i = 0; i < n; ++i) maybe(in.q[i]), maybe(in.v0[i]);
    maybe(in.t);
    for_each_parameter<p>(in.params, maybe);
  } else if (family == 2) {  // wild: every exponent, a few specials
    auto wild = [&](S& x) {
      x = random.below(64) == 0
              ? special_value<S>(random)
              : power_of_two_scale<S>(random, L::min_exponent - L::digits + 1, L::max_exponent - 1);
    };
    for (std::size_t i = 0; i < n; ++i) wild(in.q[i]), wild(in.v0[i]);
    wild(in.t);
    for_each_parameter<p>(in.params, wild);
  } else if (family == 3) {  // huge velocities: one component, or all
    const bool all = random.below(4) == 0;
    const std::size_t one = random.below(n);
    for (std::size_t i = 0; i < n; ++i)
      in.v0[i] = all || i == one
                     ? power_of_two_scale<S>(random, L::max_exponent / 4, L::max_exponent - 1)
                     : S(0);
  }
  return in;
}

// the number of the status (0..3), or kStatuses for a value outside the enum
std::size_t status_index(ImpactStatus status) {
  const int s = static_cast<int>(status);
  return s >= 0 && s < static_cast<int>(kStatuses) ? static_cast<std::size_t>(s) : kStatuses;
}

// true when every element is finite
template <typename A>
bool all_finite(const A& values) {
  for (const auto& x : values)
    if (!std::isfinite(x)) return false;
  return true;
}

// the contract of one one-contact call; "" when it holds, else what failed
template <typename M, typename S>
std::string one_contact_violation(const Inputs<M, S>& in, ImpactStatus status,
                                  const typename M::template ImpactResult<S>& out,
                                  const typename M::template ImpactResult<S>& before) {
  if (status_index(status) == kStatuses) return "a status outside the enum";
  if ((status == ImpactStatus::non_finite_input) != in.non_finite())
    return in.non_finite() ? "a non-finite input not reported"
                           : "non_finite_input at finite inputs";
  if (status == ImpactStatus::degenerate || status == ImpactStatus::non_finite_input)
    // bytes, padding included: both were filled with one pattern and a routine that fails
    // must write nothing (a NaN written over a NaN would compare unequal as values)
    // NOLINTNEXTLINE(bugprone-suspicious-memory-comparison)
    return std::memcmp(&out, &before, sizeof out) == 0 ? "" : "outputs written on a failure";
  const bool finite = all_finite(out.velocities_after) && all_finite(out.multipliers) &&
                      std::isfinite(out.mu) && std::isfinite(out.normal_velocity_before) &&
                      std::isfinite(out.normal_velocity_after) &&
                      std::isfinite(out.inverse_conditioning_squared);
  if (!finite)
    return std::string("a non-finite output with status ") + impactgen::to_string(status);
  if (status == ImpactStatus::ok) {
    if (!(out.normal_velocity_before < S(0))) return "ok without an approaching contact";
    if (!impactgen::conditioning_within_precision<S, M::kNumCoordinates>(
            out.inverse_conditioning_squared))
      return "ok beyond the precision (conditioning)";
    return "";
  }
  bool unchanged = out.velocities_after == in.v0 && out.mu == S(0) &&
                   out.normal_velocity_before >= S(0) &&
                   out.normal_velocity_after == out.normal_velocity_before &&
                   out.inverse_conditioning_squared == S(1);
  for (const S& lambda : out.multipliers) unchanged = unchanged && lambda == S(0);
  return unchanged ? "" : "not_approaching with changed outputs or an approaching contact";
}

// the contract of one impact-set call; "" when it holds, else what failed
template <typename M, typename S, typename Result>
std::string impact_set_violation(const Inputs<M, S>& in, ImpactStatus status, const Result& out,
                                 const Result& before) {
  if (status_index(status) == kStatuses) return "a status outside the enum";
  if ((status == ImpactStatus::non_finite_input) != in.non_finite())
    return in.non_finite() ? "a non-finite input not reported"
                           : "non_finite_input at finite inputs";
  if (status == ImpactStatus::degenerate || status == ImpactStatus::non_finite_input)
    // bytes, padding included: both were filled with one pattern and a routine that fails
    // must write nothing (a NaN written over a NaN would compare unequal as values)
    // NOLINTNEXTLINE(bugprone-suspicious-memory-comparison)
    return std::memcmp(&out, &before, sizeof out) == 0 ? "" : "outputs written on a failure";
  const bool finite =
      all_finite(out.velocities_after) && all_finite(out.velocities_inelastic) &&
      all_finite(out.lambda_phase1) && all_finite(out.lambda_phase2) &&
      all_finite(out.lambda_total) && all_finite(out.normal_velocity_before) &&
      all_finite(out.normal_velocity_after) && std::isfinite(out.kinetic_energy_before) &&
      std::isfinite(out.kinetic_energy_after) && std::isfinite(out.inverse_conditioning_squared);
  if (!finite)
    return std::string("a non-finite output with status ") + impactgen::to_string(status);
  bool approaching = false, impulses = true;
  for (std::size_t j = 0; j < out.lambda_total.size(); ++j) {
    approaching = approaching || out.normal_velocity_before[j] < S(0);
    impulses = impulses && out.lambda_phase1[j] >= S(0) && out.lambda_phase2[j] >= S(0) &&
               out.carried_impulse[j] == (out.lambda_total[j] > S(0));
  }
  if (status == ImpactStatus::ok) {
    if (!approaching) return "ok without an approaching contact";
    if (!impulses) return "ok with a negative impulse or a wrong carried_impulse";
    if (!impactgen::conditioning_within_precision<S, M::kNumCoordinates>(
            out.inverse_conditioning_squared))
      return "ok beyond the precision (conditioning)";
    return "";
  }
  bool unchanged = !approaching && out.velocities_after == in.v0 &&
                   out.velocities_inelastic == in.v0 &&
                   out.kinetic_energy_after == out.kinetic_energy_before;
  for (std::size_t j = 0; j < out.lambda_total.size(); ++j)
    unchanged = unchanged && out.lambda_total[j] == S(0) && !out.carried_impulse[j] &&
                out.normal_velocity_after[j] == out.normal_velocity_before[j];
  return unchanged ? "" : "not_approaching with changed outputs or an approaching contact";
}

// fills a result, padding included, with a byte pattern, to see whether a routine wrote it
// (both the output and its reference copy are filled so: a copy need not copy the padding)
template <typename Result>
void fill_sentinel(Result& r) {
  std::memset(static_cast<void*>(&r), 0xa5, sizeof r);
}

// describes the inputs of a failed call (the first of each tally)
template <typename M, typename S>
std::string describe(const std::string& routine, const Inputs<M, S>& in, const std::string& what) {
  std::string text = routine + ": " + what + " at q = {";
  char number[40];
  auto add = [&](S x, const char* separator) {
    std::snprintf(number, sizeof number, "%.17g%s", static_cast<double>(x), separator);
    text += number;
  };
  for (std::size_t i = 0; i < M::kNumCoordinates; ++i)
    add(in.q[i], i + 1 < M::kNumCoordinates ? ", " : "");
  text += "}, t = ";
  add(in.t, ", v0 = {");
  for (std::size_t i = 0; i < M::kNumCoordinates; ++i)
    add(in.v0[i], i + 1 < M::kNumCoordinates ? ", " : "");
  text += "}, params = {";
  auto copy = in.params;
  for_each_parameter<M::kNumParameters>(copy, [&](S& x) { add(x, " "); });
  return text + "}";
}

// calls every impact set's routine of M on the inputs and checks each result
template <typename M, typename S, typename... Sets>
void check_sets(const Inputs<M, S>& in, Tally& tally, impactgen::TypeList<Sets...>) {
  auto one = [&](auto set) {
    using Set = decltype(set);
    using Result = typename Set::template Result<S>;
    Result before, out;
    fill_sentinel(before);
    fill_sentinel(out);
    ImpactStatus status;
    if constexpr (M::kUsesTime)
      status = Set::impact(in.q.data(), in.t, in.v0.data(), in.params, &out);
    else
      status = Set::impact(in.q.data(), in.v0.data(), in.params, &out);
    ++tally.calls[std::min(status_index(status), kStatuses - 1)];
    const std::string what = impact_set_violation<M, S>(in, status, out, before);
    if (!what.empty())
      tally.violation(describe<M, S>(std::string("impact_") + Set::kName, in, what));
  };
  (one(Sets{}), ...);
  (void)one;  // a model without impact sets
}

// calls every routine of M on the inputs and checks each result
template <typename M, typename S>
void check_inputs(const Inputs<M, S>& in, Tally& one_contact, Tally& impact_set) {
  for (std::size_t c = 0; c < M::kNumContacts; ++c) {
    using Result = typename M::template ImpactResult<S>;
    Result before, out;
    fill_sentinel(before);
    fill_sentinel(out);
    const ImpactStatus status =
        TestModel<M>::impact(c, in.q.data(), in.t, in.v0.data(), in.params, &out);
    ++one_contact.calls[std::min(status_index(status), kStatuses - 1)];
    const std::string what = one_contact_violation<M, S>(in, status, out, before);
    if (!what.empty())
      one_contact.violation(describe<M, S>("impact on contact " + std::to_string(c), in, what));
  }
  check_sets<M, S>(in, impact_set, typename M::ImpactSets{});
}

// The reproducer of issue 10's overflowing energies, for every coordinate i: q = 0, the default
// parameters, v0 = 0 but v0_i = sqrt(max) * 1e6 (1.3e160 in double, as v0 = {1e160, 0, 0, 0, 0}
// on Newton's cradle), then draws() random draws, in every family in turn; every draw through
// every routine of M in scalar type S.
template <typename M, typename S>
void run_model(Tally& one_contact, Tally& impact_set, std::uint64_t seed) {
  for (std::size_t i = 0; i < M::kNumCoordinates; ++i) {
    Inputs<M, S> in;
    in.v0[i] = std::sqrt(std::numeric_limits<S>::max()) * S(1e6);
    check_inputs<M, S>(in, one_contact, impact_set);
  }
  Random random(seed);
  const std::size_t count = draws();
  for (std::size_t k = 0; k < count; ++k)
    check_inputs<M, S>(draw<M, S>(random, static_cast<int>(k % kFamilies)), one_contact,
                       impact_set);
}

// writes the tallies as JSON to $IMPACTGEN_RANDOM_INPUTS_JSON and prints them, at the end
class TallyReport : public ::testing::Environment {
 public:
  // prints and writes every tally
  void TearDown() override {
    nlohmann::ordered_json json, per_model = nlohmann::ordered_json::object();
    std::array<std::uint64_t, kStatuses> totals{};
    std::uint64_t calls = 0;
    for (const auto& [model, kinds] : tallies()) {
      for (const auto& [kind, tally] : kinds) {
        nlohmann::ordered_json counts = nlohmann::ordered_json::object();
        for (std::size_t s = 0; s < kStatuses; ++s) {
          counts[impactgen::to_string(static_cast<ImpactStatus>(s))] = tally.calls[s];
          totals[s] += tally.calls[s];
          calls += tally.calls[s];
        }
        per_model[model][kind] = counts;
        std::printf(
            "%-28s %-12s ok %9llu  not_approaching %9llu  degenerate %9llu  "
            "non_finite_input %9llu\n",
            model.c_str(), kind.c_str(), static_cast<unsigned long long>(tally.calls[0]),
            static_cast<unsigned long long>(tally.calls[1]),
            static_cast<unsigned long long>(tally.calls[2]),
            static_cast<unsigned long long>(tally.calls[3]));
      }
    }
    json["models"] = tallies().size();
    json["draws_per_model_and_scalar"] = draws();
    json["calls"] = calls;
    nlohmann::ordered_json by_status = nlohmann::ordered_json::object();
    for (std::size_t s = 0; s < kStatuses; ++s)
      by_status[impactgen::to_string(static_cast<ImpactStatus>(s))] = totals[s];
    json["calls_per_status"] = by_status;
    json["per_model"] = per_model;
    std::printf("random inputs: %zu models, %llu calls\n", tallies().size(),
                static_cast<unsigned long long>(calls));
    if (const char* path = std::getenv("IMPACTGEN_RANDOM_INPUTS_JSON"))
      std::ofstream(path) << json.dump(2) << "\n";
  }
};
const ::testing::Environment* const kReport = ::testing::AddGlobalTestEnvironment(new TallyReport);

// every model of models/, then the fixtures of this folder
using RandomInputModels = typename Concat<ExampleModelList, RandomInputFixtures>::type;

template <typename M>
class RandomInputs : public ::testing::Test {};
TYPED_TEST_SUITE(RandomInputs, typename GtestTypes<RandomInputModels>::type, TypeName);

// the seed of a model and scalar type
std::uint64_t seed_of(const std::string& name, std::uint64_t salt) {
  return name_seed(name) ^ salt;
}

TYPED_TEST(RandomInputs, StatusContractHolds) {
  using M = TypeParam;
  auto& kinds = tallies()[M::kName];
  for (const bool single : {false, true}) {
    Tally one_contact, impact_set;
    if (single)
      run_model<M, float>(one_contact, impact_set, seed_of(M::kName, 2));
    else
      run_model<M, double>(one_contact, impact_set, seed_of(M::kName, 1));
    const std::string scalar = single ? "float" : "double";
    EXPECT_EQ(one_contact.violations, 0u) << scalar << " " << one_contact.first_violation;
    EXPECT_EQ(impact_set.violations, 0u) << scalar << " " << impact_set.first_violation;
    for (std::size_t s = 0; s < kStatuses; ++s) {
      kinds["one_contact"].calls[s] += one_contact.calls[s];
      if (M::kNumImpactSets > 0) kinds["impact_set"].calls[s] += impact_set.calls[s];
    }
  }
  // the families reach every status the routines can return at finite inputs, and the input check
  EXPECT_GT(kinds["one_contact"].calls[0], 0u) << "no ok result";
  EXPECT_GT(kinds["one_contact"].calls[1], 0u) << "no not_approaching result";
  EXPECT_GT(kinds["one_contact"].calls[3], 0u) << "no non_finite_input result";
}

}  // namespace
