#include <gtest/gtest.h>

#include <fstream>
#include <string>

#include <yaml-cpp/yaml.h>

#include "tracked_planner/common/status.h"
#include "tracked_planner/common/yaml_fields.h"

namespace tracked_planner {
namespace {

struct Inner {
  double gain = 1.0;
};

struct Outer {
  int count = 3;
  double ratio = 0.5;
  bool on = false;
  std::string name = "a";
  Inner inner;
};

const YamlFields<Inner>& innerFields() {
  static const YamlFields<Inner> table = [] {
    YamlFields<Inner> f;
    f.add("gain", &Inner::gain, 0.0, 10.0);
    return f;
  }();
  return table;
}

const YamlFields<Outer>& outerFields() {
  static const YamlFields<Outer> table = [] {
    YamlFields<Outer> f;
    f.add("count", &Outer::count);
    f.add("ratio", &Outer::ratio, 0.0, 1.0);
    f.add("on", &Outer::on);
    f.add("name", [](const YAML::Node& v, Outer& o) { o.name = "<" + v.as<std::string>() + ">"; });
    f.addSection("inner", innerFields(), [](Outer& o) { return &o.inner; });
    return f;
  }();
  return table;
}

// The message of the Error(kInvalidInput) that reading `text` throws ("" if none).
std::string readError(const std::string& text) {
  Outer o;
  try {
    outerFields().read(YAML::Load(text), "outer", "file.yaml", &o);
  } catch (const Error& e) {
    EXPECT_EQ(e.status(), Status::kInvalidInput);
    return e.what();
  }
  return "";
}

TEST(YamlFields, ReadsKnownKeysAndKeepsMissingOnes) {
  Outer o;
  outerFields().read(YAML::Load("count: 7\non: true\nname: b\ninner: {gain: 2.5}"), "outer",
                     "file.yaml", &o);
  EXPECT_EQ(o.count, 7);
  EXPECT_TRUE(o.on);
  EXPECT_EQ(o.name, "<b>");
  EXPECT_EQ(o.inner.gain, 2.5);
  EXPECT_EQ(o.ratio, 0.5);  // missing: the default stays
  Outer untouched;
  outerFields().read(YAML::Node(), "outer", "file.yaml", &untouched);
  outerFields().read(YAML::Load("~"), "outer", "file.yaml", &untouched);
  EXPECT_EQ(untouched.count, 3);
}

TEST(YamlFields, ErrorsNameTheOriginAndTheQualifiedKey) {
  EXPECT_EQ(readError("count: 1\nbogus: 2"), "file.yaml: unknown key outer.bogus");
  EXPECT_EQ(readError("inner: {gian: 2}"), "file.yaml: unknown key outer.inner.gian");
  EXPECT_EQ(readError("count: abc"), "file.yaml: bad value 'abc' for outer.count");
  EXPECT_EQ(readError("on: [1, 2]"), "file.yaml: bad value for outer.on");
  EXPECT_EQ(readError("[1, 2]"), "file.yaml: outer must be a mapping of key: value");
  EXPECT_EQ(readError("inner: 3"), "file.yaml: outer.inner must be a mapping of key: value");
  Outer o;
  try {
    outerFields().read(YAML::Load("bogus: 1"), "", "file.yaml", &o);
    ADD_FAILURE() << "unknown top-level key accepted";
  } catch (const Error& e) {
    EXPECT_EQ(std::string(e.what()), "file.yaml: unknown key bogus");
  }
}

TEST(YamlFields, RangesAreCheckedOnValidation) {
  Outer o;
  EXPECT_NO_THROW(outerFields().checkRanges(o, "outer: "));
  o.ratio = 1.5;
  try {
    outerFields().checkRanges(o, "outer: ");
    ADD_FAILURE() << "ratio 1.5 accepted";
  } catch (const Error& e) {
    EXPECT_EQ(e.status(), Status::kInvalidInput);
    EXPECT_EQ(std::string(e.what()), "outer: ratio = 1.5 is outside [0, 1]");
  }
  o.ratio = std::nan("");
  EXPECT_THROW(outerFields().checkRanges(o, ""), Error);
  Inner i;
  i.gain = -1.0;
  EXPECT_THROW(innerFields().checkRanges(i, ""), Error);
}

TEST(YamlFields, FilesThatCannotBeReadAreTypedErrors) {
  try {
    loadYamlFile("/nonexistent/settings.yaml");
    ADD_FAILURE() << "missing file read";
  } catch (const Error& e) {
    EXPECT_EQ(std::string(e.what()), "cannot read '/nonexistent/settings.yaml'");
  }
  const std::string path = ::testing::TempDir() + "/yaml_fields_bad.yaml";
  std::ofstream(path) << "a: [1, 2\n";
  try {
    loadYamlFile(path);
    ADD_FAILURE() << "bad syntax read";
  } catch (const Error& e) {
    EXPECT_EQ(std::string(e.what()).rfind("'" + path + "': ", 0), 0u) << e.what();
  }
  EXPECT_THROW(yamlSection(YAML::Load("[1]"), "planner", path), Error);
  EXPECT_FALSE(yamlSection(YAML::Load("other: 1"), "planner", path));
  EXPECT_EQ(yamlSection(YAML::Load("planner: {a: 1}"), "planner", path)["a"].as<int>(), 1);
}

}  // namespace
}  // namespace tracked_planner
