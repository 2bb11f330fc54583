// @file test_expression_parser.cpp: values and error messages of the model expression parser.
#include <gtest/gtest.h>

#include <sstream>
#include <stdexcept>
#include <string>
#include <utility>

#include "impactgen/model/expression_parser.hpp"

namespace impactgen {
namespace {

using GiNaC::ex;
using GiNaC::numeric;

// Fixture: symbols x, y, z, L = 2*x; expressions start at line 7, column 12 of model.toml.
class ExpressionParserTest : public ::testing::Test {
 protected:
  GiNaC::realsymbol x{"x"}, y{"y"}, z{"z"}, xd{"xd"};
  SymbolMap symbols{{"x", x}, {"y", y}, {"z", z}, {"L", 2 * x}};
  ExpressionContext context{&symbols, {}};
  Diagnostics diags{"model.toml"};
  SourcePos origin{7, 12};

  // Parses `text` at `origin`.
  std::optional<ex> parse(std::string_view text) {
    return parse_expression(text, origin, context, diags);
  }

  // Parses `text`, expecting success and no diagnostics.
  ex value(std::string_view text) {
    const std::optional<ex> result = parse(text);
    EXPECT_TRUE(result.has_value()) << "text: " << text << "\n" << diags.to_string();
    EXPECT_FALSE(diags.has_errors()) << diags.to_string();
    return result.value_or(ex(-12345));
  }

