// @file test_big_model_inputs.cpp: model files too large or too deep for the generator's
// resources, built here (not checked in): each is refused within seconds at its position with a
// message that names the limit (input_limits.hpp), exit status 1 and nothing written. The time
// bound is the ctest TIMEOUT of these tests, not an assertion.
#include <gtest/gtest.h>

#include <string>
#include <utility>

#include "hostile_support.hpp"
#include "impactgen/support/input_limits.hpp"

namespace impactgen_test {
namespace {

namespace limits = impactgen::limits;

using BigModelInputs = HostileModelTest;

// the message for nesting beyond the limit
std::string nesting_message() {
  return "error: arrays and inline tables are nested more than " +
         std::to_string(limits::kMaxNestingDepth) +
         " levels deep (kMaxNestingDepth, see Limits in docs/model-format.md); a model needs at "
         "most 2\n";
}

// the message for a file beyond the size limit
std::string file_size_message(std::size_t bytes) {
  return "m.toml:1:1: error: the model file has " + std::to_string(bytes) +
         " bytes, more than the limit of " + std::to_string(limits::kMaxModelFileBytes) +
         " (kMaxModelFileBytes, see Limits in docs/model-format.md); a model needs a few "
         "kilobytes\n";
}

TEST_F(BigModelInputs, TenThousandNestedArraysAreRefusedBeforeToml11) {
  // toml11 recursed into them until the stack overflowed (a segfault)
  const std::string head = kPointModel + "[contacts]\nc = \"y\"\nz = ";
  const std::string text = head + std::string(10000, '[') + std::string(10000, ']') + "\n";
  const RunResult run = generate(text);
  EXPECT_EQ(run.exit_code, 1);
  EXPECT_EQ(run.err, "m.toml:" + position_of(text, head.size() + limits::kMaxNestingDepth) + ": " +
                         nesting_message());
  EXPECT_TRUE(nothing_written());
}

TEST_F(BigModelInputs, HundredThousandNestedInlineTablesAreRefusedBeforeToml11) {
  // toml11 took more than 30 s on them
  const std::string head = kPointModel + "[contacts]\nc = \"y\"\nz = ";
  std::string text = head;
  for (int i = 0; i < 100000; ++i) text += "{a = ";
  text += "1" + std::string(100000, '}') + "\n";
  const RunResult run = generate(text);
  EXPECT_EQ(run.exit_code, 1);
  const std::size_t bracket =
      head.size() + 5 * std::size_t{limits::kMaxNestingDepth};  // "{a = " each
  EXPECT_EQ(run.err, "m.toml:" + position_of(text, bracket) + ": " + nesting_message());
  EXPECT_TRUE(nothing_written());
}

TEST_F(BigModelInputs, DottedKeysOfHundredThousandPartsAreRefusedBeforeToml11) {
  // toml11 took more than 30 s on each of these
  std::string parts;
  for (int i = 0; i < 100000; ++i) parts += ".a";
  const std::string head = kPointModel + "[contacts]\nc = \"y\"\n";
  for (const auto& [open, close] :
       {std::pair<std::string, std::string>{"z", " = 1"}, {"[z", "]"}, {"[[z", "]]"}}) {
    SCOPED_TRACE(open);
    const std::string text = head + open + parts + close + "\n";
    const RunResult run = generate(text);
    EXPECT_EQ(run.exit_code, 1);
    // the dot that makes the key's parts one more than the limit
    const std::size_t dot =
        head.size() + open.size() + 2 * std::size_t{limits::kMaxNestingDepth - 1};
    EXPECT_EQ(run.err, "m.toml:" + position_of(text, dot) + ": error: a dotted key has more than " +
                           std::to_string(limits::kMaxNestingDepth) +
                           " parts (kMaxNestingDepth, see Limits in docs/model-format.md); a model "
                           "needs at most 1\n");
    EXPECT_TRUE(nothing_written());
  }
}

TEST_F(BigModelInputs, ListsBeyondTheItemLimitAreRefusedBeforeToml11) {
  // toml11 took more than 30 s on an array of 400,000 items
  const std::string head = kPointModel + "[contacts]\nc = \"y\"\nz = [1";
  std::string text = head;
  for (int i = 1; i < 400000; ++i) text += ",1";
  text += "]\n";
  const RunResult run = generate(text);
  EXPECT_EQ(run.exit_code, 1);
  const std::size_t comma = head.size() + 2 * (limits::kMaxListItems - 1);  // the limit-th ','
  EXPECT_EQ(run.err, "m.toml:" + position_of(text, comma) +
                         ": error: an array or inline table has more than " +
                         std::to_string(limits::kMaxListItems) +
                         " items (kMaxListItems, see Limits in docs/model-format.md); a model "
                         "needs at most " +
                         std::to_string(limits::kMaxCoordinates) + " (format v2's coordinates)\n");
  EXPECT_TRUE(nothing_written());
}

TEST_F(BigModelInputs, ErrorsBeyondTheReportLimitAreCounted) {
  std::string text = kPointModel + "[contacts]\nc = \"y\"\n";
  for (std::size_t i = 0; i < 10 * limits::kMaxReportedErrors; ++i)
    text += "[unknown" + std::to_string(i) + "]\n";
  const RunResult run = generate(text);
  EXPECT_EQ(run.exit_code, 1);
  std::size_t lines = 0;
  for (char c : run.err) lines += c == '\n';
  EXPECT_EQ(lines, limits::kMaxReportedErrors + 1);
  const std::string last = "m.toml: error: more than " +
                           std::to_string(limits::kMaxReportedErrors) +
                           " errors; the rest are not reported (kMaxReportedErrors)\n";
  ASSERT_GE(run.err.size(), last.size());
  EXPECT_EQ(run.err.substr(run.err.size() - last.size()), last);
  EXPECT_TRUE(nothing_written());
}

TEST_F(BigModelInputs, FiftyMegabyteDescriptionIsRefusedUnread) {
  const std::string text = "name = \"m\"\ndescription = \"" + std::string(50u << 20, 'x') + "\"\n" +
                           kPointModel.substr(11) + "[contacts]\nc = \"y\"\n";
  const RunResult run = generate(text);
  EXPECT_EQ(run.exit_code, 1);
  EXPECT_EQ(run.err, file_size_message(text.size()));
  EXPECT_TRUE(nothing_written());
}

TEST_F(BigModelInputs, EndlessModelFileIsRefusedUnread) {
  // /dev/zero has no size: reading it to its end never ended; it is no regular file
  const RunResult run = run_impactgen("generate /dev/zero -o out", dir_, dir_);
  EXPECT_EQ(run.exit_code, 1);
  EXPECT_EQ(run.err,
            "/dev/zero: error: the model file is not a regular file (a FIFO, a device "
            "or a directory is refused unread: it could block or never end); give a "
            "file\n");
  EXPECT_TRUE(nothing_written());
}

TEST_F(BigModelInputs, HundredThousandPointsAreRefused) {
  // sorting them by position rescanned the file on every comparison (3,000 took 3.7 s)
  std::string text = "name = \"m\"\n";
  for (int i = 0; i < 100000; ++i)
    text += "[[point]]\nname = \"p" + std::to_string(i) + "\"\nmass = 1\ncoordinates = [\"x" +
            std::to_string(i) + "\"]\n";
  text += "[contacts]\nc = \"x0\"\n";
  const RunResult run = generate(text);
  EXPECT_EQ(run.exit_code, 1);
  EXPECT_EQ(run.err, file_size_message(text.size()));
  EXPECT_TRUE(nothing_written());
}

TEST_F(BigModelInputs, PointsBeyondTheLimitAreRefusedAtTheFirstOneTooMany) {
  std::string text = "name = \"m\"\n";
  std::size_t first_too_many = 0;
  for (std::size_t i = 0; i <= limits::kMaxPoints; ++i) {
    if (i == limits::kMaxPoints) first_too_many = text.size();
    text += "[[point]]\nname = \"p" + std::to_string(i) + "\"\nmass = 1\ncoordinates = [\"x" +
            std::to_string(i) + "\"]\n";
  }
  text += "[contacts]\nc = \"x0\"\n";
  ASSERT_LE(text.size(), limits::kMaxModelFileBytes);
  const RunResult run = generate(text);
  EXPECT_EQ(run.exit_code, 1);
  EXPECT_EQ(run.err, "m.toml:" + position_of(text, first_too_many) + ": error: the model has " +
                         std::to_string(limits::kMaxPoints + 1) +
                         " points, more than the limit of " + std::to_string(limits::kMaxPoints) +
                         " (kMaxPoints, see Limits in docs/model-format.md)\n");
  EXPECT_TRUE(nothing_written());
}

// `count` lines "<prefix><i> = <value>" of a table; `first_too_many` gets the offset in `text`
// (which the lines are appended to) of entry number `limit`
void append_entries(std::string& text, const std::string& prefix, const std::string& value,
                    std::size_t count, std::size_t limit, std::size_t& first_too_many) {
  for (std::size_t i = 0; i < count; ++i) {
    if (i == limit) first_too_many = text.size();
    text += prefix + std::to_string(i) + " = " + value + "\n";
  }
}

TEST_F(BigModelInputs, TablesBeyondTheirLimitsAreRefusedAtTheFirstEntryTooMany) {
  struct Case {
    std::string table, prefix, value, what, name;
    std::size_t limit;
  };
  const Case cases[] = {
      {"parameters", "k", "1", "parameters", "kMaxParameters", limits::kMaxParameters},
      {"constraints", "f", "\"x - y\"", "constraints and velocity constraints", "kMaxConstraints",
       limits::kMaxConstraints},
      {"contacts", "c", "\"y\"", "contacts", "kMaxContacts", limits::kMaxContacts},
      {"impacts", "s", "[\"wall\"]", "impact sets", "kMaxImpactSets", limits::kMaxImpactSets},
  };
  for (const Case& c : cases) {
    SCOPED_TRACE(c.table);
    std::string text = kPointModel;
    if (c.table != "contacts") text += "[contacts]\nwall = \"y\"\n";
    text += "[" + c.table + "]\n";
    std::size_t first_too_many = 0;
    append_entries(text, c.prefix, c.value, c.limit + 1, c.limit, first_too_many);
    const RunResult run = generate(text);
    EXPECT_EQ(run.exit_code, 1);
    EXPECT_EQ(run.err, "m.toml:" + position_of(text, first_too_many) + ": error: the model has " +
                           std::to_string(c.limit + 1) + " " + c.what +
                           ", more than the limit of " + std::to_string(c.limit) + " (" + c.name +
                           ", see Limits in docs/model-format.md)\n");
    EXPECT_TRUE(nothing_written());
  }
}

TEST_F(BigModelInputs, ExpressionBeyondTheByteLimitIsRefused) {
  std::string expression = "y";
  while (expression.size() <= limits::kMaxExpressionBytes) expression += " + x";
  const std::string head = kPointModel + "[contacts]\nc = \"";
  const RunResult run = generate(head + expression + "\"\n");
  EXPECT_EQ(run.exit_code, 1);
  EXPECT_EQ(run.err, "m.toml:" + position_of(head, head.size()) + ": error: expression is " +
                         std::to_string(expression.size()) +
                         " bytes long, more than the limit of " +
                         std::to_string(limits::kMaxExpressionBytes) +
                         " (kMaxExpressionBytes, see Limits in docs/model-format.md); split it "
                         "or name parts of it as parameters\n");
  EXPECT_TRUE(nothing_written());
}

TEST_F(BigModelInputs, RationalOfTwoHundredThousandDigitsIsRefused) {
  // the decimal-literal reader searched its exponent with exact powers of 10, one at a time
  const std::string head = "name = \"m\"\n[[point]]\nname = \"p\"\nmass = \"";
  const std::string text = head + "1/" + std::string(200000, '7') +
                           "\"\ncoordinates = [\"x\", \"y\"]\n[contacts]\nc = \"y\"\n";
  const RunResult run = generate(text);
  EXPECT_EQ(run.exit_code, 1);
  EXPECT_EQ(run.err, "m.toml:" + position_of(text, head.size()) +
                         ": error: expression is 200002 bytes long, more than the limit of " +
                         std::to_string(limits::kMaxExpressionBytes) +
                         " (kMaxExpressionBytes, see Limits in docs/model-format.md); split it "
                         "or name parts of it as parameters\n");
  EXPECT_TRUE(nothing_written());
}

TEST_F(BigModelInputs, LiteralBeyondTheDigitLimitIsRefused) {
  const std::string digits(limits::kMaxLiteralDigits + 1, '3');
  const std::string head = "name = \"m\"\n[[point]]\nname = \"p\"\nmass = \"1/";
  const std::string text =
      head + digits + "\"\ncoordinates = [\"x\", \"y\"]\n[contacts]\nc = \"y\"\n";
  const RunResult run = generate(text);
  EXPECT_EQ(run.exit_code, 1);
  EXPECT_EQ(run.err, "m.toml:" + position_of(text, head.size()) + ": error: number out of range '" +
                         digits.substr(0, 30) + "...': it has " + std::to_string(digits.size()) +
                         " digits, more than the limit of " +
                         std::to_string(limits::kMaxLiteralDigits) +
                         " (kMaxLiteralDigits, see Limits in docs/model-format.md); round it\n");
  EXPECT_TRUE(nothing_written());
}

TEST_F(BigModelInputs, DerivativeBeyondTheNodeLimitIsRefusedAtTheExpression) {
  // d/dx of a product of n sums has n terms of n - 1 factors
  std::string expression = "y";
  for (int i = 1; i <= 300; ++i) expression += "*(x + " + std::to_string(i) + ")";
  const std::string head = kPointModel + "[contacts]\nc = \"";
  const RunResult run = generate(head + expression + "\"\n");
  EXPECT_EQ(run.exit_code, 1);
  EXPECT_EQ(run.err, "m.toml:" + position_of(head, head.size()) +
                         ": error: cannot generate code for contact 'c': its derivative in x has "
                         "more than " +
                         std::to_string(limits::kMaxExpressionNodes) +
                         " nodes (kMaxExpressionNodes, see Limits in docs/model-format.md); "
                         "simplify it or split it\n");
  EXPECT_TRUE(nothing_written());
}

}  // namespace
}  // namespace impactgen_test
