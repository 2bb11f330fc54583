// @file test_model_reader_v2.cpp: the reader on format v2 models (issue 12): the top-level
// generalized coordinates, points placed by 'position', planar and spatial [[body]] tables with
// every shape of inertia, each text with its line and column in the file; v1 models keep the v2
// fields empty; the limits on coordinates and on points and bodies together.
#include <gtest/gtest.h>

#include <optional>
#include <string>
#include <vector>

#include "impactgen/model/model_reader.hpp"
#include "impactgen/support/input_limits.hpp"

namespace impactgen {
namespace {

// A v2 model with a point, a planar body and two spatial bodies (a 3x3 and a principal
// inertia); the tests expect positions counted in this text, from line 1 (`name = ...`).
constexpr const char* kV2Model = R"m(name = "rods"
coordinates = ["th1", "th2", "x", "y", "z"]

[[point]]
name = "tip"
mass = 0.5
position = ["sin(th1)", -1, "0"]

[[body]]
name = "rod"
mass = "2"
inertia = "1/6"
position = ["sin(th1)/2", "-cos(th1)/2"]
angle = "th1"

[[body]]
name = "box"
mass = 3
inertia = [[1, 0, 0], [0, "2", 0], [0, 0, 3.5]]
position = ["x", "y", "z"]
rotation = ["z:th2", "x:th1"]

[[body]]
name = "disc"
mass = 1
inertia = ["a", "b", "c"]
position = ["x", "y", "z"]
rotation = ["y:th2"]

[contacts]
floor = "y"
)m";

// "line:col" of a position, for readable comparisons
std::string at(SourcePos pos) {
  return std::to_string(pos.line) + ":" + std::to_string(pos.column);
}

// the texts of located texts
std::vector<std::string> texts(const std::vector<LocatedText>& located) {
  std::vector<std::string> out;
  out.reserve(located.size());
  for (const LocatedText& t : located) out.push_back(t.text);
  return out;
}

// reads `text` as m.toml; `diagnostics` gets what the reader reported
std::optional<ParsedModel> read(const std::string& text, std::string& diagnostics) {
  Diagnostics diags("m.toml");
  std::optional<ParsedModel> model = read_model(text, diags);
  diagnostics = diags.to_string();
  return model;
}

TEST(ModelReaderV2, ReadsTheGeneralizedCoordinatesWithTheirPositions) {
  std::string diagnostics;
  const auto model = read(kV2Model, diagnostics);
  ASSERT_TRUE(model) << diagnostics;
  EXPECT_EQ(diagnostics, "");
  ASSERT_TRUE(model->coordinates);
  EXPECT_EQ(texts(*model->coordinates), (std::vector<std::string>{"th1", "th2", "x", "y", "z"}));
  EXPECT_EQ(at(model->coordinates_pos), "2:15");
  EXPECT_EQ(at((*model->coordinates)[0].pos), "2:17");
  EXPECT_EQ(at((*model->coordinates)[1].pos), "2:24");
}

TEST(ModelReaderV2, ReadsAPointPlacedByPositionWithNumbersAsWritten) {
  std::string diagnostics;
  const auto model = read(kV2Model, diagnostics);
  ASSERT_TRUE(model) << diagnostics;
  ASSERT_EQ(model->points.size(), 1u);
  const ParsedPoint& point = model->points[0];
  EXPECT_EQ(at(point.pos), "4:1");
  EXPECT_EQ(point.mass->text, "0.5");
  EXPECT_TRUE(point.coordinates.empty());
  EXPECT_EQ(at(point.coordinates_pos), "0:0");
  EXPECT_EQ(texts(point.position), (std::vector<std::string>{"sin(th1)", "-1", "0"}));
  EXPECT_EQ(at(point.position_pos), "7:12");
  EXPECT_EQ(at(point.position[0].pos), "7:14");
  EXPECT_EQ(at(point.position[1].pos), "7:25");
  EXPECT_EQ(at(point.position[2].pos), "7:30");
}

TEST(ModelReaderV2, ReadsAPlanarBody) {
  std::string diagnostics;
  const auto model = read(kV2Model, diagnostics);
  ASSERT_TRUE(model) << diagnostics;
  ASSERT_EQ(model->bodies.size(), 3u);
  const ParsedBody& rod = model->bodies[0];
  EXPECT_EQ(at(rod.pos), "9:1");
  EXPECT_EQ(rod.name->text, "rod");
  EXPECT_EQ(rod.mass->text, "2");
  EXPECT_EQ(rod.inertia_shape, InertiaShape::scalar);
  EXPECT_EQ(texts(rod.inertia), (std::vector<std::string>{"1/6"}));
  EXPECT_EQ(at(rod.inertia_pos), "12:11");
  EXPECT_EQ(at(rod.inertia[0].pos), "12:12");
  EXPECT_EQ(texts(rod.position), (std::vector<std::string>{"sin(th1)/2", "-cos(th1)/2"}));
  EXPECT_EQ(at(rod.position_pos), "13:12");
  ASSERT_TRUE(rod.angle);
  EXPECT_EQ(rod.angle->text, "th1");
  EXPECT_EQ(at(rod.angle->pos), "14:10");
  EXPECT_TRUE(rod.rotation.empty());
  EXPECT_EQ(at(rod.rotation_pos), "0:0");
}

TEST(ModelReaderV2, ReadsASpatialBodyWithAFullInertiaRowByRow) {
  std::string diagnostics;
  const auto model = read(kV2Model, diagnostics);
  ASSERT_TRUE(model) << diagnostics;
  ASSERT_EQ(model->bodies.size(), 3u);
  const ParsedBody& box = model->bodies[1];
  EXPECT_EQ(at(box.pos), "16:1");
  EXPECT_EQ(box.inertia_shape, InertiaShape::matrix);
  EXPECT_EQ(texts(box.inertia),
            (std::vector<std::string>{"1", "0", "0", "0", "2", "0", "0", "0", "3.5"}));
  EXPECT_EQ(at(box.inertia_pos), "19:11");
  EXPECT_EQ(at(box.inertia[0].pos), "19:13");
  EXPECT_EQ(at(box.inertia[4].pos), "19:28");
  EXPECT_EQ(at(box.inertia[8].pos), "19:43");
  EXPECT_EQ(texts(box.position), (std::vector<std::string>{"x", "y", "z"}));
  EXPECT_FALSE(box.angle);
  EXPECT_EQ(texts(box.rotation), (std::vector<std::string>{"z:th2", "x:th1"}));
  EXPECT_EQ(at(box.rotation_pos), "21:12");
  EXPECT_EQ(at(box.rotation[0].pos), "21:14");
  EXPECT_EQ(at(box.rotation[1].pos), "21:23");
}

TEST(ModelReaderV2, ReadsASpatialBodyWithPrincipalMoments) {
  std::string diagnostics;
  const auto model = read(kV2Model, diagnostics);
  ASSERT_TRUE(model) << diagnostics;
  ASSERT_EQ(model->bodies.size(), 3u);
  const ParsedBody& disc = model->bodies[2];
  EXPECT_EQ(disc.inertia_shape, InertiaShape::principal);
  EXPECT_EQ(texts(disc.inertia), (std::vector<std::string>{"a", "b", "c"}));
  EXPECT_EQ(at(disc.inertia[0].pos), "26:13");
  EXPECT_EQ(texts(disc.rotation), (std::vector<std::string>{"y:th2"}));
}

TEST(ModelReaderV2, AnEmptyCoordinateListIsFormatV2) {
  std::string diagnostics;
  const auto model = read(
      "name = \"m\"\ncoordinates = []\n[[body]]\nname = \"b\"\nmass = 1\n"
      "inertia = 1\nposition = [0, 0]\nangle = 0\n",
      diagnostics);
  ASSERT_TRUE(model) << diagnostics;
  ASSERT_TRUE(model->coordinates);
  EXPECT_TRUE(model->coordinates->empty());
  EXPECT_EQ(at(model->coordinates_pos), "2:15");
  EXPECT_TRUE(model->points.empty());
  ASSERT_EQ(model->bodies.size(), 1u);
}

TEST(ModelReaderV2, FormatV1ModelsLeaveTheV2FieldsEmpty) {
  std::string diagnostics;
  const auto model = read(
      "name = \"m\"\n[[point]]\nname = \"p\"\nmass = 1\n"
      "coordinates = [\"x\", \"y\"]\n[contacts]\nfloor = \"y\"\n",
      diagnostics);
  ASSERT_TRUE(model) << diagnostics;
  EXPECT_FALSE(model->coordinates);
  EXPECT_TRUE(model->bodies.empty());
  ASSERT_EQ(model->points.size(), 1u);
  EXPECT_EQ(texts(model->points[0].coordinates), (std::vector<std::string>{"x", "y"}));
  EXPECT_TRUE(model->points[0].position.empty());
  EXPECT_EQ(at(model->points[0].position_pos), "0:0");
}

TEST(ModelReaderV2, CoordinatesBeyondTheLimitAreRefusedAtTheFirstOneTooMany) {
  std::string list;
  for (std::size_t i = 0; i <= limits::kMaxCoordinates; ++i)
    list += (i ? ", " : "") + std::string("\"q") + std::to_string(i) + "\"";
  const std::string head = "name = \"m\"\ncoordinates = [";
  const std::string text =
      head + list + "]\n[[point]]\nname = \"p\"\nmass = 1\nposition = [\"q0\"]\n";
  // the opening quote of item number kMaxCoordinates, on line 2
  const std::size_t quote = text.find("\"q" + std::to_string(limits::kMaxCoordinates) + "\"");
  const std::size_t column = quote - text.find('\n');
  std::string diagnostics;
  EXPECT_FALSE(read(text, diagnostics));
  EXPECT_EQ(diagnostics, "m.toml:2:" + std::to_string(column) + ": error: the model has " +
                             std::to_string(limits::kMaxCoordinates + 1) +
                             " coordinates, more than the limit of " +
                             std::to_string(limits::kMaxCoordinates) +
                             " (kMaxCoordinates, see Limits in docs/model-format.md)\n");
}

TEST(ModelReaderV2, PointsAndBodiesCountTogetherAgainstThePointLimit) {
  // alternating [[point]] and [[body]] tables of 5 lines each, one more than the limit: the
  // first one too many (in file order, not per kind) is the error's place
  std::string text = "name = \"m\"\ncoordinates = [\"x\"]\n";
  std::size_t line = 3, first_too_many_line = 0;
  for (std::size_t i = 0; i <= limits::kMaxPoints; ++i) {
    if (i == limits::kMaxPoints) first_too_many_line = line;
    if (i % 2 == 0)
      text += "[[point]]\nname = \"p" + std::to_string(i) + "\"\nmass = 1\nposition = [\"x\"]\n\n";
    else
      text += "[[body]]\nname = \"b" + std::to_string(i) +
              "\"\nmass = 1\ninertia = 1\nposition = [\"x\", 0]\nangle = \"x\"\n";
    line += i % 2 == 0 ? 5 : 6;
  }
  std::string diagnostics;
  EXPECT_FALSE(read(text, diagnostics));
  EXPECT_EQ(diagnostics, "m.toml:" + std::to_string(first_too_many_line) +
                             ":1: error: the model has " + std::to_string(limits::kMaxPoints + 1) +
                             " points and bodies, more than the limit of " +
                             std::to_string(limits::kMaxPoints) +
                             " (kMaxPoints, see Limits in docs/model-format.md)\n");
}

}  // namespace
}  // namespace impactgen
