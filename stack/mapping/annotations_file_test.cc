#include "stack/mapping/annotations_file.h"

#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>

#include "stack/common/error.h"

namespace sws::mapping {
namespace {

const MapFrame kFrame(GeoOrigin{40.607, -75.378, 110.0});

// The example of docs/map-files.md.
constexpr const char* kExample = R"(
crossings:
  - name: Vine Street south
    from: {x_m: -58.0, y_m: -87.5}
    to: {x_m: -46.0, y_m: -87.5}
    stop: true
    speed_limit_mps: 1.0
    street: Vine Street
  - name: by latitude and longitude
    from: {latitude_deg: 40.6061, longitude_deg: -75.3790}
    to: {latitude_deg: 40.6062, longitude_deg: -75.3790}
remove_crossings:
  - {name: driveway dip, at: {x_m: 12.0, y_m: -87.5}, radius_m: 5.0}
stretches:
  - name: school zone
    points: [{x_m: 10.0, y_m: -87.5}, {x_m: 40.0, y_m: -87.5}]
    radius_m: 2.0
    speed_limit_mps: 0.6
    stop: true
    closed: true
    street: Packard Avenue
  - {points: [{x_m: 0.0, y_m: 0.0}], speed_limit_mps: 0.8}
)";

std::filesystem::path Write(const std::string& name, const std::string& text) {
  const std::filesystem::path file = std::filesystem::temp_directory_path() / ("sws_annotations_test_" + name);
  std::ofstream(file) << text;
  return file;
}

TEST(AnnotationsFile, ReadsTheDocumentedFormat) {
  const std::filesystem::path file = Write("example.yaml", kExample);
  const RouteAnnotations a = LoadRouteAnnotations(file, kFrame);
  std::filesystem::remove(file);
  EXPECT_EQ(a.source, file.string());
  ASSERT_EQ(a.crossings.size(), 2u);
  EXPECT_EQ(a.crossings[0].name, "Vine Street south");
  EXPECT_EQ(a.crossings[0].where, file.string() + ": crossings[0] 'Vine Street south'");
  EXPECT_EQ(a.crossings[0].from_m, Eigen::Vector2d(-58.0, -87.5));
  EXPECT_EQ(a.crossings[0].to_m, Eigen::Vector2d(-46.0, -87.5));
  EXPECT_TRUE(a.crossings[0].stop);
  EXPECT_DOUBLE_EQ(a.crossings[0].speed_limit_mps, 1.0);
  EXPECT_EQ(a.crossings[0].street, "Vine Street");
  // Degrees go through the map frame: 0.0001 deg of latitude is 11.1 m north.
  const Eigen::Vector2d d = a.crossings[1].to_m - a.crossings[1].from_m;
  EXPECT_NEAR(d.y(), 11.1, 0.05);
  EXPECT_NEAR(d.x(), 0.0, 0.5);  // UTM grid convergence only
  EXPECT_TRUE(std::isnan(a.crossings[1].speed_limit_mps));  // the config's crossing speed
  ASSERT_EQ(a.removals.size(), 1u);
  EXPECT_EQ(a.removals[0].at_m, Eigen::Vector2d(12.0, -87.5));
  EXPECT_DOUBLE_EQ(a.removals[0].radius_m, 5.0);
  ASSERT_EQ(a.stretches.size(), 2u);
  EXPECT_EQ(a.stretches[0].points_m.size(), 2u);
  EXPECT_TRUE(a.stretches[0].stop && a.stretches[0].closed);
  EXPECT_EQ(a.stretches[0].street, "Packard Avenue");
  EXPECT_EQ(a.stretches[1].name, "stretches[1]");  // unnamed: its key
  EXPECT_DOUBLE_EQ(a.stretches[1].radius_m, 2.0);
  EXPECT_FALSE(a.stretches[1].stop || a.stretches[1].closed);
}

// The message of the InputError for `yaml`, which must name the file.
std::string ErrorFor(const std::string& yaml) {
  try {
    ParseRouteAnnotations(yaml, "notes.yaml", kFrame);
  } catch (const InputError& e) {
    const std::string message = e.what();
    EXPECT_NE(message.find("notes.yaml"), std::string::npos) << message;
    return message;
  }
  ADD_FAILURE() << "no error for:\n" << yaml;
  return "";
}

void ExpectContains(const std::string& message, const std::string& fragment) {
  EXPECT_NE(message.find(fragment), std::string::npos) << "'" << fragment << "' not in: " << message;
}

TEST(AnnotationsFile, BadFilesAreInputErrorsNamingFileEntryAndWhatIsWrong) {
  EXPECT_THROW(LoadRouteAnnotations("/no/such/annotations.yaml", kFrame), InputError);
  try {
    LoadRouteAnnotations("/no/such/annotations.yaml", kFrame);
  } catch (const InputError& e) {
    ExpectContains(e.what(), "/no/such/annotations.yaml: cannot read file (no such file)");
  }
  ExpectContains(ErrorFor("crossings: [{from: {x_m: 1, y_m: 2}\n"), "notes.yaml:2:1: YAML syntax error");
  ExpectContains(ErrorFor("- just a list\n"), "expected a YAML mapping at the top level");
  ExpectContains(ErrorFor("crosings: []\n"), "unknown key 'crosings'");
  ExpectContains(ErrorFor("crossings: [{from: {x_m: 1, y_m: 2}, to: {x_m: 9, y_m: 2}, stopp: true}]\n"),
                 "unknown key 'crossings[0].stopp'");
  ExpectContains(ErrorFor("stretches: [{points: [{x_m: 1, y_m: 2}], speed_limit_mps: fast}]\n"),
                 "stretches[0].speed_limit_mps: expected a number, got 'fast'");
  ExpectContains(ErrorFor("stretches: [{points: [{x_m: 1, y_m: 2}], speed_limit_mps: -0.5}]\n"),
                 "stretches[0].speed_limit_mps: -0.5 is out of range [0.05, 5]");
  ExpectContains(ErrorFor("crossings: [{from: {x_m: 1, y_m: 2}, to: {x_m: 9, y_m: 2}, speed_limit_mps: -1}]\n"),
                 "crossings[0].speed_limit_mps: -1 is out of range");
  ExpectContains(ErrorFor("stretches: [{points: [{x_m: 1, y_m: 2}], stop: maybe}]\n"), "expected true or false, got 'maybe'");
  ExpectContains(ErrorFor("crossings: [{name: Vine, to: {x_m: 9, y_m: 2}}]\n"), "missing required key 'crossings[0].from'");
  ExpectContains(ErrorFor("crossings: [{name: Vine, from: {x_m: 1}, to: {x_m: 9, y_m: 2}}]\n"),
                 "crossings[0] 'Vine'.from: give either x_m and y_m or latitude_deg and longitude_deg");
  ExpectContains(ErrorFor("remove_crossings: [{at: {x_m: 1, y_m: 2, latitude_deg: 40.6, longitude_deg: -75.3}}]\n"),
                 "remove_crossings[0].at: give either");
  ExpectContains(ErrorFor("remove_crossings: [{at: {x_m: 1, y_m: 2}, radius_m: 0}]\n"), "radius_m: 0 is out of range");
  ExpectContains(ErrorFor("crossings: [{name: Vine, from: {x_m: 1, y_m: 2}, to: {x_m: 1.2, y_m: 2}}]\n"),
                 "crossings[0] 'Vine': from and to are less than 0.5 m apart");
  ExpectContains(ErrorFor("stretches: [{name: empty, points: []}]\n"), "stretches[0] 'empty'.points: give at least one point");
  ExpectContains(ErrorFor("stretches: [{name: idle, points: [{x_m: 1, y_m: 2}], radius_m: 3}]\n"),
                 "stretches[0] 'idle': sets nothing");
  ExpectContains(ErrorFor("stretches: {points: []}\n"), "stretches: expected a sequence");
}

}  // namespace
}  // namespace sws::mapping
