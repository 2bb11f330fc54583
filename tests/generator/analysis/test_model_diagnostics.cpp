// @file test_model_diagnostics.cpp: the exact message and position of every kind of bad model
// input (model_reader + model_checker + rank_check): one test per model of tests/data/diagnostics/,
// each refused with exactly the diagnostics its "# expect: " lines give; and the valid models
// (the examples, edits of a small good one) that must give none.
//
// A file of tests/data/diagnostics/ starts with a comment line saying why the model is bad, then
// one "# expect: FILE:LINE:COL: error: ..." line per diagnostic, in order; LINE counts those
// comment lines, COL is the 1-based byte column of the offending token (for keys, the key's
// column; for a problem inside an expression string, the column inside the quoted string).
#include <gtest/gtest.h>

#include <algorithm>
#include <cctype>
#include <filesystem>
#include <fstream>
#include <initializer_list>
#include <iterator>
#include <sstream>
#include <string>
#include <system_error>
#include <vector>

#include "impactgen/analysis/front_end.hpp"
#include "impactgen/model/model_checker.hpp"
#include "impactgen/model/model_reader.hpp"

namespace impactgen {
namespace {

// What reading and checking a model text gave: every diagnostic, one per line, and whether the
// model came out (accepted) despite them.
struct Diagnosed {
  std::string text;
  bool accepted = false;
};

// Reads and checks `text` as the file `file_name`, the way `impactgen generate` does.
Diagnosed diagnose_as(const std::string& text, const std::string& file_name) {
  Diagnostics diags(file_name);
  Diagnosed out;
  const std::optional<ParsedModel> parsed = read_model(text, diags);
  if (parsed) {
    const std::optional<Model> model = check_and_analyse_model(*parsed, file_name, text, diags);
    EXPECT_EQ(model.has_value(), !diags.has_errors());
    out.accepted = model.has_value();
  }
  out.text = diags.to_string();
  return out;
}

// The diagnostics of `text` read as m.toml: the valid models below must give none.
std::string diagnose(const std::string& text) { return diagnose_as(text, "m.toml").text; }

// ---- the bad models of tests/data/diagnostics/ --------------------------------------------

const std::filesystem::path kDiagnosticsFolder =
    std::filesystem::path(IMPACTGEN_SOURCE_DIR) / "tests" / "data" / "diagnostics";

// The model files of the folder, sorted: read when the test binary starts, so that a new file is
// a new test without a list to keep (tests/CMakeLists.txt rebuilds the binary when files come or
// go).
std::vector<std::string> diagnostics_files() {
  std::vector<std::string> names;
  std::error_code error;
  for (const auto& entry : std::filesystem::directory_iterator(kDiagnosticsFolder, error))
    if (entry.path().extension() == ".toml") names.push_back(entry.path().filename().string());
  std::sort(names.begin(), names.end());
  return names;
}

// The whole file, byte for byte: positions are byte columns.
std::string read_file(const std::filesystem::path& path) {
  std::ifstream in(path, std::ios::binary);
  return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

// The diagnostics a model's "# expect: " comment lines announce, one per line.
std::string expected_diagnostics(const std::string& text) {
  std::istringstream lines(text);
  std::string line, out;
  const std::string tag = "# expect: ";
  while (std::getline(lines, line))
    if (line.rfind(tag, 0) == 0) out += line.substr(tag.size()) + "\n";
  return out;
}

// The test's name is the file's stem (gtest allows only letters, digits and '_' in it).
std::string test_name(const testing::TestParamInfo<std::string>& info) {
  std::string name = std::filesystem::path(info.param).stem().string();
  for (char& c : name)
    if (!std::isalnum(static_cast<unsigned char>(c))) c = '_';
  return name;
}

class DiagnosticsFile : public testing::TestWithParam<std::string> {};

TEST_P(DiagnosticsFile, IsRefusedWithExactlyItsExpectedDiagnostics) {
  const std::string& name = GetParam();
  const std::string text = read_file(kDiagnosticsFolder / name);
  const std::string expected = expected_diagnostics(text);
  ASSERT_NE(expected, "") << name << " needs its '# expect: ' lines";
  const Diagnosed diagnosed = diagnose_as(text, name);
  EXPECT_FALSE(diagnosed.accepted) << name << " was accepted";
  EXPECT_EQ(diagnosed.text, expected);
}

INSTANTIATE_TEST_SUITE_P(ModelDiagnostics, DiagnosticsFile, testing::ValuesIn(diagnostics_files()),
                         test_name);

TEST(ModelDiagnostics, DiagnosticsFolderHoldsModels) {
  EXPECT_FALSE(diagnostics_files().empty()) << "no models in " << kDiagnosticsFolder;
}

// ---- valid models -------------------------------------------------------------------------

// A valid model: the good case, and the base the constraints below are added to.
constexpr const char* kGood = R"m(name = "m"

[[point]]
name = "p"
mass = 1
coordinates = ["x", "y"]

[contacts]
floor = "y"
)m";

// `text` with its one occurrence of `from` replaced by `to`: an edit of a valid model that fails
// the test when the model no longer holds `from` (once).
std::string edited(std::string text, const std::string& from, const std::string& to) {
  const std::size_t at = text.find(from);
  EXPECT_NE(at, std::string::npos) << "no '" << from << "' to edit";
  if (at == std::string::npos) return text;
  EXPECT_EQ(text.find(from, at + 1), std::string::npos) << "'" << from << "' is there twice";
  return text.replace(at, from.size(), to);
}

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

TEST(ModelDiagnostics, IndependentConstraintsAreAccepted) {
  // regular, non-polynomial constraints: no false alarm from the rank check
  const std::string base = edited(kGood, "floor = \"y\"", "wall = \"x + 10\"");
  for (const char* constraint : {"y - sin(x)", "exp(x) - y", "sqrt(x^2 + y^2) - 1", "x*y - 1",
                                 "atan2(y, x) - 1/2", "x^3 - y"})
    EXPECT_EQ(diagnose(base + "\n[constraints]\na = \"" + constraint + "\"\n"), "") << constraint;
}

TEST(ModelDiagnostics, IndependentVelocityConstraintsAreAccepted) {
  // nonholonomic rows in general position: no false alarm (the skate, a rolling-like constraint,
  // a moving one), each in place of the knife edge of models/skate_wall.toml, with unequal masses
  const std::string skate =
      edited(read_file(std::filesystem::path(IMPACTGEN_SOURCE_DIR) / "models" / "skate_wall.toml"),
             "m2 = 1", "m2 = 2");
  for (const char* row : {"-(y2 - y1)*dot(x1) + (x2 - x1)*dot(y1)", "dot(x1) - y2*dot(x2)",
                          "cos(x1)*dot(x2) - sin(x1)*dot(y2)", "dot(y1) - t*dot(x1)"})
    EXPECT_EQ(diagnose(edited(skate, "knife_edge = \"-(y2 - y1)*dot(x1) + (x2 - x1)*dot(y1)\"",
                              std::string("knife_edge = \"") + row + "\"")),
              "")
        << row;
}

}  // namespace
}  // namespace impactgen
