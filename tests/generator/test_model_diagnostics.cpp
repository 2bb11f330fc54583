// @file test_model_diagnostics.cpp: the exact message and position of every kind of bad model
// input (model_reader + model_checker + rank_check), one test per error kind.
//
// Every model text below starts at line 1, column 1; the expected positions were read off the
// text: line, then the 1-based byte column of the offending token (for keys, the key's column;
// for a problem inside an expression string, the column inside the quoted string).
#include <gtest/gtest.h>

#include <filesystem>
#include <initializer_list>
#include <string>

#include "impactgen/analysis/front_end.hpp"
#include "impactgen/model/model_checker.hpp"
#include "impactgen/model/model_reader.hpp"

namespace impactgen {
namespace {

// Reads and checks `text` as the file m.toml; returns every diagnostic, one per line.
std::string diagnose(const std::string& text) {
  Diagnostics diags("m.toml");
  const std::optional<ParsedModel> parsed = read_model(text, diags);
  if (parsed) {
    const std::optional<Model> model = check_and_analyse_model(*parsed, "m.toml", text, diags);
    EXPECT_EQ(model.has_value(), !diags.has_errors());
  }
  return diags.to_string();
}

// A valid model; the tests below are small edits of it.
constexpr const char* kGood = R"m(name = "m"

[[point]]
name = "p"
mass = 1
coordinates = ["x", "y"]

[contacts]
floor = "y"
)m";

TEST(ModelDiagnostics, GoodModelHasNoDiagnostics) { EXPECT_EQ(diagnose(kGood), ""); }

TEST(ModelDiagnostics, ExampleModelsLoadWithoutDiagnostics) {
  int count = 0;
  for (const auto& entry :
       std::filesystem::directory_iterator(std::string(IMPACTGEN_SOURCE_DIR) + "/models")) {
    if (entry.path().extension() != ".toml") continue;
    Diagnostics diags(entry.path().filename().string());
    EXPECT_TRUE(load_model(entry.path().string(), diags).has_value()) << diags.to_string();
    EXPECT_EQ(diags.to_string(), "");
    ++count;
  }
  EXPECT_GE(count, 7);
}

TEST(ModelDiagnostics, MissingFile) {
  Diagnostics diags("nowhere/absent.toml");
  EXPECT_FALSE(load_model("nowhere/absent.toml", diags).has_value());
  EXPECT_EQ(diags.to_string(), "nowhere/absent.toml: error: cannot open the model file\n");
}

// ---- TOML syntax --------------------------------------------------------------------------

TEST(ModelDiagnostics, TomlSyntaxMissingArraySeparator) {
  // coordinates = ["x" "y"]: the second string starts at column 20
  EXPECT_EQ(diagnose(R"m(name = "m"

[[point]]
name = "p"
mass = 1
coordinates = ["x" "y"]
)m"),
            "m.toml:6:20: error: TOML syntax: missing array separator `,` after a value (should "
            "be `,`)\n");
}

TEST(ModelDiagnostics, TomlSyntaxUnterminatedString) {
  // the string starts at its opening quote, column 8
  EXPECT_EQ(diagnose("name = \"m\n"),
            "m.toml:1:8: error: TOML syntax: invalid string: missing closing quote or invalid "
            "escape sequence\n");
}

TEST(ModelDiagnostics, TomlSyntaxInvalidEscape) {
  EXPECT_EQ(diagnose("name = \"a\\qb\"\n"),
            "m.toml:1:8: error: TOML syntax: invalid string: missing closing quote or invalid "
            "escape sequence\n");
}

TEST(ModelDiagnostics, TomlSyntaxUnquotedExpression) {
  EXPECT_EQ(diagnose(R"m(name = "m"
[[point]]
name = "p"
mass = m1
)m"),
            "m.toml:4:8: error: TOML syntax: invalid value (text must be quoted, e.g. mass = "
            "\"m1\")\n");
}

TEST(ModelDiagnostics, TomlSyntaxTrailingText) {
  // the stray 'j' is at column 12
  EXPECT_EQ(diagnose("name = \"m\" junk\n"),
            "m.toml:1:12: error: TOML syntax: unexpected 'j' after the value (expected the end "
            "of the line)\n");
}

TEST(ModelDiagnostics, TomlSyntaxUnterminatedTableHeader) {
  EXPECT_EQ(diagnose("name = \"m\"\n[contacts\nfloor = \"y\"\n"),
            "m.toml:2:1: error: TOML syntax: invalid key or table header (a header needs its "
            "closing ']'; bare keys use only A-Z a-z 0-9 _ -)\n");
}

TEST(ModelDiagnostics, TomlSyntaxMissingValue) {
  EXPECT_EQ(diagnose("name = \"m\"\ndescription =\n"),
            "m.toml:2:14: error: TOML syntax: missing value after '='\n");
}

TEST(ModelDiagnostics, TomlSyntaxDuplicateKey) {
  EXPECT_EQ(diagnose("name = \"m\"\nname = \"n\"\n"),
            "m.toml:2:1: error: TOML syntax: key 'name' is defined twice (first at line 1)\n");
}

TEST(ModelDiagnostics, TomlSyntaxDuplicateTable) {
  EXPECT_EQ(diagnose(R"m(name = "m"
[contacts]
a = "x"
[contacts]
b = "y"
)m"),
            "m.toml:4:1: error: TOML syntax: table [contacts] is defined twice (first at line "
            "2)\n");
}

// ---- missing keys -------------------------------------------------------------------------

TEST(ModelDiagnostics, MissingModelName) {
  EXPECT_EQ(diagnose(R"m(description = "no name"

[[point]]
name = "p"
mass = 1
coordinates = ["x"]

[contacts]
floor = "x"
)m"),
            "m.toml:1:1: error: missing key 'name' (the model's C++ identifier, e.g. name = "
            "\"ball\")\n");
}

TEST(ModelDiagnostics, PointMissingName) {
  // reported at the [[point]] header
  EXPECT_EQ(diagnose(R"m(name = "m"

[[point]]
mass = 1
coordinates = ["x", "y"]

[contacts]
floor = "y"
)m"),
            "m.toml:3:1: error: [[point]] is missing key 'name'\n");
}

TEST(ModelDiagnostics, PointMissingMass) {
  EXPECT_EQ(diagnose(R"m(name = "m"

[[point]]
name = "p"
coordinates = ["x", "y"]

[[point]]
name = "q"
coordinates = ["z"]

[contacts]
floor = "y"
)m"),
            "m.toml:3:1: error: [[point]] is missing key 'mass'\n"
            "m.toml:7:1: error: [[point]] is missing key 'mass'\n");
}

TEST(ModelDiagnostics, PointMissingCoordinates) {
  EXPECT_EQ(diagnose(R"m(name = "m"

[[point]]
name = "p"
mass = 1

[contacts]
floor = "1"
)m"),
            "m.toml:3:1: error: [[point]] is missing key 'coordinates'\n");
}

TEST(ModelDiagnostics, EmptyPoint) {
  EXPECT_EQ(diagnose("name = \"m\"\n[[point]]\n[contacts]\nfloor = \"x\"\n"),
            "m.toml:2:1: error: [[point]] is missing key 'name'\n"
            "m.toml:2:1: error: [[point]] is missing key 'mass'\n"
            "m.toml:2:1: error: [[point]] is missing key 'coordinates'\n");
}

TEST(ModelDiagnostics, NoPoints) {
  EXPECT_EQ(diagnose("name = \"m\"\n\n[contacts]\nfloor = \"1\"\n"),
            "m.toml:1:1: error: the model has no [[point]]: at least one material point is "
            "needed\n");
}

TEST(ModelDiagnostics, EmptyPointArray) {
  EXPECT_EQ(diagnose("name = \"m\"\npoint = []\n[contacts]\nfloor = \"1\"\n"),
            "m.toml:2:9: error: 'point' is empty: at least one material point ([[point]]) is "
            "needed\n");
}

TEST(ModelDiagnostics, NoContacts) {
  EXPECT_EQ(diagnose("name = \"m\"\n[[point]]\nname = \"p\"\nmass = 1\ncoordinates = [\"x\"]\n"),
            "m.toml:1:1: error: the model has no [contacts]: at least one contact name = \"phi\" "
            "(meaning phi >= 0) is needed\n");
}

TEST(ModelDiagnostics, EmptyContactsTable) {
  // reported at the [contacts] header
  EXPECT_EQ(diagnose(R"m(name = "m"
[[point]]
name = "p"
mass = 1
coordinates = ["x"]

[contacts]
)m"),
            "m.toml:7:1: error: [contacts] is empty: at least one contact name = \"phi\" "
            "(meaning phi >= 0) is needed\n");
}

// ---- unknown keys -------------------------------------------------------------------------

TEST(ModelDiagnostics, UnknownTopLevelKey) {
  EXPECT_EQ(diagnose(R"m(name = "m"
colour = "red"

[[point]]
name = "p"
mass = 1
coordinates = ["x", "y"]

[contacts]
floor = "y"
)m"),
            "m.toml:2:1: error: unknown key 'colour' (expected name, description, parameters, "
            "point, constraints, contacts, velocity_constraints, impacts)\n");
}

TEST(ModelDiagnostics, UnknownTopLevelTableWithSuggestion) {
  // [contact] instead of [contacts]: the key sits at column 2 of its header; then no contacts
  EXPECT_EQ(diagnose(R"m(name = "m"

[[point]]
name = "p"
mass = 1
coordinates = ["x", "y"]

[contact]
floor = "y"
)m"),
            "m.toml:8:2: error: unknown key 'contact' (expected name, description, parameters, "
            "point, constraints, contacts, velocity_constraints, impacts); did you mean 'contacts'?\n");
}

TEST(ModelDiagnostics, UnknownPointKey) {
  // the key is indented: column 3
  EXPECT_EQ(diagnose(R"m(name = "m"

[[point]]
name = "p"
mass = 1
  charge = 2
coordinates = ["x", "y"]

[contacts]
floor = "y"
)m"),
            "m.toml:6:3: error: unknown key 'charge' in [[point]] (expected name, mass, "
            "coordinates)\n");
}

TEST(ModelDiagnostics, MisspelledPointKey) {
  EXPECT_EQ(diagnose(R"m(name = "m"

[[point]]
name = "p"
masss = 1
coordinates = ["x", "y"]

[contacts]
floor = "y"
)m"),
            "m.toml:5:1: error: unknown key 'masss' in [[point]] (expected name, mass, "
            "coordinates); did you mean 'mass'?\n"
            "m.toml:3:1: error: [[point]] is missing key 'mass'\n");
}

TEST(ModelDiagnostics, UnknownKeyInInlinePoint) {
  // point = [{...}]: 'extra' starts at column 54
  EXPECT_EQ(diagnose(R"m(name = "m"
point = [{name = "p", mass = 1, coordinates = ["x"], extra = 1}]
[contacts]
floor = "x"
)m"),
            "m.toml:2:54: error: unknown key 'extra' in [[point]] (expected name, mass, "
            "coordinates)\n");
}

// ---- wrong value types --------------------------------------------------------------------

TEST(ModelDiagnostics, WrongValueTypes) {
  // each error sits at the value; a key with a wrong value is not also reported as missing
  EXPECT_EQ(diagnose(R"m(name = 3
description = true

[parameters]
k = [1, 2]

[[point]]
name = "p"
mass = true
coordinates = "x"

[constraints]
c = 1

[contacts]
floor = "x"
)m"),
            "m.toml:1:8: error: 'name' must be a string, got an integer\n"
            "m.toml:2:15: error: 'description' must be a string, got a boolean\n"
            "m.toml:5:5: error: parameter 'k' must be a number or a string holding an "
            "expression, got an array\n"
            "m.toml:9:8: error: 'mass' must be a number or a string holding an expression, got "
            "a boolean\n"
            "m.toml:10:15: error: 'coordinates' must be an array of 1 to 3 names, got a string\n"
            "m.toml:13:5: error: constraint 'c' must be a string holding an expression, got an "
            "integer\n");
}

TEST(ModelDiagnostics, WrongTableTypes) {
  EXPECT_EQ(diagnose(R"m(name = "m"
parameters = 3
constraints = "x"
point = 1
[contacts]
floor = "x"
)m"),
            "m.toml:2:14: error: 'parameters' must be a table ([parameters]), got an integer\n"
            "m.toml:3:15: error: 'constraints' must be a table ([constraints]), got a string\n"
            "m.toml:4:9: error: 'point' must be an array of tables ([[point]]), got an integer\n");
}

TEST(ModelDiagnostics, PointAsSingleTable) {
  EXPECT_EQ(diagnose("name = \"m\"\n[point]\nname = \"p\"\n[contacts]\nfloor = \"x\"\n"),
            "m.toml:2:1: error: 'point' must be an array of tables ([[point]]), got a table\n");
}

TEST(ModelDiagnostics, CoordinateNameNotAString) {
  EXPECT_EQ(diagnose(R"m(name = "m"
[[point]]
name = "p"
mass = 1
coordinates = ["x", 2]
[contacts]
floor = "x"
[constraints.sub]
a = "x"
)m"),
            "m.toml:5:21: error: a coordinate name must be a string, got an integer\n"
            "m.toml:8:1: error: constraint 'sub' must be a string holding an expression, got a "
            "table\n");
}

// ---- names --------------------------------------------------------------------------------

TEST(ModelDiagnostics, InvalidIdentifiers) {
  // quoted keys are reported at their opening quote; names in strings at their first letter
  EXPECT_EQ(diagnose(R"m(name = "my-model"

[parameters]
"2k" = 1

[[point]]
name = "p q"
mass = 1
coordinates = ["x", "1y"]

[contacts]
"floor-1" = "x"
)m"),
            "m.toml:1:9: error: model name 'my-model' is not a valid identifier (letters, digits "
            "and '_', not starting with a digit)\n"
            "m.toml:4:1: error: parameter '2k' is not a valid identifier (letters, digits and "
            "'_', not starting with a digit)\n"
            "m.toml:7:9: error: point name 'p q' is not a valid identifier (letters, digits and "
            "'_', not starting with a digit)\n"
            "m.toml:9:22: error: coordinate '1y' is not a valid identifier (letters, digits and "
            "'_', not starting with a digit)\n"
            "m.toml:12:1: error: contact 'floor-1' is not a valid identifier (letters, digits "
            "and '_', not starting with a digit)\n");
}

TEST(ModelDiagnostics, EmptyName) {
  EXPECT_EQ(diagnose(R"m(name = ""
[[point]]
name = "p"
mass = 1
coordinates = ["x"]
[contacts]
floor = "x"
)m"),
            "m.toml:1:9: error: model name '' is not a valid identifier (letters, digits and "
            "'_', not starting with a digit)\n");
}

TEST(ModelDiagnostics, DuplicateCoordinates) {
  EXPECT_EQ(diagnose(R"m(name = "m"

[[point]]
name = "p"
mass = 1
coordinates = ["x", "y"]

[[point]]
name = "r"
mass = 1
coordinates = ["y"]

[contacts]
floor = "y"
)m"),
            "m.toml:11:17: error: duplicate name 'y': already used by coordinate 'y' at line 6, "
            "column 22 (parameters and coordinates need distinct names)\n");
}

TEST(ModelDiagnostics, CoordinateDuplicatesParameter) {
  // the constraint uses the ambiguous name 'x': no follow-on error about it
  EXPECT_EQ(diagnose(R"m(name = "m"

[parameters]
x = 1

[[point]]
name = "p"
mass = 1
coordinates = ["x", "y"]

[constraints]
c = "x - 1"

[contacts]
floor = "y"
)m"),
            "m.toml:9:17: error: duplicate name 'x': already used by parameter 'x' at line 4, "
            "column 1 (parameters and coordinates need distinct names)\n");
}

TEST(ModelDiagnostics, DuplicateContactsInOneTable) {
  // two keys of one TOML table: a TOML error, reported at the second key
  EXPECT_EQ(diagnose(R"m(name = "m"
[[point]]
name = "p"
mass = 1
coordinates = ["x", "y"]
[contacts]
wall = "x"
wall = "y"
)m"),
            "m.toml:8:1: error: TOML syntax: key 'wall' is defined twice (first at line 7)\n");
}

TEST(ModelDiagnostics, ConstraintDuplicatesContact) {
  EXPECT_EQ(diagnose(R"m(name = "m"

[[point]]
name = "p"
mass = 1
coordinates = ["x", "y"]

[constraints]
wall = "x^2 + y^2 - 1"

[contacts]
floor = "y + 2"
wall = "x + 2"
)m"),
            "m.toml:13:1: error: duplicate name 'wall': already used by constraint 'wall' at "
            "line 9, column 1 (constraints and contacts need distinct names)\n");
}

TEST(ModelDiagnostics, DuplicatePointNames) {
  EXPECT_EQ(diagnose(R"m(name = "m"

[[point]]
name = "p"
mass = 1
coordinates = ["x"]

[[point]]
name = "p"
mass = 1
coordinates = ["y"]

[contacts]
floor = "y"
)m"),
            "m.toml:9:9: error: duplicate name 'p': already used by point 'p' at line 4, column "
            "9 (points need distinct names)\n");
}

TEST(ModelDiagnostics, CxxKeywordNames) {
  // 'int' is used in the contact: reported once, no "unknown symbol" follows
  EXPECT_EQ(diagnose(R"m(name = "namespace"

[[point]]
name = "p"
mass = 1
coordinates = ["int", "y"]

[contacts]
floor = "int + y"
return = "y"
)m"),
            "m.toml:1:9: error: model name 'namespace' is a C++ keyword\n"
            "m.toml:6:17: error: coordinate 'int' is a C++ keyword\n"
            "m.toml:10:1: error: contact 'return' is a C++ keyword\n");
}

TEST(ModelDiagnostics, ReservedNames) {
  EXPECT_EQ(diagnose(R"m(name = "m"

[parameters]
sin = 1
pi = 2
t = 3
Scalar = 1
_a = 1
b__c = 2

[[point]]
name = "p"
mass = "t"
coordinates = ["x", "y"]

[contacts]
floor = "y"
)m"),
            "m.toml:4:1: error: parameter 'sin' is the name of a built-in function\n"
            "m.toml:5:1: error: parameter 'pi' is the name of a built-in constant\n"
            "m.toml:6:1: error: parameter 't' is a word of the expression language ('t' is the "
            "time, 'dot' a velocity)\n"
            "m.toml:7:1: error: parameter 'Scalar' would be a member of the generated struct "
            "Parameters<Scalar>, which C++ forbids for the name of its template parameter\n"
            "m.toml:8:1: error: parameter '_a' is reserved (names starting with '_' or "
            "containing '__' belong to C++)\n"
            "m.toml:9:1: error: parameter 'b__c' is reserved (names starting with '_' or "
            "containing '__' belong to C++)\n");
}

TEST(ModelDiagnostics, ReservedCoordinateNames) {
  EXPECT_EQ(diagnose(R"m(name = "std"

[[point]]
name = "p"
mass = 1
coordinates = ["sqrt", "M_PI", "linux"]

[contacts]
floor = "linux"
)m"),
            "m.toml:1:9: error: model name 'std' would clash, as the generated namespace, with "
            "'std' (a namespace of the same name)\n"
            "m.toml:6:17: error: coordinate 'sqrt' is the name of a built-in function\n"
            "m.toml:6:25: error: coordinate 'M_PI' is a macro of the C/C++ headers generated code "
            "is compiled with (it would be replaced in the header)\n"
            "m.toml:6:33: error: coordinate 'linux' is a macro of the C/C++ headers generated "
            "code is compiled with (it would be replaced in the header)\n");
}

// ---- expressions --------------------------------------------------------------------------

TEST(ModelDiagnostics, UnknownSymbol) {
  // rod = "x^2 + y^2 - L^2": the content starts at column 8, 'L' is 12 bytes further
  EXPECT_EQ(diagnose(R"m(name = "m"

[parameters]
l = 1

[[point]]
name = "p"
mass = 1
coordinates = ["x", "y"]

[constraints]
rod = "x^2 + y^2 - L^2"

[contacts]
floor = "y"
)m"),
            "m.toml:12:20: error: unknown symbol 'L'\n");
}

TEST(ModelDiagnostics, ExpressionSyntaxErrors) {
  // rod2 = "x + (y": the missing ')' is reported at the closing quote, column 15;
  // floor = "y + 2 ** x": '**' at column 16; wall = "x 2": column 11
  EXPECT_EQ(diagnose(R"m(name = "m"

[[point]]
name = "p"
mass = 1
coordinates = ["x", "y"]

[constraints]
rod2 = "x + (y"

[contacts]
floor = "y + 2 ** x"
wall = "x 2"
)m"),
            "m.toml:9:15: error: expected ')'\n"
            "m.toml:12:16: error: '**' is not an operator; write '^'\n"
            "m.toml:13:11: error: implicit multiplication is not allowed; write '*'\n");
}

TEST(ModelDiagnostics, UnsupportedFunction) {
  EXPECT_EQ(diagnose(R"m(name = "m"

[[point]]
name = "p"
mass = 1
coordinates = ["x", "y"]

[contacts]
floor = "y + foo(x)"
)m"),
            "m.toml:9:14: error: unsupported function 'foo'\n");
}

TEST(ModelDiagnostics, PositionsInsideEscapedAndMultiLineStrings) {
  // escapes: "\t" is 2 bytes in the file and 1 in the text; ''' and """ strings span lines
  EXPECT_EQ(diagnose("name = \"m\"\n"
                     "[[point]]\n"
                     "name = \"p\"\n"
                     "mass = 1\n"
                     "coordinates = [\"x\"]\n"
                     "[contacts]\n"
                     "a = \"\\tx + q1\"\n"     // line 7: q1 at column 12
                     "b = \"\\u0078 + q2\"\n"  // line 8: q2 at column 15
                     "c = \"\"\"\n"            // line 9: the newline is trimmed
                     "x +\n"                   // line 10
                     "  q3\"\"\"\n"            // line 11: q3 at column 3
                     "d = \"\"\"x + \\\n"      // line 12: line-ending backslash
                     "      q4\"\"\"\n"        // line 13: q4 at column 7
                     "e = 'x + q5'\n"          // line 14: literal string, q5 at column 10
                     "f = \"(x\"\n"),          // line 15: end of text is the closing quote
            "m.toml:7:12: error: unknown symbol 'q1'\n"
            "m.toml:8:15: error: unknown symbol 'q2'\n"
            "m.toml:11:3: error: unknown symbol 'q3'\n"
            "m.toml:13:7: error: unknown symbol 'q4'\n"
            "m.toml:14:10: error: unknown symbol 'q5'\n"
            "m.toml:15:8: error: expected ')'\n");
}

// ---- masses -------------------------------------------------------------------------------

TEST(ModelDiagnostics, NonPositiveMasses) {
  EXPECT_EQ(diagnose(R"m(name = "m"

[parameters]
m1 = 1

[[point]]
name = "a"
mass = 0
coordinates = ["x1"]

[[point]]
name = "b"
mass = -2.5
coordinates = ["x2"]

[[point]]
name = "c"
mass = "m1 - 2"
coordinates = ["x3"]

[[point]]
name = "d"
mass = "-m1/2"
coordinates = ["x4"]

[contacts]
floor = "x1"
)m"),
            "m.toml:8:8: error: mass of point 'a' must be positive, got 0\n"
            "m.toml:13:8: error: mass of point 'b' must be positive, got -2.5\n"
            "m.toml:18:9: error: mass of point 'c' must be positive; with the default "
            "parameters it is -1\n"
            "m.toml:23:9: error: mass of point 'd' must be positive; with the default "
            "parameters it is -1/2\n");
}

TEST(ModelDiagnostics, NonRealMass) {
  EXPECT_EQ(diagnose(R"m(name = "m"
[parameters]
m1 = 1
[[point]]
name = "e"
mass = "sqrt(-m1)"
coordinates = ["x"]
[contacts]
floor = "x"
)m"),
            "m.toml:6:9: error: mass of point 'e' must be a positive real number; with the "
            "default parameters it is I\n");
}

TEST(ModelDiagnostics, MassDependsOnCoordinate) {
  // reported at the coordinate inside the string, also for a coordinate of a later point
  EXPECT_EQ(diagnose(R"m(name = "m"

[parameters]
m1 = 1

[[point]]
name = "a"
mass = "m1 * (1 + x2^2)"
coordinates = ["x1"]

[[point]]
name = "b"
mass = "m1 * x2"
coordinates = ["x2"]

[contacts]
floor = "x1"
)m"),
            "m.toml:8:19: error: mass of point 'a' depends on coordinate 'x2'; a mass may depend "
            "only on parameters\n"
            "m.toml:13:14: error: mass of point 'b' depends on coordinate 'x2'; a mass may depend "
            "only on parameters\n");
}

TEST(ModelDiagnostics, MassExpressionErrorPosition) {
  EXPECT_EQ(diagnose(R"m(name = "m"
[[point]]
name = "p"
mass = "2 * M"
coordinates = ["x"]
[contacts]
floor = "x"
)m"),
            "m.toml:4:13: error: unknown symbol 'M'\n");
}

// ---- parameters ---------------------------------------------------------------------------

TEST(ModelDiagnostics, ParameterDefaultsThatAreNotNumbers) {
  // a bad default is reported once: 'a' used in the mass gives no follow-on error
  EXPECT_EQ(diagnose(R"m(name = "m"

[parameters]
a = "b"
c = "sqrt(2)"
d = "1/0"
e = "x + 1"
f = "sin"

[[point]]
name = "p"
mass = "a + c + d + e"
coordinates = ["x"]

[contacts]
floor = "x"
)m"),
            "m.toml:4:6: error: default of parameter 'a' must be a number (e.g. 2, 0.1, \"3/5\"), "
            "not an expression in 'b'\n"
            "m.toml:5:6: error: default of parameter 'c' must be a rational number (e.g. 2, 0.1, "
            "\"3/5\"), got sqrt(2)\n"
            "m.toml:6:7: error: division by zero\n"
            "m.toml:7:6: error: default of parameter 'e' must be a number (e.g. 2, 0.1, \"3/5\"), "
            "not an expression in 'x'\n"
            "m.toml:8:6: error: default of parameter 'f' must be a number (e.g. 2, 0.1, \"3/5\"), "
            "not an expression in 'sin'\n");
}

TEST(ModelDiagnostics, ParameterDefaultWrongType) {
  EXPECT_EQ(diagnose(R"m(name = "m"
[parameters]
e = true
h = inf
j = nan
[[point]]
name = "p"
mass = 1
coordinates = ["x"]
[contacts]
floor = "x"
)m"),
            "m.toml:3:5: error: parameter 'e' must be a number or a string holding an expression, "
            "got a boolean\n"
            "m.toml:4:5: error: parameter 'h' must be a finite number, got inf\n"
            "m.toml:5:5: error: parameter 'j' must be a finite number, got nan\n");
}

TEST(ModelDiagnostics, ParameterNumberLiterals) {
  // hexadecimal, underscores, signs and exponents are all valid defaults (mass = -465)
  EXPECT_EQ(diagnose(R"m(name = "m"
[parameters]
k = 0x1F
j = 1_000
h = -0.5e-2
i = +3
[[point]]
name = "p"
mass = "k*j*h*i"
coordinates = ["x"]
[contacts]
floor = "x"
)m"),
            "m.toml:9:9: error: mass of point 'p' must be positive; with the default parameters "
            "it is -465\n");
}

// ---- coordinates --------------------------------------------------------------------------

TEST(ModelDiagnostics, TooManyOrNoCoordinates) {
  // reported at the '[' of the array
  EXPECT_EQ(diagnose(R"m(name = "m"

[[point]]
name = "p"
mass = 1
coordinates = ["x", "y", "z", "w"]

[[point]]
name = "r"
mass = 1
coordinates = []

[contacts]
floor = "x"
)m"),
            "m.toml:6:15: error: point 'p' must have 1 to 3 coordinates, got 4\n"
            "m.toml:11:15: error: point 'r' must have 1 to 3 coordinates, got 0\n");
}

// ---- constraints and contacts -------------------------------------------------------------

TEST(ModelDiagnostics, ConstraintOrContactOnNoCoordinate) {
  // "x*0 + 1" is the constant 1; reported at the start of the expression
  EXPECT_EQ(diagnose(R"m(name = "m"

[parameters]
l = 1

[[point]]
name = "p"
mass = 1
coordinates = ["x", "y"]

[constraints]
rod = "l - 1"

[contacts]
floor = "l"
wall = "x*0 + 1"
)m"),
            "m.toml:12:8: error: constraint 'rod' depends on no coordinate: it constrains "
            "nothing (expected an expression in the coordinates)\n"
            "m.toml:15:10: error: contact 'floor' depends on no coordinate: it can never be "
            "struck (expected an expression in the coordinates)\n"
            "m.toml:16:9: error: contact 'wall' depends on no coordinate: it can never be struck "
            "(expected an expression in the coordinates)\n");
}

TEST(ModelDiagnostics, RedundantConstraintMultiple) {
  // b = 2 a: reported at b's key
  EXPECT_EQ(diagnose(R"m(name = "m"

[[point]]
name = "p"
mass = 1
coordinates = ["x", "y"]

[constraints]
a = "x^2 + y^2 - 1"
b = "2*(x^2 + y^2 - 1)"

[contacts]
floor = "y"
)m"),
            "m.toml:10:1: error: constraint 'b' is redundant: its gradient is a combination of "
            "the gradients of 'a' wherever the constraints hold (the Gram matrix a is "
            "identically singular)\n");
}

TEST(ModelDiagnostics, RedundantConstraintCombination3D) {
  EXPECT_EQ(diagnose(R"m(name = "m"

[[point]]
name = "p"
mass = 1
coordinates = ["x", "y", "z"]

[constraints]
sphere = "x^2 + y^2 + z^2 - 4"
plane = "z - 1"
combo = "x^2 + y^2 + z^2 - 4 + 3*(z - 1)"

[contacts]
wall = "x"
)m"),
            "m.toml:11:1: error: constraint 'combo' is redundant: its gradient is a combination "
            "of the gradients of 'sphere' and 'plane' wherever the constraints hold (the Gram "
            "matrix a is identically singular)\n");
}

TEST(ModelDiagnostics, RedundantConstraintOnlyOnTheManifold) {
  // grad b = (x + 2) grad a + a e_x: independent of grad a off the circle, dependent on it
  EXPECT_EQ(diagnose(R"m(name = "m"

[[point]]
name = "p"
mass = 1
coordinates = ["x", "y"]

[constraints]
a = "x^2 + y^2 - 1"
b = "(x + 2)*(x^2 + y^2 - 1)"

[contacts]
floor = "y"
)m"),
            "m.toml:10:1: error: constraint 'b' is redundant: its gradient is a combination of "
            "the gradients of 'a' wherever the constraints hold (the Gram matrix a is "
            "identically singular)\n");
}

TEST(ModelDiagnostics, TangentConstraints) {
  // the circle and its tangent x = 1 meet only at (1, 0), where their gradients are parallel
  EXPECT_EQ(diagnose(R"m(name = "m"

[[point]]
name = "p"
mass = 1
coordinates = ["x", "y"]

[constraints]
circle = "x^2 + y^2 - 1"
tangent = "x - 1"

[contacts]
floor = "y + 2"
)m"),
            "m.toml:10:1: error: constraint 'tangent' is redundant: its gradient is a "
            "combination of the gradients of 'circle' wherever the constraints hold (the Gram "
            "matrix a is identically singular)\n");
}

TEST(ModelDiagnostics, DegenerateConstraint) {
  // f = g^2: its gradient 2 g grad g vanishes on f = 0
  EXPECT_EQ(diagnose(R"m(name = "m"

[[point]]
name = "p"
mass = 1
coordinates = ["x", "y"]

[constraints]
a = "(x^2 + y^2 - 1)^2"

[contacts]
floor = "y"
)m"),
            "m.toml:9:1: error: constraint 'a' is degenerate: its gradient vanishes wherever the "
            "constraints hold (the Gram matrix a is identically singular)\n");
}

// Expects no diagnostic for the model text head + expression + tail, for each expression.
void expect_accepted(const std::string& head, std::initializer_list<const char*> expressions,
                     const std::string& tail) {
  for (const char* expression : expressions)
    EXPECT_EQ(diagnose(head + expression + tail), "") << expression;
}

TEST(ModelDiagnostics, IndependentConstraintsAreAccepted) {
  // regular, non-polynomial constraints: no false alarm from the rank check
  expect_accepted(R"m(name = "m"
[[point]]
name = "p"
mass = 1
coordinates = ["x", "y"]
[constraints]
a = ")m",
                  {"y - sin(x)", "exp(x) - y", "sqrt(x^2 + y^2) - 1", "x*y - 1",
                   "atan2(y, x) - 1/2", "x^3 - y"},
                  R"m("
[contacts]
wall = "x + 10"
)m");
}

TEST(ModelDiagnostics, ContactThatCanNeverBeStruck) {
  // the point slides on the line x = y; grad(2y - 2x + 1) = -2 grad(x - y) everywhere
  EXPECT_EQ(diagnose(R"m(name = "m"

[[point]]
name = "p"
mass = 1
coordinates = ["x", "y"]

[constraints]
slide = "x - y"

[contacts]
stop = "2*y - 2*x + 1"
wall = "x + 3"
)m"),
            "m.toml:12:1: error: contact 'stop' can never be struck: its gradient lies in the "
            "span of the constraint gradients wherever the constraints hold\n");
}

TEST(ModelDiagnostics, ContactThatCanNeverBeStruckOnTheManifold) {
  // phi = (x + 3) f: its gradient is (x + 3) grad f on the circle, not off it
  EXPECT_EQ(diagnose(R"m(name = "m"

[[point]]
name = "p"
mass = 1
coordinates = ["x", "y"]

[constraints]
circle = "x^2 + y^2 - 1"

[contacts]
ring = "(x^2 + y^2 - 1)*(x + 3)"
)m"),
            "m.toml:12:1: error: contact 'ring' can never be struck: its gradient lies in the "
            "span of the constraint gradients wherever the constraints hold\n");
}

TEST(ModelDiagnostics, ContactOfAFixedPoint) {
  // two constraints fix the point in the plane: nothing can be struck
  EXPECT_EQ(diagnose(R"m(name = "m"

[[point]]
name = "p"
mass = 1
coordinates = ["x", "y"]

[constraints]
circle = "x^2 + y^2 - 1"
diagonal = "x - y"

[contacts]
floor = "y + 2"
)m"),
            "m.toml:13:1: error: contact 'floor' can never be struck: its gradient lies in the "
            "span of the constraint gradients wherever the constraints hold\n");
}

// ---- velocity constraints in the rank check -------------------------------------------------

TEST(ModelDiagnostics, VelocityConstraintThatIsADerivativeOfAConstraint) {
  // x dot(x) + y dot(y) is half the time derivative of the circle: its row (x, y) is half the
  // circle's gradient everywhere; reported at its key
  EXPECT_EQ(diagnose(R"m(name = "m"

[[point]]
name = "p"
mass = 1
coordinates = ["x", "y"]

[constraints]
circle = "x^2 + y^2 - 1"

[velocity_constraints]
radial = "x*dot(x) + y*dot(y)"

[contacts]
floor = "y + 2"
)m"),
            "m.toml:12:1: error: velocity constraint 'radial' is redundant: its coefficients of "
            "dot(...) are a combination of the rows of 'circle' wherever the constraints hold "
            "(the bilateral rows are identically dependent: C M^-1 C^T is singular)\n");
}

TEST(ModelDiagnostics, VelocityConstraintRedundantOnlyOnTheManifold) {
  // row (x + f, y), f = x^2 + y^2 - 1: independent of grad f = (2x, 2y) off the circle,
  // parallel to it on the circle
  EXPECT_EQ(diagnose(R"m(name = "m"

[[point]]
name = "p"
mass = 1
coordinates = ["x", "y"]

[constraints]
circle = "x^2 + y^2 - 1"

[velocity_constraints]
radial = "(x + x^2 + y^2 - 1)*dot(x) + y*dot(y)"

[contacts]
floor = "y + 2"
)m"),
            "m.toml:12:1: error: velocity constraint 'radial' is redundant: its coefficients of "
            "dot(...) are a combination of the rows of 'circle' wherever the constraints hold "
            "(the bilateral rows are identically dependent: C M^-1 C^T is singular)\n");
}

TEST(ModelDiagnostics, VelocityConstraintRedundantWithAnotherOne) {
  // the skate of models/skate_wall.toml with its knife edge written twice
  EXPECT_EQ(diagnose(R"m(name = "m"

[[point]]
name = "rear"
mass = 1
coordinates = ["x1", "y1"]

[[point]]
name = "front"
mass = 1
coordinates = ["x2", "y2"]

[constraints]
blade = "(x2 - x1)^2 + (y2 - y1)^2 - 1"

[velocity_constraints]
knife_edge = "-(y2 - y1)*dot(x1) + (x2 - x1)*dot(y1)"
again = "2*(y2 - y1)*dot(x1) - 2*(x2 - x1)*dot(y1)"

[contacts]
wall = "2 - x2"
)m"),
            "m.toml:18:1: error: velocity constraint 'again' is redundant: its coefficients of "
            "dot(...) are a combination of the rows of 'blade' and 'knife_edge' wherever the "
            "constraints hold (the bilateral rows are identically dependent: C M^-1 C^T is "
            "singular)\n");
}

TEST(ModelDiagnostics, VelocityConstraintsWithoutPositionConstraints) {
  // no [constraints]: only the samples as drawn decide
  EXPECT_EQ(diagnose(R"m(name = "m"

[[point]]
name = "p"
mass = 1
coordinates = ["x", "y", "z"]

[velocity_constraints]
a = "dot(x) - y*dot(z)"
b = "dot(y)"
c = "3*dot(x) + dot(y) - 3*y*dot(z)"

[contacts]
floor = "z"
)m"),
            "m.toml:11:1: error: velocity constraint 'c' is redundant: its coefficients of "
            "dot(...) are a combination of the rows of 'a' and 'b' wherever the constraints hold "
            "(the bilateral rows are identically dependent: C M^-1 C^T is singular)\n");
}

TEST(ModelDiagnostics, DegenerateVelocityConstraint) {
  // (x^2 + y^2 - 1) dot(x): its coefficients vanish on the circle
  EXPECT_EQ(diagnose(R"m(name = "m"

[[point]]
name = "p"
mass = 1
coordinates = ["x", "y"]

[constraints]
circle = "x^2 + y^2 - 1"

[velocity_constraints]
stuck = "(x^2 + y^2 - 1)*dot(x)"

[contacts]
floor = "y + 2"
)m"),
            "m.toml:12:1: error: velocity constraint 'stuck' is degenerate: its coefficients of "
            "dot(...) vanish wherever the constraints hold (the bilateral rows are identically "
            "dependent)\n");
}

TEST(ModelDiagnostics, IndependentVelocityConstraintsAreAccepted) {
  // nonholonomic rows in general position: no false alarm (the skate, a rolling-like constraint,
  // a moving one)
  expect_accepted(R"m(name = "m"
[[point]]
name = "rear"
mass = 1
coordinates = ["x1", "y1"]
[[point]]
name = "front"
mass = 2
coordinates = ["x2", "y2"]
[constraints]
blade = "(x2 - x1)^2 + (y2 - y1)^2 - 1"
[velocity_constraints]
h = ")m",
                  {"-(y2 - y1)*dot(x1) + (x2 - x1)*dot(y1)", "dot(x1) - y2*dot(x2)",
                   "cos(x1)*dot(x2) - sin(x1)*dot(y2)", "dot(y1) - t*dot(x1)"},
                  R"m("
[contacts]
wall = "2 - x2"
)m");
}

TEST(ModelDiagnostics, ContactThatVelocityConstraintsKeepFromBeingStruck) {
  // dot(y) = 0 holds the point at its height: the floor y >= 0 can never be struck
  EXPECT_EQ(diagnose(R"m(name = "m"

[[point]]
name = "p"
mass = 1
coordinates = ["x", "y"]

[velocity_constraints]
level = "dot(y)"

[contacts]
floor = "y"
wall = "x + 1"
)m"),
            "m.toml:12:1: error: contact 'floor' can never be struck: its gradient lies in the "
            "span of the constraint gradients and velocity constraints wherever the constraints "
            "hold\n");
}

TEST(ModelDiagnostics, RedundantMovingConstraint) {
  // gradients that depend on the time t are sampled at a random instant too
  EXPECT_EQ(diagnose(R"m(name = "m"

[[point]]
name = "p"
mass = 1
coordinates = ["x", "y"]

[constraints]
line = "x - t*y"
twice = "2*x - 2*t*y"

[contacts]
floor = "y + 2"
)m"),
            "m.toml:10:1: error: constraint 'twice' is redundant: its gradient is a combination "
            "of the gradients of 'line' wherever the constraints hold (the Gram matrix a is "
            "identically singular)\n");
}

// ---- several errors in one run ------------------------------------------------------------

TEST(ModelDiagnostics, SeveralErrorsAreCollected) {
  EXPECT_EQ(diagnose(R"m(name = "m"

[[point]]
name = "p"
mass = 1
coordinates = ["x", "y"]

[constraints]
rod = "x^2 + y^2 - L^2"
slide = "x - z"

[contacts]
floor = "y"
)m"),
            "m.toml:9:20: error: unknown symbol 'L'\n"
            "m.toml:10:14: error: unknown symbol 'z'\n");
}

TEST(ModelDiagnostics, SeveralErrorsOfDifferentKinds) {
  EXPECT_EQ(diagnose(R"m(name = "m"

[parameters]
m1 = -1

[[point]]
name = "p"
mass = "m1"
coordinates = ["x", "x"]

[constraints]
rod = "x^2 + y^2 - 1"

[contacts]
floor = "sqr(x)"
)m"),
            "m.toml:9:22: error: duplicate name 'x': already used by coordinate 'x' at line 9, "
            "column 17 (parameters and coordinates need distinct names)\n"
            "m.toml:8:9: error: mass of point 'p' must be positive; with the default parameters "
            "it is -1\n"
            "m.toml:12:14: error: unknown symbol 'y'\n"
            "m.toml:15:10: error: unsupported function 'sqr'\n");
}

TEST(ModelDiagnostics, SeveralReaderErrorsAreCollected) {
  EXPECT_EQ(diagnose(R"m(name = "m"
colour = 1

[[point]]
name = "p"
weight = 1
coordinates = ["x", "y"]

[contacts]
floor = 2
)m"),
            "m.toml:2:1: error: unknown key 'colour' (expected name, description, parameters, "
            "point, constraints, contacts, velocity_constraints, impacts)\n"
            "m.toml:6:1: error: unknown key 'weight' in [[point]] (expected name, mass, "
            "coordinates)\n"
            "m.toml:4:1: error: [[point]] is missing key 'mass'\n"
            "m.toml:10:9: error: contact 'floor' must be a string holding an expression, got an "
            "integer\n");
}

}  // namespace
}  // namespace impactgen
