// @file test_unusual_valid_models.cpp: models the checker must accept, though they once failed
// or were refused (abs of asin, acos and log; an expression real on part of the space only; tiny
// positive masses, written without cancellation: 1 - cos(1/10^13) rounds to 0 in double and is
// refused, tests/data/diagnostics/mass_that_rounds_to_zero.toml; integers beyond 64 bits): they
// generate a header that compiles, and the real derivative behind abs(...) is the derivative of the
// real function.
#include <gtest/gtest.h>

#include <cstdlib>
#include <initializer_list>
#include <string>

#include "hostile_support.hpp"
#include "impactgen/model/expression_checks.hpp"

namespace impactgen_test {
namespace {

using UnusualValidModels = HostileModelTest;

TEST_F(UnusualValidModels, GenerateAndCompile) {
  const std::string text =
      "name = \"m\"\n"
      "[parameters]\n"
      "big = 99999999999999999999\n"  // beyond 64 bits: read exactly, mass b is 1
      "[[point]]\nname = \"a\"\nmass = \"2*sin(1/(2*10^13))^2\"\ncoordinates = [\"x\", \"y\"]\n"
      "[[point]]\nname = \"b\"\nmass = \"big - 99999999999999999998\"\ncoordinates = [\"z\"]\n"
      "[[point]]\nname = \"c\"\nmass = 6.7e-27\ncoordinates = [\"w\"]\n"
      "[contacts]\n"
      "on_asin = \"abs(asin(x/10)) + y\"\n"
      "on_acos = \"abs(acos(x/10)) - 1 + y\"\n"
      "on_log = \"abs(log(x^2 + 1)) + z\"\n"
      "part_real = \"w + sqrt(1/1000 - x^2)\"\n";
  const RunResult run = generate(text);
  ASSERT_EQ(run.exit_code, 0) << run.err;
  EXPECT_EQ(run.err, "");
  const std::string header = read_bytes(dir_ / "out" / "m.hpp");
  EXPECT_EQ(header.find("conjugate"), std::string::npos);
  write_bytes(dir_ / "use.cpp", "#include \"m.hpp\"\nint main() { return 0; }\n");
  const std::string compile = std::string(IMPACTGEN_CXX_COMPILER) + " -std=c++17 -fsyntax-only -I" +
                              quoted(IMPACTGEN_RUNTIME_INCLUDE) + " -I" +
                              quoted((dir_ / "out").string()) + " " +
                              quoted((dir_ / "use.cpp").string());
  EXPECT_EQ(std::system(compile.c_str()), 0) << compile;
}

// true when conjugate(...) occurs in e
bool has_conjugate(const GiNaC::ex& e) {
  for (auto it = e.preorder_begin(); it != e.preorder_end(); ++it)
    if (GiNaC::is_a<GiNaC::function>(*it) &&
        GiNaC::ex_to<GiNaC::function>(*it).get_name() == "conjugate")
      return true;
  return false;
}

// |d/dx abs(f) - sign(f) f'| at x, both evaluated at 30 digits
GiNaC::numeric derivative_error(const GiNaC::ex& f, const GiNaC::realsymbol& x, int at) {
  const GiNaC::ex derivative = impactgen::real_derivative(GiNaC::abs(f), x);
  const GiNaC::ex expected = GiNaC::csgn(f) * f.diff(x);
  const long saved = GiNaC::Digits;
  GiNaC::Digits = 30;
  const GiNaC::ex error = GiNaC::abs((derivative - expected).subs(x == at).evalf());
  GiNaC::Digits = saved;
  return GiNaC::ex_to<GiNaC::numeric>(error);
}

TEST(RealDerivative, AbsOfAFunctionIsDifferentiatedAsReal) {
  const GiNaC::realsymbol x("x");
  // a few roundings of 30-digit arithmetic on values of size ~1
  const GiNaC::numeric bound("1e-25");
  for (const GiNaC::ex& f : std::initializer_list<GiNaC::ex>{
           GiNaC::asin(x / 10), GiNaC::acos(x / 10) - 1, GiNaC::log(GiNaC::pow(x, 2) + 1) - 1}) {
    for (int at : {-3, 2, 7}) {
      SCOPED_TRACE(at);
      const GiNaC::ex derivative = impactgen::real_derivative(GiNaC::abs(f), x);
      EXPECT_FALSE(has_conjugate(derivative));
      EXPECT_EQ(impactgen::code_generation_obstacle(derivative), "");
      EXPECT_LT(derivative_error(f, x, at), bound);
      EXPECT_TRUE(has_conjugate(GiNaC::abs(f).diff(x)));  // what GiNaC alone gives
    }
  }
}

}  // namespace
}  // namespace impactgen_test
