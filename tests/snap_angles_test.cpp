// --snap-angles: vendor rpy angles such as 1.5708 are set to the right angle they
// stand for, which gives back the zeros of the rotations. Checked against the same
// file written with exact right angles: the snapped headers equal its headers.
#include "cli_runner.hpp"
#include "model_io.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

namespace {

// a 3-dof arm whose joint origins turn by right angles, written with `quarter` for pi/2
std::string arm(const std::string& quarter, const std::string& half) {
  std::string s = R"(<robot name="snap"><link name="base"/>)";
  const char* links[] = {"l1", "l2", "l3"};
  const std::string rpy[] = {"0 " + quarter + " 0", quarter + " 0 " + half, "-" + quarter + " 0 0"};
  std::string parent = "base";
  for (int i = 0; i < 3; ++i) {
    s += std::string("<link name=\"") + links[i] +
         "\"><inertial><origin xyz=\"0.1 0.02 0.03\"/><mass value=\"1\"/>"
         "<inertia ixx=\"0.01\" iyy=\"0.02\" izz=\"0.025\" ixy=\"0\" ixz=\"0\" iyz=\"0\"/></inertial></link>";
    s += "<joint name=\"j" + std::to_string(i) + "\" type=\"revolute\"><parent link=\"" + parent + "\"/><child link=\"" +
         links[i] + "\"/><origin xyz=\"0.3 0 0.1\" rpy=\"" + rpy[i] +
         "\"/><axis xyz=\"0 0 1\"/><limit lower=\"-3\" upper=\"3\" effort=\"1\" velocity=\"1\"/></joint>";
    parent = links[i];
  }
  return s + "</robot>";
}

TEST(SnapAngles, SetsNearRightAnglesExactlyAndSaysHowMany) {
  mbgen::LoadOptions options;
  options.snap_angles = 1e-4;
  std::vector<std::string> notes;
  options.note = [&](const std::string& n) { notes.push_back(n); };
  const mbgen::Model m = mbgen::load_urdf_model_text(arm("1.5708", "3.14159"), "vendor.urdf", options);
  EXPECT_EQ(m.joints[0].origin_rpy[1], M_PI / 2);
  EXPECT_EQ(m.joints[1].origin_rpy[0], M_PI / 2);
  EXPECT_EQ(m.joints[1].origin_rpy[2], M_PI);
  EXPECT_EQ(m.joints[2].origin_rpy[0], -M_PI / 2);
  ASSERT_EQ(notes.size(), 1u);
  EXPECT_NE(notes[0].find("4 joint-origin angles snapped"), std::string::npos) << notes[0];
  // off by default, and a tolerance too small leaves them
  EXPECT_EQ(mbgen::load_urdf_model_text(arm("1.5708", "3.14159"), "vendor.urdf").joints[0].origin_rpy[1], 1.5708);
  options.snap_angles = 1e-6;
  EXPECT_EQ(mbgen::load_urdf_model_text(arm("1.5708", "3.14159"), "vendor.urdf", options).joints[0].origin_rpy[1], 1.5708);
}

// the headers' text after their banners (which name the file and the options)
std::string functions(const std::filesystem::path& header) {
  const std::string text = mbgen::test::slurp(header);
  return text.substr(text.find("#pragma once"));
}

TEST(SnapAngles, SnappedHeadersEqualThoseOfExactRightAngles) {
  const auto dir = mbgen::test::scratch("snap_angles_headers");
  const auto write = [&](const std::string& name, const std::string& text) {
    std::ofstream(dir / name) << text;
    return (dir / name).string();
  };
  const std::string vendor = write("vendor.urdf", arm("1.5708", "3.14159"));
  const std::string exact = write("exact.urdf", arm("1.5707963267948966", "3.141592653589793"));
  const auto generate = [&](const std::string& file, const std::string& out, const std::string& extra) {
    const mbgen::test::Outcome r = mbgen::test::run_generator(
        dir, "generate '" + file + "' --name snap --out '" + (dir / out).string() + "' " + extra);
    EXPECT_EQ(r.code, 0) << r.err;
    return r;
  };
  const mbgen::test::Outcome snapped = generate(vendor, "snapped", "--snap-angles 1e-4");
  EXPECT_NE(snapped.err.find("mbgen: note:"), std::string::npos) << snapped.err;
  generate(vendor, "raw", "");
  generate(exact, "exact", "");
  for (const char* f : {"mass_matrix.hpp", "inverse_dynamics.hpp", "forward_dynamics.hpp"}) {
    EXPECT_EQ(functions(dir / "snapped" / "snap" / f), functions(dir / "exact" / "snap" / f)) << f;
    EXPECT_NE(functions(dir / "raw" / "snap" / f), functions(dir / "exact" / "snap" / f)) << f;
  }
}

}  // namespace