  // Parses `text`, expecting failure; returns the formatted diagnostics.
  std::string error(std::string_view text) {
    const std::optional<ex> result = parse(text);
    EXPECT_FALSE(result.has_value()) << "text: " << text << " parsed as " << *result;
    EXPECT_EQ(diags.items().size(), 1u) << diags.to_string();
    std::string out = diags.to_string();
    diags = Diagnostics("model.toml");
    return out;
  }
};

// Asserts that `actual` is structurally identical to `expected` and that they are equal.
::testing::AssertionResult Exactly(const ex& actual, const ex& expected) {
  if (actual.is_equal(expected) && (actual - expected).is_zero())
    return ::testing::AssertionSuccess();
  std::ostringstream os;
  os << "got " << actual << ", expected " << expected;
  return ::testing::AssertionFailure() << os.str();
}

// Asserts that `e` is an exact rational number equal to num/den.
::testing::AssertionResult IsRational(const ex& e, const numeric& expected) {
  if (!GiNaC::is_a<numeric>(e)) return ::testing::AssertionFailure() << e << " is not a number";
  const numeric& n = GiNaC::ex_to<numeric>(e);
  if (!n.is_rational()) return ::testing::AssertionFailure() << e << " is not rational";
  if (n != expected) return ::testing::AssertionFailure() << e << " != " << expected;
  return ::testing::AssertionSuccess();
}

TEST_F(ExpressionParserTest, IntegersAreExact) {
  EXPECT_TRUE(IsRational(value("12"), 12));
  EXPECT_TRUE(IsRational(value("007"), 7));
  EXPECT_TRUE(IsRational(value("0"), 0));
  EXPECT_TRUE(IsRational(value("123456789012345678901234567890"),
                         numeric("123456789012345678901234567890")));
}

TEST_F(ExpressionParserTest, DecimalsAreExactRationals) {
  EXPECT_TRUE(IsRational(value("0.1"), numeric(1, 10)));
  EXPECT_TRUE(IsRational(value(".5"), numeric(1, 2)));
  EXPECT_TRUE(IsRational(value("1."), 1));
  EXPECT_TRUE(IsRational(value("1e-3"), numeric(1, 1000)));
  EXPECT_TRUE(IsRational(value("2.5E+2"), 250));
  EXPECT_TRUE(IsRational(value("1e3"), 1000));
  EXPECT_TRUE(IsRational(value("1.50e-1"), numeric(3, 20)));
  EXPECT_TRUE(IsRational(value("0.000"), 0));
  EXPECT_TRUE(IsRational(value("9.81"), numeric(981, 100)));
  EXPECT_TRUE(IsRational(value("1e-300"), numeric(1) / numeric(10).power(300)));
}

TEST_F(ExpressionParserTest, DecimalTimesSymbolIsExact) {
  EXPECT_TRUE(Exactly(value("0.1*x"), numeric(1, 10) * x));
  EXPECT_TRUE(Exactly(value("x*1e-3"), x * numeric(1, 1000)));
  EXPECT_TRUE(Exactly(value("x^2.0"), GiNaC::pow(x, 2)));
}

TEST_F(ExpressionParserTest, PrecedenceAndAssociativity) {
  EXPECT_TRUE(IsRational(value("1 + 2*3"), 7));
  EXPECT_TRUE(Exactly(value("x - y - z"), x - y - z));
  EXPECT_TRUE(Exactly(value("x / y / z"), x / y / z));
  EXPECT_TRUE(Exactly(value("x - y*z"), x - y * z));
  EXPECT_TRUE(Exactly(value("(x - y)*z"), (x - y) * z));
  EXPECT_TRUE(Exactly(value("x*y^2"), x * GiNaC::pow(y, 2)));
}

TEST_F(ExpressionParserTest, PowerIsRightAssociativeAndBindsTighterThanUnaryMinus) {
  EXPECT_TRUE(IsRational(value("2^3^2"), 512));
  EXPECT_TRUE(IsRational(value("(2^3)^2"), 64));
  EXPECT_TRUE(Exactly(value("-x^2"), -GiNaC::pow(x, 2)));
  EXPECT_TRUE(IsRational(value("-2^2"), -4));
  EXPECT_TRUE(IsRational(value("2^-1"), numeric(1, 2)));
  EXPECT_TRUE(Exactly(value("x^-y"), GiNaC::pow(x, -y)));
  EXPECT_TRUE(Exactly(value("x^y^z"), GiNaC::pow(x, GiNaC::pow(y, z))));
  EXPECT_TRUE(Exactly(value("2^-x^2"), GiNaC::pow(2, -GiNaC::pow(x, 2))));
}

TEST_F(ExpressionParserTest, UnarySigns) {
  EXPECT_TRUE(Exactly(value("--x"), x));
  EXPECT_TRUE(Exactly(value("+x"), x));
  EXPECT_TRUE(Exactly(value("-+-x"), x));
  EXPECT_TRUE(Exactly(value("2*-x"), -2 * x));
  EXPECT_TRUE(Exactly(value("x - -y"), x + y));
}

TEST_F(ExpressionParserTest, WhitespaceAndNewlinesAreIgnored) {
  EXPECT_TRUE(Exactly(value(" x\t+\n y\r\n "), x + y));
  EXPECT_TRUE(Exactly(value("sin (x)"), GiNaC::sin(x)));
}

TEST_F(ExpressionParserTest, SymbolsMayMapToExpressions) {
  EXPECT_TRUE(Exactly(value("L^2"), GiNaC::pow(2 * x, 2)));
}

TEST_F(ExpressionParserTest, PiConstant) {
  EXPECT_TRUE(Exactly(value("2*pi"), 2 * GiNaC::Pi));
  EXPECT_TRUE(Exactly(value("sin(pi)"), 0));
  EXPECT_TRUE(Exactly(value("cos(x + pi/2)"), GiNaC::cos(x + GiNaC::Pi / 2)));
}

TEST_F(ExpressionParserTest, OneArgumentFunctions) {
  const std::pair<const char*, ex> cases[] = {
      {"sqrt(x)", GiNaC::sqrt(x)}, {"sin(x)", GiNaC::sin(x)},   {"cos(x)", GiNaC::cos(x)},
      {"tan(x)", GiNaC::tan(x)},   {"asin(x)", GiNaC::asin(x)}, {"acos(x)", GiNaC::acos(x)},
      {"atan(x)", GiNaC::atan(x)}, {"sinh(x)", GiNaC::sinh(x)}, {"cosh(x)", GiNaC::cosh(x)},
      {"tanh(x)", GiNaC::tanh(x)}, {"exp(x)", GiNaC::exp(x)},   {"log(x)", GiNaC::log(x)},
      {"abs(x)", GiNaC::abs(x)},
  };
  for (const auto& [text, expected] : cases) EXPECT_TRUE(Exactly(value(text), expected)) << text;
}

TEST_F(ExpressionParserTest, TwoArgumentFunctions) {
  EXPECT_TRUE(Exactly(value("atan2(y, x)"), GiNaC::atan2(y, x)));
  EXPECT_TRUE(Exactly(value("hypot(x, y)"), GiNaC::sqrt(GiNaC::pow(x, 2) + GiNaC::pow(y, 2))));
  EXPECT_TRUE(IsRational(value("hypot(3, 4)"), 5));
  EXPECT_TRUE(Exactly(value("pow(x, 3)"), GiNaC::pow(x, 3)));
  EXPECT_TRUE(Exactly(value("pow(x, y + 1)"), GiNaC::pow(x, y + 1)));
}

TEST_F(ExpressionParserTest, NestedExpression) {
  const ex expected = GiNaC::sqrt(GiNaC::pow(x - numeric(1, 2), 2) + GiNaC::pow(y, 2)) -
                      numeric(3, 10) * GiNaC::cos(2 * GiNaC::Pi * z);
  EXPECT_TRUE(Exactly(value("sqrt((x - 0.5)^2 + y^2) - 0.3*cos(2*pi*z)"), expected));
  std::string deep = std::string(100, '(') + "x" + std::string(100, ')');
  EXPECT_TRUE(Exactly(value(deep), x));
}

TEST_F(ExpressionParserTest, ExtraFunctionHook) {
  context.extra_function = [&](std::string_view name,
                               const std::vector<ex>& args) -> std::optional<ex> {
    if (name == "dot" && args.size() == 1 && args[0].is_equal(x)) return ex(xd);
    if (name == "fail") throw std::runtime_error("boom");
    return std::nullopt;
  };
  EXPECT_TRUE(Exactly(value("2*dot(x)"), 2 * xd));
  EXPECT_EQ(error("x + bar(x)"), "model.toml:7:16: error: unsupported function 'bar'\n");
  EXPECT_EQ(error("fail(1)"), "model.toml:7:12: error: cannot evaluate: boom\n");
  EXPECT_EQ(error("x(1)"), "model.toml:7:12: error: unsupported function 'x'\n");
}

TEST_F(ExpressionParserTest, BuiltinNames) {
  const std::vector<std::string> functions = {"sqrt", "sin",   "cos",   "tan",  "asin", "acos",
                                              "atan", "sinh",  "cosh",  "tanh", "exp",  "log",
                                              "abs",  "atan2", "hypot", "pow"};
  EXPECT_EQ(builtin_function_names(), functions);
  EXPECT_EQ(builtin_constant_names(), std::vector<std::string>{"pi"});
}

// ---- errors: every message at its exact file:line:col (origin line 7, column 12) ----

TEST_F(ExpressionParserTest, UnknownSymbol) {
  EXPECT_EQ(error("x + foo"), "model.toml:7:16: error: unknown symbol 'foo'\n");
  EXPECT_EQ(error("E"), "model.toml:7:12: error: unknown symbol 'E'\n");
}

TEST_F(ExpressionParserTest, UnsupportedFunction) {
  EXPECT_EQ(error("2*foo(x)"), "model.toml:7:14: error: unsupported function 'foo'\n");
  EXPECT_EQ(error("y + x(2)"), "model.toml:7:16: error: unsupported function 'x'\n");
  EXPECT_EQ(error("pi(2)"), "model.toml:7:12: error: unsupported function 'pi'\n");
}

TEST_F(ExpressionParserTest, FunctionWithoutArguments) {
  EXPECT_EQ(error("sin + 1"), "model.toml:7:12: error: 'sin' is a function; write 'sin(...)'\n");
}

TEST_F(ExpressionParserTest, UnexpectedCharacter) {
  EXPECT_EQ(error("x # y"), "model.toml:7:14: error: unexpected character '#'\n");
  EXPECT_EQ(error("x == y"), "model.toml:7:14: error: unexpected character '='\n");
  EXPECT_EQ(error("x + \xC3\xA9"), "model.toml:7:16: error: unexpected character '\xC3\xA9'\n");
  EXPECT_EQ(error("x\x01"), "model.toml:7:13: error: unexpected character '\\x01'\n");
  EXPECT_EQ(error("x . y"), "model.toml:7:14: error: unexpected character '.'\n");
}

TEST_F(ExpressionParserTest, ExpectedAnExpression) {
  EXPECT_EQ(error("x + )"), "model.toml:7:16: error: expected an expression\n");
  EXPECT_EQ(error("x + "), "model.toml:7:15: error: expected an expression\n");  // after '+'
  EXPECT_EQ(error("x *"), "model.toml:7:15: error: expected an expression\n");
  EXPECT_EQ(error(""), "model.toml:7:12: error: expected an expression\n");
  EXPECT_EQ(error("   "), "model.toml:7:12: error: expected an expression\n");
  EXPECT_EQ(error("* x"), "model.toml:7:12: error: expected an expression\n");
  EXPECT_EQ(error("atan2(x, )"), "model.toml:7:21: error: expected an expression\n");
}

TEST_F(ExpressionParserTest, ExpectedClosingParenthesis) {
  EXPECT_EQ(error("(x + 1"), "model.toml:7:18: error: expected ')'\n");
  EXPECT_EQ(error("sin(x"), "model.toml:7:17: error: expected ')'\n");
  EXPECT_EQ(error("(x, y)"), "model.toml:7:14: error: expected ')'\n");
  EXPECT_EQ(error("sqrt(x + 1 ; 2)"), "model.toml:7:23: error: unexpected character ';'\n");
}

TEST_F(ExpressionParserTest, TrailingTokens) {
  EXPECT_EQ(error("x)"), "model.toml:7:13: error: unexpected ')'\n");
  EXPECT_EQ(error("(x + y))"), "model.toml:7:19: error: unexpected ')'\n");
  EXPECT_EQ(error("x, y"), "model.toml:7:13: error: unexpected token ',' after the expression\n");
}

TEST_F(ExpressionParserTest, ImplicitMultiplication) {
  const std::string msg = "implicit multiplication is not allowed; write '*'\n";
  EXPECT_EQ(error("x y"), "model.toml:7:14: error: " + msg);
  EXPECT_EQ(error("3x"), "model.toml:7:13: error: " + msg);
  EXPECT_EQ(error("2 (x)"), "model.toml:7:14: error: " + msg);
  EXPECT_EQ(error("(x)(y)"), "model.toml:7:15: error: " + msg);
  EXPECT_EQ(error("sin(x) cos(x)"), "model.toml:7:19: error: " + msg);
  EXPECT_EQ(error("sin(2 x)"), "model.toml:7:18: error: " + msg);
  EXPECT_EQ(error("(2 pi)"), "model.toml:7:15: error: " + msg);
  EXPECT_EQ(error("1e5x"), "model.toml:7:15: error: " + msg);
}

TEST_F(ExpressionParserTest, DoubleStar) {
  EXPECT_EQ(error("x**2"), "model.toml:7:13: error: '**' is not an operator; write '^'\n");
}

TEST_F(ExpressionParserTest, MalformedNumber) {
  EXPECT_EQ(error("1.2.3"), "model.toml:7:12: error: malformed number '1.2.3'\n");
  EXPECT_EQ(error("x + 1..2"), "model.toml:7:16: error: malformed number '1..2'\n");
  EXPECT_EQ(error("1e"), "model.toml:7:12: error: malformed number '1e'\n");
  EXPECT_EQ(error("2*1e+"), "model.toml:7:14: error: malformed number '1e+'\n");
  EXPECT_EQ(error("1e3.5"), "model.toml:7:12: error: malformed number '1e3.5'\n");
}

TEST_F(ExpressionParserTest, NumberOutOfRange) {
  const std::string exponent =
      "its exponent is beyond the limit of +-1000 (kMaxLiteralExponent, see Limits in "
      "docs/model-format.md); write the value in other units\n";
  EXPECT_EQ(error("x*1e99999"),
            "model.toml:7:14: error: number out of range '1e99999': " + exponent);
  EXPECT_EQ(error("1e-123456789012345678901234567890"),
            "model.toml:7:12: error: number out of range '1e-123456789012345678901234567890': " +
                exponent);
}

TEST_F(ExpressionParserTest, DivisionByZero) {
  EXPECT_EQ(error("x/0"), "model.toml:7:13: error: division by zero\n");
  EXPECT_EQ(error("x/(y-y)"), "model.toml:7:13: error: division by zero\n");
  EXPECT_EQ(error("1 + x / 0.0"), "model.toml:7:18: error: division by zero\n");
  EXPECT_EQ(error("0^-1"), "model.toml:7:13: error: division by zero\n");
  EXPECT_EQ(error("(x - x)^(-1/2)"), "model.toml:7:19: error: division by zero\n");
  EXPECT_EQ(error("pow(0, -1)"), "model.toml:7:12: error: division by zero\n");
}

TEST_F(ExpressionParserTest, ZeroToTheZero) {
  EXPECT_EQ(error("0^0"), "model.toml:7:13: error: cannot evaluate: 0^0 is undefined\n");
  EXPECT_EQ(error("pow(y - y, 0.0)"),
            "model.toml:7:12: error: cannot evaluate: 0^0 is undefined\n");
}

TEST_F(ExpressionParserTest, WrongArity) {
  EXPECT_EQ(error("x + hypot(x)"),
            "model.toml:7:16: error: function 'hypot' takes 2 arguments, got 1\n");
  EXPECT_EQ(error("sin(x, y)"), "model.toml:7:12: error: function 'sin' takes 1 argument, got 2\n");
  EXPECT_EQ(error("sin()"), "model.toml:7:12: error: function 'sin' takes 1 argument, got 0\n");
}

// a pole of a constant is refused before GiNaC throws, without GiNaC's message (issue 20,
// finding 15: "log_eval(): log(0)", "tan_eval(): simple pole")
TEST_F(ExpressionParserTest, PolesAreReportedBeforeGinacThrows) {
  EXPECT_EQ(error("x + log(0)"), "model.toml:7:16: error: cannot evaluate: log(0)\n");
  EXPECT_EQ(error("tan(pi/2)"), "model.toml:7:12: error: cannot evaluate: tan at a pole\n");
  EXPECT_EQ(error("x*asin(1)^0 + 1/tan(pi/2)"),
            "model.toml:7:28: error: cannot evaluate: tan at a pole\n");
  EXPECT_EQ(error("x + atan2(0, 1 - 1)"), "model.toml:7:16: error: cannot evaluate: atan2(0, 0)\n");
}

TEST_F(ExpressionParserTest, NonRealResults) {
  EXPECT_EQ(error("sqrt(-4)"), "model.toml:7:12: error: result of 'sqrt' is not a real number\n");
  EXPECT_EQ(error("x + log(-1)"), "model.toml:7:16: error: result of 'log' is not a real number\n");
  EXPECT_EQ(error("(-4)^(1/2)"), "model.toml:7:16: error: result of '^' is not a real number\n");
}

TEST_F(ExpressionParserTest, HugeExactPowers) {
  EXPECT_TRUE(IsRational(value("2^2^2^2"), 65536));
  const std::string why =
      " is too large to compute exactly (a numerator or denominator of more than 4096 bits, "
      "about 1233 decimal digits: kMaxExactNumberBits, see Limits in docs/model-format.md); "
      "write the model in other units\n";
  EXPECT_EQ(error("10^10^10"), "model.toml:7:14: error: result of '^'" + why);
  EXPECT_EQ(error("pow(3, 1e7)"), "model.toml:7:12: error: result of 'pow'" + why);
}

TEST_F(ExpressionParserTest, DeepNestingIsAnErrorNotACrash) {
  const std::string why =
      "expression is nested too deeply (more than 256 levels: kMaxExpressionDepth, see Limits "
      "in docs/model-format.md); split it\n";
  EXPECT_EQ(error(std::string(10000, '(') + "x"), "model.toml:7:268: error: " + why);
  EXPECT_EQ(error(std::string(10000, '-') + "x"), "model.toml:7:268: error: " + why);
}

TEST_F(ExpressionParserTest, OnlyTheFirstErrorIsReported) {
  EXPECT_EQ(error("foo + bar + #"), "model.toml:7:12: error: unknown symbol 'foo'\n");
  EXPECT_EQ(error("x + ) #"), "model.toml:7:16: error: expected an expression\n");
}

TEST_F(ExpressionParserTest, MultiLineText) {
  // Line 7 starts at column 12; later lines start at column 1.
  EXPECT_EQ(error("x +\n  y +\n    foo"), "model.toml:9:5: error: unknown symbol 'foo'\n");
  EXPECT_EQ(error("x +\r\n  #"), "model.toml:8:3: error: unexpected character '#'\n");
  EXPECT_EQ(error("(x +\n y"), "model.toml:8:3: error: expected ')'\n");
  EXPECT_EQ(error("x + y\n  + z w"),
            "model.toml:8:7: error: implicit multiplication is not allowed; write '*'\n");
  EXPECT_EQ(error("x + y )\n"), "model.toml:7:18: error: unexpected ')'\n");
  EXPECT_EQ(error("x +\n\n"), "model.toml:7:15: error: expected an expression\n");
}

TEST_F(ExpressionParserTest, UnknownOriginHasNoPosition) {
  origin = {};
  EXPECT_EQ(error("foo"), "model.toml: error: unknown symbol 'foo'\n");
}

TEST_F(ExpressionParserTest, NullSymbolTable) {
  context.symbols = nullptr;
  EXPECT_TRUE(IsRational(value("2*pi/pi"), 2));
  EXPECT_EQ(error("x"), "model.toml:7:12: error: unknown symbol 'x'\n");
}

}  // namespace
}  // namespace impactgen
