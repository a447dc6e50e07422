// Every validation failure of both loaders: the message names the file, the
// line (marked in each fixture with "# <- error" or "<!-- error -->") and the
// element.
#include "model_io.hpp"
#include "paths.hpp"

#include <gtest/gtest.h>

#include <fstream>
#include <string>

namespace {

const std::string kBad = (mbgen::test::kTestModelsDir / "bad").string() + "/";

// 1-based line of the error marker, 0 when the fixture has none
int marked_line(const std::string& path) {
  std::ifstream in(path);
  std::string line;
  for (int n = 1; std::getline(in, line); ++n)
    if (line.find("# <- error") != std::string::npos || line.find("<!-- error -->") != std::string::npos) return n;
  return 0;
}

struct BadCase {
  const char* file;
  const char* element;  ///< expected ModelError::element() ("" = none)
  const char* message;  ///< a phrase the message must contain
};

void PrintTo(const BadCase& c, std::ostream* os) { *os << c.file; }

class BadModel : public ::testing::TestWithParam<BadCase> {};

TEST_P(BadModel, IsRejectedWithFileLineAndElement) {
  const BadCase& c = GetParam();
  const std::string path = kBad + c.file;
  try {
    mbgen::load_model(path);
    FAIL() << "accepted " << path;
  } catch (const mbgen::ModelError& e) {
    const std::string what = e.what();
    EXPECT_EQ(e.file(), path);
    EXPECT_EQ(what.rfind(path, 0), 0u) << what;
    EXPECT_EQ(e.line(), marked_line(path)) << what;
    if (e.line() > 0) {
      EXPECT_NE(what.find(path + ":" + std::to_string(e.line()) + ":"), std::string::npos) << what;
    }
    EXPECT_EQ(e.element(), c.element) << what;
    EXPECT_NE(e.message().find(c.message), std::string::npos) << what;
  }
}

INSTANTIATE_TEST_SUITE_P(
    Yaml, BadModel,
    ::testing::Values(
        BadCase{"empty.yaml", "", "empty"}, BadCase{"comment_only.yaml", "", "empty"},
        BadCase{"syntax.yaml", "", "YAML syntax error"}, BadCase{"not_a_map.yaml", "top level", "map"},
        BadCase{"unknown_top_key.yaml", "top level", "unknown key 'joint'"},
        BadCase{"unknown_body_key.yaml", "body", "unknown key 'masss'"},
        BadCase{"duplicate_key.yaml", "body", "duplicate key 'name'"},
        BadCase{"missing_name.yaml", "body", "missing key 'name'"},
        BadCase{"duplicate_body.yaml", "body 'link'", "duplicate name"},
        BadCase{"duplicate_joint.yaml", "joint 'j1'", "duplicate name"},
        BadCase{"missing_parent.yaml", "joint 'j1'", "parent 'bse' is not a body"},
        BadCase{"two_parents.yaml", "joint 'j2'", "two parents"}, BadCase{"cycle.yaml", "joint 'j1'", "cycle"},
        BadCase{"self_loop.yaml", "joint 'j2'", "cycle"}, BadCase{"no_root.yaml", "", "no root"},
        BadCase{"two_roots.yaml", "body 'stray'", "several roots"},
        BadCase{"negative_mass.yaml", "body 'link'", "negative mass"},
        BadCase{"massless_leaf.yaml", "body 'tip'", "zero mass behind movable joint 'j2'"},
        BadCase{"not_positive_definite.yaml", "body 'link'", "not positive definite"},
        BadCase{"zero_inertia_with_mass.yaml", "body 'link'", "inertia tensor is zero"},
        BadCase{"triangle.yaml", "body 'link'", "triangle inequality"},
        BadCase{"zero_axis.yaml", "joint 'j1'", "zero-length axis"},
        BadCase{"nan.yaml", "body 'link'", "not a finite number"},
        BadCase{"inf.yaml", "body 'link'", "not a finite number"},
        BadCase{"huge.yaml", "joint 'j1'", "at most 1e9"},
        BadCase{"not_a_number.yaml", "body 'link'", "'heavy' is not a finite number"},
        BadCase{"bad_joint_type.yaml", "joint 'j1'", "unknown joint type 'floating'"},
        BadCase{"coordinate_unknown.yaml", "coordinate 'j9'", "no joint"},
        BadCase{"coordinate_missing.yaml", "coordinates", "'j1' is missing"},
        BadCase{"coordinate_fixed.yaml", "coordinate 'j2'", "fixed joint"},
        BadCase{"rpy_and_rpy_deg.yaml", "joint 'j1'", "either 'rpy'"},
        BadCase{"segment_without_subject.yaml", "body 'arm'", "needs a 'subjects' section"},
        BadCase{"segment_bad_landmarks.yaml", "body 'arm'", "from EJC to MET3"},
        BadCase{"segment_not_perpendicular.yaml", "body 'arm'", "perpendicular"},
        BadCase{"at_unknown_landmark.yaml", "joint 'j2'", "'MET3' is not a landmark of segment 'arm'"},
        BadCase{"override_unknown_body.yaml", "subject 's': segments.leg", "no body of that name"},
        BadCase{"several_subjects_no_default.yaml", "subjects", "no 'default_subject'"},
        BadCase{"bad_sex.yaml", "subject 's'", "male"},
        BadCase{"other_subject_invalid.yaml", "subject 't'", "height must be in metres"},
        BadCase{"unknown_default_subject.yaml", "subjects", "unknown subject 'u'"}));

INSTANTIATE_TEST_SUITE_P(
    Urdf, BadModel,
    ::testing::Values(
        BadCase{"empty.urdf", "", "empty"}, BadCase{"syntax.urdf", "", "XML syntax error"},
        BadCase{"not_robot.urdf", "model", "<robot>"}, BadCase{"missing_name.urdf", "link", "missing name"},
        BadCase{"duplicate_link.urdf", "link 'a'", "duplicate name"},
        BadCase{"duplicate_joint.urdf", "joint 'j1'", "duplicate name"},
        BadCase{"missing_child.urdf", "joint 'j1'", "child 'b' is not a link"},
        BadCase{"two_parents.urdf", "joint 'j2'", "two parents"}, BadCase{"cycle.urdf", "joint 'j1'", "cycle"},
        BadCase{"no_root.urdf", "", "no root"}, BadCase{"two_roots.urdf", "link 'stray'", "several roots"},
        BadCase{"negative_mass.urdf", "link 'a'", "negative mass"},
        BadCase{"massless_leaf.urdf", "link 'tip'", "zero mass behind movable joint 'j2'"},
        BadCase{"not_positive_definite.urdf", "link 'a'", "not positive definite"},
        BadCase{"triangle.urdf", "link 'a'", "triangle inequality"},
        BadCase{"zero_axis.urdf", "joint 'j1'", "zero-length axis"},
        BadCase{"floating.urdf", "link 'j1_tx_frame'", "duplicate name"},
        BadCase{"planar.urdf", "joint 'j1'", "axis must be the parent's x, y or z axis"},
        BadCase{"unknown_type.urdf", "joint 'j1'", "unknown joint type 'hinge'"},
        BadCase{"nan.urdf", "joint 'j1'", "'nan' is not a finite number"},
        BadCase{"inf.urdf", "link 'a'", "'inf' is not a finite number"},
        BadCase{"huge.urdf", "link 'a'", "at most 1e9"},
        BadCase{"short_vector.urdf", "joint 'j1'", "needs 3 numbers"},
        BadCase{"missing_mass.urdf", "link 'a'", "without <mass>"},
        BadCase{"mimic_cycle.urdf", "joint 'j2'", "a cycle of mimic joints: 'j2' -> 'j3' -> 'j2'"},
        BadCase{"mimic_unknown.urdf", "joint 'j2'", "<mimic joint=\"j9\">: no joint of that name"},
        BadCase{"mimic_of_fixed.urdf", "joint 'j3'", "a fixed joint has no position to follow"},
        BadCase{"mimic_self.urdf", "joint 'j2'", "names the joint itself"},
        BadCase{"mimic_nan.urdf", "joint 'j2'", "'nan' is not a finite number"}));

}  // namespace
