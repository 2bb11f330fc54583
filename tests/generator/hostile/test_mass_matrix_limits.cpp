// @file test_mass_matrix_limits.cpp: format v2 models whose mass matrix M(q) costs time
// exponential in their `rotation` entries or cubic in their coupled coordinates (issue 20,
// finding 8): those within kMaxMassMatrixExpansion, kMaxMassMatrixNodes and kMaxMetricWork
// generate, the rest are refused at their body or coordinates before the work starts, exit
// status 1 and nothing written. The time bound is the ctest TIMEOUT of these tests (30 s); each
// model here took more than 30 s before the limits (10 rotations: 3.3 s, 14 to 40: past 30 s).
#include <gtest/gtest.h>

#include <algorithm>
#include <cstdint>
#include <filesystem>
#include <string>
#include <utility>

#include "hostile_support.hpp"
#include "impactgen/support/input_limits.hpp"

namespace impactgen_test {
namespace {

namespace limits = impactgen::limits;

using MassMatrixLimits = HostileModelTest;

// A spatial body at (x, y, z) with `rotations` entries cycling over the axes z, y, x, each
// about its own angle a<j> when `independent`, else about one of yaw, pitch and roll in turn;
// `text_before_body` gets the length of the text before the [[body]] table. Points moved by
// the angles alone keep M regular when the angles are more than three.
std::string rotating_body_model(int rotations, bool independent, std::size_t& text_before_body) {
  const int angles = independent ? rotations : 3;
  const auto angle = [&](int j) {
    static const char* const kEuler[] = {"yaw", "pitch", "roll"};
    return independent ? "a" + std::to_string(j) : std::string(kEuler[j % 3]);
  };
  std::string text = "name = \"m\"\ncoordinates = [\"x\", \"y\", \"z\"";
  for (int j = 0; j < angles; ++j) text += ", \"" + angle(j) + "\"";
  text += "]\n";
  text_before_body = text.size();
  text +=
      "[[body]]\nname = \"b\"\nmass = 1\ninertia = [\"1\", \"2\", \"3\"]\n"
      "position = [\"x\", \"y\", \"z\"]\nrotation = [";
  for (int j = 0; j < rotations; ++j)
    text += std::string(j == 0 ? "" : ", ") + "\"" + "zyx"[j % 3] + ":" + angle(j) + "\"";
  text += "]\n";
  for (int j = 0; independent && j < angles; j += 3) {
    text += "[[point]]\nname = \"p" + std::to_string(j) + "\"\nmass = 1\nposition = [";
    for (int i = j; i < j + 3 && i < angles; ++i)
      text += std::string(i == j ? "" : ", ") + "\"" + angle(i) + "\"";
    text += "]\n";
  }
  return text + "[contacts]\nfloor = \"z\"\n";
}

TEST_F(MassMatrixLimits, RotationsWithinTheLimitsGenerate) {
  for (const auto& [rotations, independent] : {std::pair{8, true}, std::pair{12, false}}) {
    SCOPED_TRACE(rotations);
    std::size_t body = 0;
    const RunResult run = generate(rotating_body_model(rotations, independent, body));
    EXPECT_EQ(run.exit_code, 0) << run.err;
    EXPECT_EQ(run.err, "");
  }
}

TEST_F(MassMatrixLimits, RotationsAboutIndependentAnglesBeyondTheLimitsAreRefused) {
  // 11 rotations: M has more than kMaxMassMatrixNodes nodes (10: 145,000); 14 to 40 ran past
  // 30 s
  for (const int rotations : {11, 14, 40}) {
    SCOPED_TRACE(rotations);
    std::filesystem::remove_all(dir_ / "out");  // what the case before may have written
    std::size_t body = 0;
    const std::string text = rotating_body_model(rotations, true, body);
    const RunResult run = generate(text);
    EXPECT_EQ(run.exit_code, 1);
    // 11: M's nodes, counted as its entries are finished (at the coordinate of the entry);
    // 14 and 40: the expansions, bounded before they run (at the body)
    const std::string at =
        rotations == 11 ? position_of(text, text.find("\"a0\"") + 1) : position_of(text, body);
    EXPECT_EQ(run.err.rfind("m.toml:" + at + ": error: ", 0), 0) << run.err;
    EXPECT_NE(
        run.err.find(rotations == 11 ? "(kMaxMassMatrixNodes, see Limits"
                                     : "body 'b' reaching the limit (kMaxMassMatrixExpansion"),
        std::string::npos)
        << run.err;
    EXPECT_EQ(std::count(run.err.begin(), run.err.end(), '\n'), 1);
    EXPECT_TRUE(nothing_written());
  }
}

TEST_F(MassMatrixLimits, ManyRotationsAboutThreeAnglesAreRefusedAtTheBody) {
  // the expansions of 40 rotations about yaw, pitch and roll form more than 20,000,000 nodes
  // (12 generate, 15 do not)
  std::size_t body = 0;
  const std::string text = rotating_body_model(40, false, body);
  const RunResult run = generate(text);
  EXPECT_EQ(run.exit_code, 1);
  EXPECT_EQ(run.err, "m.toml:" + position_of(text, body) +
                         ": error: expanding the mass matrix takes more than " +
                         std::to_string(limits::kMaxMassMatrixExpansion) +
                         " nodes, body 'b' reaching the limit (kMaxMassMatrixExpansion, see "
                         "Limits in docs/model-format.md); use fewer rotations about independent "
                         "angles, simpler positions, or fewer coordinates per point or body\n");
  EXPECT_TRUE(nothing_written());
}

// `points` points whose positions use every one of `coordinates` coordinates, and `contacts`
// contacts: a dense M; `coordinates_at` gets the offset of the '[' of the coordinates
std::string dense_model(int coordinates, int points, int contacts, std::size_t& coordinates_at) {
  std::string text = "name = \"m\"\ncoordinates = ";
  coordinates_at = text.size();
  for (int i = 0; i < coordinates; ++i)
    text += std::string(i == 0 ? "[" : ", ") + "\"q" + std::to_string(i) + "\"";
  text += "]\n";
  // pseudo-random coefficients 1..9 (an LCG): coefficients periodic in the coordinate index
  // made M's generic rank 14 of 24, and the rank check rightly refused the model
  std::uint32_t state = 1;
  for (int p = 0; p < points; ++p) {
    text += "[[point]]\nname = \"p" + std::to_string(p) + "\"\nmass = 1\nposition = [";
    for (int d = 0; d < 3; ++d) {
      text += d == 0 ? "\"" : ", \"";
      for (int i = 0; i < coordinates; ++i) {
        state = state * 1103515245u + 12345u;
        text += std::string(i == 0 ? "" : " + ") + std::to_string((state >> 16) % 9 + 1) +
                (d == 1 ? "*cos(q" : "*sin(q") + std::to_string(i) + ")";
      }
      text += "\"";
    }
    text += "]\n";
  }
  text += "[contacts]\n";
  for (int c = 0; c < contacts; ++c)
    text += "c" + std::to_string(c) + " = \"q" + std::to_string(c % coordinates) + " + " +
            std::to_string(c) + "\"\n";
  return text;
}

TEST_F(MassMatrixLimits, DenseMassMatrixWithManyContactsIsRefusedAtTheCoordinates) {
  // 60 coupled coordinates and 100 contacts took 48 s and wrote a 154 MB header
  std::size_t coordinates_at = 0;
  const std::string text = dense_model(60, 20, 100, coordinates_at);
  const RunResult run = generate(text);
  EXPECT_EQ(run.exit_code, 1);
  EXPECT_EQ(run.err.rfind("m.toml:" + position_of(text, coordinates_at) +
                              ": error: the impact formulas in the metric of the mass matrix "
                              "take about ",
                          0),
            0)
      << run.err;
  EXPECT_NE(run.err.find("(kMaxMetricWork, see Limits in docs/model-format.md)"),
            std::string::npos);
  EXPECT_TRUE(nothing_written());
}

TEST_F(MassMatrixLimits, DenseMassMatrixWithinTheMetricLimitGenerates) {
  std::size_t coordinates_at = 0;
  const RunResult run = generate(dense_model(24, 8, 20, coordinates_at));
  EXPECT_EQ(run.exit_code, 0) << run.err;
  EXPECT_EQ(run.err, "");
}

}  // namespace
}  // namespace impactgen_test
