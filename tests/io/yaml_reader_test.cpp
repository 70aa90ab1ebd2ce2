#include "io/yaml_reader.hpp"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include "auvplan/io/files.hpp"

namespace auvplan::io::detail {
namespace {

using ::testing::HasSubstr;

struct Toy {
  double mass = 1.0;
  Vec3 pos = Vec3::Zero();
  int count = 3;
  std::vector<double> radii;
};

Toy read_toy(const std::string& text) {
  SourceMap map{"toy.yaml", {}};
  const YAML::Node root = parse_yaml(text, "toy.yaml");
  MapReader r(root, "", map);
  Toy t;
  MapReader body = r.child("body", true);
  body.req("mass", t.mass);
  body.opt("position", t.pos);
  body.finish();
  r.opt("count", t.count);
  r.each("parts", false, [&](MapReader& p, std::size_t) {
    double rho = 0;
    p.req("radius", rho);
    t.radii.push_back(rho);
  });
  r.finish();
  return t;
}

std::string error_of(const std::string& text) {
  try {
    read_toy(text);
  } catch (const ConfigError& e) {
    return e.what();
  }
  return "no error";
}

TEST(MapReader, ReadsValuesAndKeepsDefaults) {
  const Toy t = read_toy("body:\n  mass: 2.5\nparts:\n  - {radius: 1}\n  - {radius: 2}\n");
  EXPECT_DOUBLE_EQ(t.mass, 2.5);
  EXPECT_EQ(t.pos, Vec3::Zero());
  EXPECT_EQ(t.count, 3);
  EXPECT_EQ(t.radii, (std::vector<double>{1, 2}));
}

TEST(MapReader, UnknownKeySuggestsNearest) {
  const std::string e = error_of("body:\n  mass: 2\n  positon: [1, 2, 3]\n");
  EXPECT_EQ(e, "toy.yaml:3:3: body.positon: unknown key; did you mean 'position'?");
}

TEST(MapReader, UnknownKeyFarFromAllListsValidOnes) {
  EXPECT_THAT(error_of("body: {mass: 1}\nzebra: 1\n"),
              HasSubstr("toy.yaml:2:1: zebra: unknown key; valid keys here are: body count parts"));
}

TEST(MapReader, MissingKeyNamesParentLine) {
  EXPECT_EQ(error_of("count: 2\nbody:\n  position: [1, 2, 3]\n"),
            "toy.yaml:3:3: body.mass: is missing; it is required here");
}

TEST(MapReader, WrongTypeAndWrongLength) {
  EXPECT_EQ(error_of("body:\n  mass: heavy\n"),
            "toy.yaml:2:9: body.mass: is 'heavy'; expected a number");
  EXPECT_EQ(error_of("body:\n  mass: 1\n  position: [1, 2]\n"),
            "toy.yaml:3:13: body.position: has 2 numbers; expected a list of 3");
  EXPECT_EQ(error_of("body: {mass: 1}\ncount: 2.5\n"),
            "toy.yaml:2:8: count: is '2.5'; expected a whole number in decimal digits (no "
            "leading zero, no 0x)");
  EXPECT_EQ(error_of("body: {mass: 1}\nparts:\n  - {radius: x}\n"),
            "toy.yaml:3:14: parts[0].radius: is 'x'; expected a number");
}

TEST(MapReader, NonFiniteNumbersAreRejected) {
  EXPECT_EQ(error_of("body:\n  mass: .nan\n"),
            "toy.yaml:2:9: body.mass: is '.nan'; expected a finite number");
  EXPECT_EQ(error_of("body:\n  mass: .inf\n"),
            "toy.yaml:2:9: body.mass: is '.inf'; expected a finite number");
}

TEST(MapReader, SyntaxErrorAndEmptyFile) {
  EXPECT_THAT(error_of("body: [1, 2\n"), HasSubstr("toy.yaml:2:1: YAML syntax error"));
  EXPECT_EQ(error_of(""), "toy.yaml: the file is empty; expected a YAML mapping");
  EXPECT_EQ(error_of("- 1\n- 2\n"),
            "toy.yaml:1:1: (top level): is a list; expected a mapping of keys");
}

TEST(MapReader, DuplicateAndNonScalarKeysAreRefusedWhereTheyStand) {
  // yaml-cpp alone keeps the first of two equal keys; the second would be ignored.
  EXPECT_EQ(error_of("body:\n  mass: 1\n  mass: 2\n"),
            "toy.yaml:3:3: mass: duplicate key (first given at line 2); expected each key once");
  EXPECT_EQ(error_of("body: {mass: 1}\ncount: 2\ncount: 3\n"),
            "toy.yaml:3:1: count: duplicate key (first given at line 2); expected each key once");
  EXPECT_EQ(error_of("? [a, b]\n: 1\nbody: {mass: 1}\n"),
            "toy.yaml:1:3: a mapping key is a list; expected a plain name");
  EXPECT_EQ(error_of("parts:\n  - {radius: 1, radius: 2}\nbody: {mass: 1}\n"),
            "toy.yaml:2:17: radius: duplicate key (first given at line 2); expected each key once");
}

TEST(MapReader, WholeNumbersAreDecimalOnly) {
  // yaml-cpp would read these as octal 8 and hexadecimal 16.
  EXPECT_EQ(error_of("body: {mass: 1}\ncount: 010\n"),
            "toy.yaml:2:8: count: is '010'; expected a whole number in decimal digits (no "
            "leading zero, no 0x)");
  EXPECT_THAT(error_of("body: {mass: 1}\ncount: 0x10\n"), HasSubstr("is '0x10'; expected a whole"));
  EXPECT_THAT(error_of("body: {mass: 1}\ncount: 99999999999\n"), HasSubstr("is '99999999999'"));
  EXPECT_EQ(read_toy("body: {mass: 1}\ncount: 0\n").count, 0);
  EXPECT_EQ(read_toy("body: {mass: 1}\ncount: -12\n").count, -12);
  EXPECT_EQ(read_toy("body: {mass: 1}\ncount: +7\n").count, 7);
}

TEST(MapReader, DeepNestingIsRefusedBeforeItIsWalked) {
  std::string deep = "body: {mass: 1}\nx: ";
  for (int i = 0; i < 70; ++i) deep += "[";
  for (int i = 0; i < 70; ++i) deep += "]";
  EXPECT_THAT(error_of(deep + "\n"), HasSubstr("nested more than 64 levels deep"));
}

TEST(ReadTextFile, ADirectoryIsNotAnEmptyFile) {
  const std::string dir = testing::TempDir() + "auvplan_yaml_dir";
  std::filesystem::create_directories(dir);
  try {
    read_text_file(dir);
    FAIL();
  } catch (const ConfigError& e) {
    EXPECT_EQ(std::string(e.what()), dir + ": is a directory; expected a YAML file");
  }
}

TEST(SourceMap, IssuesArePlacedAtTheirKeyOrNearestAncestor) {
  SourceMap map{"toy.yaml", {}};
  MapReader r(parse_yaml("body:\n  mass: -1\n", "toy.yaml"), "", map);
  double m;
  MapReader b = r.child("body");
  b.req("mass", m);
  try {
    throw_issues({{"body.mass", "must be > 0, got -1"}, {"body.other", "x"}}, map);
    FAIL();
  } catch (const ConfigError& e) {
    EXPECT_EQ(std::string(e.what()),
              "toy.yaml:2:9: body.mass: must be > 0, got -1 (and 1 more problem(s); check-config "
              "lists them all)");
  }
  EXPECT_EQ(map.find("body.absent[3]").line, 1);  // falls back to "body"
}

TEST(EditDistance, Basics) {
  EXPECT_EQ(edit_distance("kitten", "sitting"), 3u);
  EXPECT_EQ(nearest_key("radus", {"radius", "height"}), "radius");
  EXPECT_EQ(nearest_key("zzzzzz", {"radius", "height"}), "");
}

class FilesTest : public ::testing::Test {
 protected:
  void SetUp() override {
    // One folder per test: ctest -j runs the tests of this fixture in parallel processes.
    dir_ = std::filesystem::path(AUVPLAN_TEST_TMP) / "files_test" /
           ::testing::UnitTest::GetInstance()->current_test_info()->name();
    std::filesystem::remove_all(dir_);
    make_directories(dir_.string());
  }
  std::string path(const std::string& name) const { return (dir_ / name).string(); }
  std::filesystem::path dir_;
};

TEST_F(FilesTest, AtomicFileLeavesNothingUntilCommit) {
  {
    AtomicFile f(path("a.txt"));
    f.stream() << "half";
  }
  EXPECT_FALSE(std::filesystem::exists(path("a.txt")));
  EXPECT_EQ(std::distance(std::filesystem::directory_iterator(dir_), {}), 0);
  write_file_atomic(path("a.txt"), "whole\n");
  std::ifstream in(path("a.txt"));
  std::string s;
  std::getline(in, s);
  EXPECT_EQ(s, "whole");
  EXPECT_THROW(write_file_atomic(path("no/such/dir/x.txt"), "x"), IoError);
}

TEST_F(FilesTest, CsvReadsAndRejectsBadCells) {
  write_file_atomic(path("ok.csv"), "tau_u,tau_v\n1, 2\n\n3,4.5\n");
  const CsvTable t = read_csv(path("ok.csv"));
  EXPECT_EQ(t.header, (std::vector<std::string>{"tau_u", "tau_v"}));
  ASSERT_EQ(t.rows.size(), 2u);
  EXPECT_DOUBLE_EQ(t.rows[1][1], 4.5);
  EXPECT_EQ(t.column("tau_v"), 1);
  write_file_atomic(path("bad.csv"), "a,b\n1,2\n1,nan\n");
  try {
    read_csv(path("bad.csv"));
    FAIL();
  } catch (const ConfigError& e) {
    EXPECT_THAT(e.what(), HasSubstr("bad.csv:3: column 'b': 'nan' is not a finite number"));
  }
  write_file_atomic(path("short.csv"), "a,b\n1\n");
  EXPECT_THROW(read_csv(path("short.csv")), ConfigError);
  EXPECT_THROW(read_csv(path("missing.csv")), ConfigError);
}

}  // namespace
}  // namespace auvplan::io::detail
