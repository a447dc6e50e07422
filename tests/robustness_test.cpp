// Malformed input the fixtures do not cover: missing and oversized files,
// too many bodies, deep nesting, random bytes, truncated and mutated files.
// Every outcome must be a Model or a ModelError: never a crash, hang or other exception.
#include "model_io.hpp"
#include "paths.hpp"

#include <gtest/gtest.h>

#include <sys/stat.h>
#include <unistd.h>

#include <fstream>
#include <random>
#include <sstream>

namespace {

using mbgen::test::slurp;

using mbgen::test::model_path;

std::string temp_path(const std::string& suffix) {
  return std::string(MBGEN_BINARY_DIR "/robustness_") +
         ::testing::UnitTest::GetInstance()->current_test_info()->name() + suffix;
}

std::string write(const std::string& path, const std::string& text) {
  std::ofstream(path, std::ios::binary) << text;
  return path;
}


// load and report "ok", "ModelError: ..." or "other: ..."
std::string outcome(const std::string& path) {
  try {
    mbgen::load_model(path);
    return "ok";
  } catch (const mbgen::ModelError& e) {
    return std::string("ModelError: ") + e.what();
  } catch (const std::exception& e) {
    return std::string("other: ") + e.what();
  }
}

void expect_error(const std::string& path, const std::string& phrase) {
  const std::string o = outcome(path);
  EXPECT_EQ(o.rfind("ModelError: " + path, 0), 0u) << o;
  EXPECT_NE(o.find(phrase), std::string::npos) << o;
}

TEST(Robustness, NotARegularFile) {
  expect_error(MBGEN_SOURCE_DIR "/no/such/model.yaml", "no such file");
  expect_error(MBGEN_SOURCE_DIR "/models/README.md.urdf", "no such file");
  const std::string dir = temp_path(".urdf");
  ::mkdir(dir.c_str(), 0755);
  expect_error(dir, "not a regular file");
}

TEST(Robustness, UnreadableFile) {
  const std::string path = write(temp_path(".yaml"), "bodies: [{name: a}]\n");
  ::chmod(path.c_str(), 0);
  if (::access(path.c_str(), R_OK) == 0) {
    ::chmod(path.c_str(), 0644);
    GTEST_SKIP() << "running with privileges that read any file";
  }
  expect_error(path, "cannot open");
  ::chmod(path.c_str(), 0644);
}

TEST(Robustness, FileOverSixteenMebibytes) {
  const std::string filler(17 * 1024 * 1024, ' ');
  expect_error(write(temp_path(".yaml"), "bodies: [{name: a}]\n" + filler), "16 MiB");
  expect_error(write(temp_path(".urdf"), "<robot name='r'><link name='a'/></robot>" + filler), "16 MiB");
}

std::string yaml_chain(int bodies) {
  std::string s = "bodies:\n";
  for (int i = 0; i < bodies; ++i)
    s += "  - {name: b" + std::to_string(i) + ", mass: 1, inertia: {ixx: 1, iyy: 1, izz: 1}}\n";
  s += "joints:\n";
  for (int i = 1; i < bodies; ++i)
    s += "  - {name: j" + std::to_string(i) + ", type: revolute, parent: b" + std::to_string(i - 1) + ", child: b" +
         std::to_string(i) + ", axis: [0, 0, 1]}\n";
  return s;
}

std::string urdf_chain(int links) {
  std::string s = "<robot name='chain'>\n";
  for (int i = 0; i < links; ++i)
    s += "<link name='l" + std::to_string(i) +
         "'><inertial><mass value='1'/><inertia ixx='1' iyy='1' izz='1'/></inertial></link>\n";
  for (int i = 1; i < links; ++i)
    s += "<joint name='j" + std::to_string(i) + "' type='revolute'><parent link='l" + std::to_string(i - 1) +
         "'/><child link='l" + std::to_string(i) + "'/></joint>\n";
  return s + "</robot>\n";
}

TEST(Robustness, BodyCountLimit) {
  // a 10000-body chain is fine (and needs no recursion); one more is refused
  EXPECT_EQ(mbgen::load_model(write(temp_path("_max.yaml"), yaml_chain(10000))).dof(), 9999);
  EXPECT_EQ(mbgen::load_model(write(temp_path("_max.urdf"), urdf_chain(10000))).dof(), 9999);
  expect_error(write(temp_path(".yaml"), yaml_chain(10001)), "more than 10000");
  expect_error(write(temp_path(".urdf"), urdf_chain(10001)), "more than 10000");
}

TEST(Robustness, DeepNesting) {
  const int depth = 100000;
  expect_error(write(temp_path("_seq.yaml"), "bodies: " + std::string(depth, '[') + std::string(depth, ']')), "YAML");
  std::string maps = "bodies: ";
  for (int i = 0; i < depth; ++i) maps += "{a: ";
  expect_error(write(temp_path("_map.yaml"), maps + std::string(depth, '}')), "YAML");
  std::string xml = "<robot name='r'>";
  for (int i = 0; i < depth; ++i) xml += "<a>";
  for (int i = 0; i < depth; ++i) xml += "</a>";
  expect_error(write(temp_path(".urdf"), xml + "</robot>"), "XML");
}

TEST(Robustness, HugeNumberLiterals) {
  const std::string digits(5000, '9');
  expect_error(write(temp_path(".yaml"), "bodies:\n  - {name: a, mass: " + digits + ", radii_of_gyration: [1, 1, 1]}\n"),
               "not a finite number");
  expect_error(write(temp_path(".urdf"), "<robot name='r'><link name='a'><inertial><mass value='" + digits +
                                             "'/><inertia ixx='1' iyy='1' izz='1'/></inertial></link></robot>"),
               "not a finite number");
}

TEST(Robustness, RandomBytes) {
  std::mt19937 rng(20240601);
  const std::string alphabet = "{}[]:,-#&*!|>'\"%@` \n\t<>/=?abcxyz019.e";
  for (int i = 0; i < 400; ++i) {
    std::string text(rng() % 3000, '\0');
    for (char& c : text)
      c = i % 2 ? static_cast<char>(rng() & 0xff) : alphabet[rng() % alphabet.size()];
    for (const char* ext : {".yaml", ".urdf"}) {
      const std::string o = outcome(write(temp_path(ext), text));
      EXPECT_NE(o.rfind("other", 0), 0u) << "case " << i << ext << ": " << o;
    }
  }
}

TEST(Robustness, TruncatedAndMutatedShippedModels) {
  std::mt19937 rng(7);
  for (const char* m : {"chinup14.yaml", "arm3d.urdf", "leg3.yaml"}) {
    const std::string text = slurp(model_path(m));
    const std::string ext = std::string(m).substr(std::string(m).rfind('.'));
    for (std::size_t cut = 0; cut < text.size(); cut += 23) {
      const std::string o = outcome(write(temp_path(ext), text.substr(0, cut)));
      EXPECT_NE(o.rfind("other", 0), 0u) << m << " cut at " << cut << ": " << o;
    }
    for (int i = 0; i < 300; ++i) {
      std::string t = text;
      for (int k = 0; k < 1 + i % 4; ++k) t[rng() % t.size()] = static_cast<char>(rng() & 0xff);
      const std::string o = outcome(write(temp_path(ext), t));
      EXPECT_NE(o.rfind("other", 0), 0u) << m << " mutation " << i << ": " << o;
    }
  }
}

}  // namespace
