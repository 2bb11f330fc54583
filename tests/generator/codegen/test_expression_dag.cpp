// @file test_expression_dag.cpp: DAG + CSE + printer: literals, powers, sharing, determinism.
#include <gtest/gtest.h>

#include <set>

#include "impactgen/codegen/expression_dag.hpp"

namespace {

using GiNaC::ex;
using GiNaC::numeric;
using GiNaC::realsymbol;

// compiles one output named "r" over inputs x -> q[0], y -> q[1], z -> q[2]
struct Fixture {
  realsymbol x{"x"}, y{"y"}, z{"z"};
  impactgen::InputNames names() const { return {{x, "q[0]"}, {y, "q[1]"}, {z, "q[2]"}}; }
  impactgen::CompiledRoutine compile(const ex& e, const GiNaC::exmap& defs = {}) const {
    return impactgen::compile_routine({{{"r", e}}}, names(), defs);
  }
  std::string text(const ex& e) const {
    std::string out;
    const impactgen::CompiledRoutine routine = compile(e);
    for (const auto& s : routine.phases[0]) out += s.lhs + " = " + s.rhs + ";\n";
    return out;
  }
};

TEST(ExpressionDag, LiteralsAreExactAndWrapped) {
  EXPECT_EQ(impactgen::scalar_literal(numeric(3)), "Scalar(3)");
  EXPECT_EQ(impactgen::scalar_literal(numeric(-3, 5)), "(Scalar(-3) / Scalar(5))");
  // too large to be exact in float: printed once, to 36 digits, as a long double literal
  const std::string big = impactgen::scalar_literal(numeric(1, 3) + numeric(1 << 30));
  EXPECT_EQ(big.rfind("Scalar(1.07374182433333333333333333333333333e9L)", 0), 0u) << big;
  EXPECT_EQ(big.substr(big.size() - 2), "L)");
}

TEST(ExpressionDag, SquaresAreMultiplicationsNotPow) {
  Fixture f;
  const std::string code = f.text(GiNaC::pow(f.x, 2) + GiNaC::pow(f.y, 3));
  EXPECT_EQ(code.find("pow("), std::string::npos) << code;
  EXPECT_NE(code.find("q[0] * q[0]"), std::string::npos) << code;
  EXPECT_NE(code.find("q[1] * q[1] * q[1]"), std::string::npos) << code;
}

TEST(ExpressionDag, HalfPowersAreSqrtAndNegativePowersDivide) {
  Fixture f;
  const std::string code = f.text(GiNaC::sqrt(f.x) + 1 / f.y + GiNaC::pow(f.z, -2));
  EXPECT_NE(code.find("sqrt(q[0])"), std::string::npos) << code;
  EXPECT_NE(code.find("Scalar(1) / q[1]"), std::string::npos) << code;
  EXPECT_NE(code.find("Scalar(1) / (q[2] * q[2])"), std::string::npos) << code;
  EXPECT_EQ(code.find("pow("), std::string::npos) << code;
}

// a product in a denominator keeps its parentheses: `a / b * b` is (a / b) * b in C++ (issue 20:
// the gradient of y - l/x, l/x^2, was printed as l / x * x)
TEST(ExpressionDag, ProductDenominatorsAreParenthesised) {
  Fixture f;
  EXPECT_EQ(f.text(f.y / GiNaC::pow(f.x, 2)), "r = q[1] / (q[0] * q[0]);\n");
  EXPECT_EQ(f.text(2 / GiNaC::pow(f.x, 3)), "r = Scalar(2) / (q[0] * q[0] * q[0]);\n");
  EXPECT_EQ(f.text(f.y * GiNaC::pow(f.x, numeric(-3, 2))), "r = q[1] / (q[0] * sqrt(q[0]));\n");
  EXPECT_EQ(f.text(GiNaC::pow(f.x, numeric(-3, 2))), "r = Scalar(1) / (q[0] * sqrt(q[0]));\n");
  EXPECT_EQ(f.text(f.z / (f.x * GiNaC::pow(f.y, 2))), "r = q[2] / (q[0] * q[1] * q[1]);\n");
}

// GiNaC writes the powers of one base as (y - x)^(-3/2) in one run and, by its hash-seeded term
// order, as -(y - x)^(-1/2) (x - y)^(-1) in another: both print the same (issue 20, found by the
// printer oracle)
TEST(ExpressionDag, PowersOfOneBaseMergeWhateverItsSign) {
  Fixture f;
  const ex merged = GiNaC::pow(f.y - f.x, numeric(-3, 2));
  const ex split = -GiNaC::pow(f.y - f.x, numeric(-1, 2)) * GiNaC::pow(f.x - f.y, -1);
  EXPECT_EQ(f.text(split), f.text(merged));
  EXPECT_EQ(f.text(GiNaC::pow(f.x - f.y, 3) * GiNaC::pow(f.y - f.x, -1)),
            f.text(-GiNaC::pow(f.x - f.y, 2)));
  EXPECT_EQ(f.text(f.z * GiNaC::pow(f.y - f.x, numeric(1, 2)) * GiNaC::pow(f.x - f.y, 2)),
            f.text(f.z * GiNaC::pow(f.y - f.x, numeric(5, 2))));
  // two fractional powers of S and -S are never both real but at S = 0: left apart
  EXPECT_NE(f.text(GiNaC::pow(f.x - f.y, numeric(1, 2)) * GiNaC::pow(f.y - f.x, numeric(1, 2))),
            f.text(GiNaC::pow(f.x - f.y, 1)));
}

// a definition that is a number, raised to an integer power, is folded: no Scalar(0) * Scalar(0)
TEST(ExpressionDag, NumbersToIntegerPowersAreFolded) {
  Fixture f;
  const realsymbol zero("zero"), three("three");
  const GiNaC::exmap defs = {{zero, 0}, {three, 3}};
  const impactgen::CompiledRoutine r =
      f.compile(f.x + GiNaC::pow(zero, 2) + GiNaC::pow(three, -2) * f.y, defs);
  ASSERT_EQ(r.phases[0].size(), 1u);
  EXPECT_EQ(r.phases[0][0].rhs, "q[0] + (Scalar(1) / Scalar(9)) * q[1]");
}

TEST(ExpressionDag, RationalCoefficientsAreOneFoldedConstant) {
  Fixture f;
  // x/10 multiplies by the constant (Scalar(1) / Scalar(10)), which the compiler folds into
  // 1/10 correctly rounded in Scalar: one multiplication instead of a run-time division, for at
  // most one more rounding (u) in the product
  EXPECT_EQ(f.text(f.x / 10), "r = (Scalar(1) / Scalar(10)) * q[0];\n");
  EXPECT_EQ(f.text(f.x * f.y * 6 / 5), "r = (Scalar(6) / Scalar(5)) * q[0] * q[1];\n");
  EXPECT_EQ(f.text(-f.x), "r = -q[0];\n");
  EXPECT_EQ(f.text(-f.x / 2), "r = -(Scalar(1) / Scalar(2)) * q[0];\n");
}

TEST(ExpressionDag, CommonSubexpressionsGetOneTemporary) {
  Fixture f;
  realsymbol s("s");  // an intermediate standing for sin(x + y)
  GiNaC::exmap defs{{s, GiNaC::sin(f.x + f.y)}};
  const auto routine =
      impactgen::compile_routine({{{"r1", s * f.z}, {"r2", s + f.z}}}, f.names(), defs);
  ASSERT_EQ(routine.temp_count, 1u);
  // the temporary takes the name of the definition it computes
  EXPECT_EQ(routine.phases[0][0].lhs, "s");
  EXPECT_EQ(routine.phases[0][0].rhs, "sin(q[0] + q[1])");
  EXPECT_EQ(routine.phases[0][1].rhs, "s * q[2]");
  EXPECT_EQ(routine.phases[0][2].rhs, "s + q[2]");
  EXPECT_EQ(routine.op_count, 4u);  // +, sin, *, +
}

TEST(ExpressionDag, ADefinitionNameThatIsTakenFallsBackToATemporary) {
  Fixture f;
  realsymbol r1("r1"), v("v"), sqrt_name("sqrt");  // an output's, an input's, a function's
  GiNaC::exmap defs{{r1, f.x + f.y}, {v, f.y * f.z}, {sqrt_name, f.x - f.z}};
  const auto routine = impactgen::compile_routine(
      {{{"r1", r1 * r1 + v * v + sqrt_name * sqrt_name}}}, f.names(), defs);
  std::set<std::string> locals;
  for (const auto& s : routine.phases[0]) locals.insert(s.lhs);
  EXPECT_EQ(locals, (std::set<std::string>{"_tmp0", "_tmp1", "_tmp2", "r1"}));
}

TEST(ExpressionDag, LaterPhasesReuseEarlierTemporaries) {
  Fixture f;
  realsymbol s("s");
  GiNaC::exmap defs{{s, f.x * f.y + f.z}};
  const auto routine =
      impactgen::compile_routine({{{"a", s}}, {{"b", s * s + 1}}}, f.names(), defs);
  ASSERT_EQ(routine.phases.size(), 2u);
  // s is needed by both phases: defined in the first, only referenced in the second
  EXPECT_EQ(routine.phases[0].size(), 2u);
  EXPECT_EQ(routine.phases[1].size(), 1u);
  EXPECT_EQ(routine.phases[1][0].rhs, "s * s + Scalar(1)");
}

TEST(ExpressionDag, OrderDoesNotDependOnGinacHashes) {
  // fresh symbols get new serials (new GiNaC hashes, new internal order); the text must not move
  std::string first;
  for (int run = 0; run < 5; ++run) {
    Fixture f;
    const ex e = GiNaC::pow(f.x - f.y, 2) * f.z + GiNaC::cos(f.y) * f.x - 3 * f.z / 7;
    const std::string code = f.text(e);
    if (run == 0) first = code;
    EXPECT_EQ(code, first);
  }
}

TEST(ExpressionDag, ProductsAreFlatWhateverTheNesting) {
  // x * (y * z) through a definition and x * y * z directly: one structure, one text
  Fixture f;
  realsymbol s("s");
  GiNaC::exmap defs{{s, -2 * f.y * f.z}};
  const auto nested = impactgen::compile_routine({{{"r", f.x * s}}}, f.names(), defs);
  const auto flat = impactgen::compile_routine({{{"r", -2 * f.x * f.y * f.z}}}, f.names(), {});
  ASSERT_EQ(nested.phases[0].size(), 1u);
  EXPECT_EQ(nested.phases[0][0].rhs, flat.phases[0][0].rhs);
}

TEST(ExpressionDag, GroupedDefinitionsStayUnitsAndAreShared) {
  Fixture f;
  realsymbol g("g");  // like q_i = w_i / |w|: one product, used by several others
  GiNaC::exmap defs{{g, 2 * f.x * f.y}};
  const auto grouped = impactgen::compile_routine({{{"r1", g * f.z}, {"r2", g * f.x}}}, f.names(),
                                                  defs, GiNaC::exset{g});
  ASSERT_EQ(grouped.temp_count, 1u);
  EXPECT_EQ(grouped.phases[0][0].rhs, "Scalar(2) * q[0] * q[1]");
  EXPECT_EQ(grouped.phases[0][1].rhs, "g * q[2]");
  EXPECT_EQ(grouped.phases[0][2].rhs, "g * q[0]");
  // without grouping the factors are multiplied out into each product
  const auto inlined =
      impactgen::compile_routine({{{"r1", g * f.z}, {"r2", g * f.x}}}, f.names(), defs);
  EXPECT_EQ(inlined.temp_count, 0u);
  EXPECT_GT(inlined.op_count, grouped.op_count);
}

TEST(ExpressionDag, RefusesFunctionsItCannotPrint) {
  Fixture f;
  EXPECT_THROW(f.compile(GiNaC::step(f.x)), std::runtime_error);
}

}  // namespace
