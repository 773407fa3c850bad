#include "stack/common/config.h"

#include <gtest/gtest.h>

namespace sws {
namespace {

struct Inner {
  double width_m = 3.0;
  std::vector<int> cells;
  template <class A>
  void Visit(A& a) {
    a("width_m", width_m, {0.5, 10.0});
    a("cells", cells, {0, 9});
  }
};

struct Outer {
  std::string name;
  int count = 1;
  bool enabled = false;
  std::string mode = "loop";
  Inner inner;
  std::vector<Inner> list;
  template <class A>
  void Visit(A& a) {
    a.Required("name", name);
    a("count", count, {1, 100});
    a("enabled", enabled);
    a("mode", mode, OneOf{{"loop", "all"}});
    a("inner", inner);
    a("list", list);
  }
};

Outer Parse(const std::string& yaml) {
  Outer o;
  ConfigReader::Parse(yaml, "test.yaml").ReadInto(o);
  return o;
}

// The InputError message for `yaml`, or "" when it parses.
std::string ErrorOf(const std::string& yaml) {
  try {
    Parse(yaml);
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

}  // namespace

TEST(ConfigReader, ReadsFieldsAndKeepsDefaults) {
  const Outer o = Parse("name: a\ninner:\n  cells: [1, 2]\nlist:\n  - {width_m: 1.5}\n  - {}\nenabled: true\n");
  EXPECT_EQ(o.name, "a");
  EXPECT_EQ(o.count, 1);
  EXPECT_TRUE(o.enabled);
  EXPECT_DOUBLE_EQ(o.inner.width_m, 3.0);
  EXPECT_EQ(o.inner.cells, (std::vector<int>{1, 2}));
  ASSERT_EQ(o.list.size(), 2u);
  EXPECT_DOUBLE_EQ(o.list[0].width_m, 1.5);
  EXPECT_DOUBLE_EQ(o.list[1].width_m, 3.0);
}

TEST(ConfigReader, UnknownKeyNamesFileLineAndDottedKey) {
  const std::string e = ErrorOf("name: a\ninner:\n  widht_m: 2\n");
  EXPECT_NE(e.find("test.yaml:3:3"), std::string::npos) << e;
  EXPECT_NE(e.find("unknown key 'inner.widht_m'"), std::string::npos) << e;
  EXPECT_NE(e.find("width_m"), std::string::npos) << "lists the known keys: " << e;
}

TEST(ConfigReader, OutOfRangeNamesKeyAndBounds) {
  const std::string e = ErrorOf("name: a\ninner:\n  width_m: -1\n");
  EXPECT_NE(e.find("test.yaml:3:12"), std::string::npos) << e;
  EXPECT_NE(e.find("inner.width_m"), std::string::npos) << e;
  EXPECT_NE(e.find("out of range [0.5, 10]"), std::string::npos) << e;
}

TEST(ConfigReader, WrongTypes) {
  EXPECT_NE(ErrorOf("name: a\ncount: 2.5\n").find("count: expected an integer, got '2.5'"), std::string::npos);
  EXPECT_NE(ErrorOf("name: a\nenabled: maybe\n").find("expected true or false"), std::string::npos);
  EXPECT_NE(ErrorOf("name: a\ninner: 3\n").find("inner: expected a mapping"), std::string::npos);
  EXPECT_NE(ErrorOf("name: a\nlist: {a: 1}\n").find("list: expected a sequence"), std::string::npos);
  EXPECT_NE(ErrorOf("name: a\ninner: {width_m: abc}\n").find("expected a number, got 'abc'"), std::string::npos);
  EXPECT_NE(ErrorOf("name: a\nlist: [{width_m: 99}]\n").find("list[0].width_m"), std::string::npos);
}

TEST(ConfigReader, EnumsAndRequiredFields) {
  EXPECT_NE(ErrorOf("name: a\nmode: ring\n").find("'ring' is not one of: loop, all"), std::string::npos);
  EXPECT_NE(ErrorOf("count: 2\n").find("missing required key 'name'"), std::string::npos);
}

TEST(ConfigReader, SyntaxErrorAndMissingFile) {
  EXPECT_NE(ErrorOf("name: [a\n").find("YAML syntax error"), std::string::npos);
  EXPECT_NE(ErrorOf("- a\n- b\n").find("expected a YAML mapping"), std::string::npos);
  try {
    ConfigReader::Open("/nonexistent/world.yaml");
    FAIL() << "no error";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("/nonexistent/world.yaml: cannot read file (no such file)"), std::string::npos);
  }
}

TEST(JsonArchive, WritesEveryField) {
  const Outer o = Parse("name: a\ncount: 3\nlist: [{width_m: 2}]\n");
  const auto j = JsonArchive::ToJson(o);
  EXPECT_EQ(j["name"], "a");
  EXPECT_EQ(j["count"], 3);
  EXPECT_EQ(j["inner"]["width_m"], 3.0);
  EXPECT_EQ(j["list"][0]["width_m"], 2.0);
}

}  // namespace sws
