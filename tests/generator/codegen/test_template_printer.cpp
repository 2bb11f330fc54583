// @file test_template_printer.cpp: $variable$ substitution of the emitter's templates.
#include <gtest/gtest.h>

#include <stdexcept>

#include "impactgen/codegen/template_printer.hpp"

namespace {

using impactgen::substitute;

TEST(TemplatePrinter, ReplacesEveryVariableAndKeepsTheRest) {
  EXPECT_EQ(substitute("inline $result$ $name$($args$) {\n  return $name$_x;\n}",
                       {{"result", "Scalar"}, {"name", "phi"}, {"args", "q, params"}}),
            "inline Scalar phi(q, params) {\n  return phi_x;\n}");
  EXPECT_EQ(substitute("no variables", {}), "no variables");
  EXPECT_EQ(substitute("$a$$b$", {{"a", "1"}, {"b", "2"}}), "12");
}

TEST(TemplatePrinter, DoubleDollarIsADollar) {
  EXPECT_EQ(substitute("cost: $$5, $x$", {{"x", "y"}}), "cost: $5, y");
}

TEST(TemplatePrinter, UnknownOrUnclosedVariablesAreErrors) {
  EXPECT_THROW(substitute("$missing$", {{"other", "x"}}), std::logic_error);
  EXPECT_THROW(substitute("open $name", {{"name", "x"}}), std::logic_error);
}

}  // namespace
