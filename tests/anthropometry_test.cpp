// The embedded de Leva table against data/anthropometry/deleva1996.csv, and
// the chin-up model's scaling checked against the table by independent sums.
#include "anthropometry.hpp"
#include "model_io.hpp"
#include "paths.hpp"
#include "segment_scaling.hpp"
#include "tolerances.hpp"

#include <mbgen/rnea.hpp>

#include <gtest/gtest.h>

#include <fstream>
#include <map>
#include <sstream>

namespace {

using mbgen::Model;
using mbgen::Sex;
using mbgen::tol::kRoundoff;

const std::string kChinup = mbgen::test::model_path("chinup14.yaml");

std::vector<std::string> split_fields(const std::string& line, std::size_t n) {
  std::vector<std::string> f;
  std::stringstream in(line);
  std::string cell;
  while (f.size() < n && std::getline(in, cell, ',')) f.push_back(cell);
  return f;
}

TEST(Anthropometry, EmbeddedTableMatchesCsvRowByRow) {
  std::ifstream in(MBGEN_SOURCE_DIR "/data/anthropometry/deleva1996.csv");
  ASSERT_TRUE(in.good());
  std::string line;
  std::getline(in, line);
  EXPECT_EQ(line.rfind("segment,table4_part,origin_landmark,other_landmark,sex,length_mm,mass_pct_body,", 0), 0u);
  const std::vector<mbgen::DeLevaRow>& table = mbgen::deleva1996_table();
  std::size_t row = 0;
  for (; std::getline(in, line); ++row) {
    ASSERT_LT(row, table.size());
    const std::vector<std::string> f = split_fields(line, 11);
    ASSERT_EQ(f.size(), 11u) << line;
    const mbgen::DeLevaRow& r = table[row];
    SCOPED_TRACE(line);
    EXPECT_EQ(f[0], r.segment);
    EXPECT_EQ(f[1] == "main", r.main);
    EXPECT_EQ(f[2], r.origin);
    EXPECT_EQ(f[3], r.other);
    EXPECT_EQ(f[4] == "M", r.sex == Sex::kMale);
    // the same decimal text through strtod on both sides: exact equality
    EXPECT_EQ(std::stod(f[5]), r.length_mm);
    EXPECT_EQ(std::stod(f[6]), r.mass_pct);
    EXPECT_EQ(std::stod(f[7]), r.cm_pct);
    EXPECT_EQ(std::stod(f[8]), r.r_sagittal_pct);
    EXPECT_EQ(std::stod(f[9]), r.r_transverse_pct);
    EXPECT_EQ(std::stod(f[10]), r.r_longitudinal_pct);
  }
  EXPECT_EQ(row, table.size());
  EXPECT_EQ(table.size(), 42u);
}

struct SubjectCase {
  const char* name;
  double height, mass;
};

void PrintTo(const SubjectCase& c, std::ostream* os) { *os << "subject " << c.name; }

class Chinup : public ::testing::TestWithParam<SubjectCase> {
 protected:
  Model load() const {
    mbgen::LoadOptions o;
    o.subject = GetParam().name;
    return mbgen::load_model(kChinup, o);
  }
  static double scale() { return GetParam().height / 1.741; }  // male sample stature
  static const mbgen::Body& body(const Model& m, const std::string& name) {
    for (const mbgen::Body& b : m.bodies)
      if (b.name == name) return b;
    throw std::runtime_error("no body " + name);
  }
  static const mbgen::Joint& joint(const Model& m, const std::string& name) {
    for (const mbgen::Joint& j : m.joints)
      if (j.name == name) return j;
    throw std::runtime_error("no joint " + name);
  }
};

TEST_P(Chinup, CoordinatesAndTotalMass) {
  const Model m = load();
  EXPECT_EQ(m.coordinate_names(),
            (std::vector<std::string>{"bar_x", "bar_z", "hand", "wrist", "elbow", "neck", "shoulder", "waist", "hip_l",
                                      "knee_l", "ankle_l", "hip_r", "knee_r", "ankle_r"}));
  EXPECT_NEAR(m.total_mass(), GetParam().mass, kRoundoff * GetParam().mass);
  EXPECT_EQ(m.gravity, Eigen::Vector3d(0.0, 0.0, -9.81));
}

// segment length = table length x height / 1741 mm, seen in the joint origins
TEST_P(Chinup, LengthsAndMassesScaleFromTheTable) {
  const Model m = load();
  const double s = scale(), bm = GetParam().mass;
  EXPECT_NEAR(joint(m, "wrist").origin_xyz.z(), -86.2e-3 * s, kRoundoff);
  EXPECT_NEAR(joint(m, "elbow").origin_xyz.z(), -268.9e-3 * s, kRoundoff);
  EXPECT_NEAR(joint(m, "shoulder").origin_xyz.z(), -281.7e-3 * s, kRoundoff);
  EXPECT_NEAR(joint(m, "waist").origin_xyz.z(), -(170.7 + 215.5) * 1e-3 * s, kRoundoff);
  EXPECT_NEAR(joint(m, "hip_r").origin_xyz.z(), -145.7e-3 * s, kRoundoff);
  EXPECT_NEAR(joint(m, "knee_l").origin_xyz.z(), -422.2e-3 * s, kRoundoff);
  EXPECT_NEAR(joint(m, "ankle_r").origin_xyz.z(), -434.0e-3 * s, kRoundoff);
  EXPECT_NEAR(body(m, "thigh_l").mass, 0.1416 * bm, kRoundoff);
  EXPECT_NEAR(body(m, "head").mass, 0.0694 * bm, kRoundoff);
  // head: alternative row VERT-CERV, frame at CERV, CoM 50.02 % from VERT
  EXPECT_NEAR(body(m, "head").com.z(), (1.0 - 0.5002) * 242.9e-3 * s, kRoundoff);
  // foot: heel at the ankle, CoM 44.15 % of the length forward
  EXPECT_NEAR(body(m, "foot_r").com.x(), 0.4415 * 258.1e-3 * s, kRoundoff);
}

// both hands as one body: twice one hand's mass and inertia about the same CoM
TEST_P(Chinup, MirroredPairDoublesMassAndInertia) {
  const Model m = load();
  const double l = 86.2e-3 * scale(), m1 = 0.0061 * GetParam().mass;
  const mbgen::Body& hands = body(m, "hands");
  EXPECT_NEAR(hands.mass, 2.0 * m1, kRoundoff);
  EXPECT_NEAR(hands.com.z(), -(1.0 - 0.79) * l, kRoundoff);  // frame at MET3, CoM 79 % from WJC
  // long axis z, medio-lateral y, antero-posterior x
  EXPECT_NEAR(hands.inertia(2, 2), 2.0 * m1 * std::pow(0.401 * l, 2), kRoundoff);
  EXPECT_NEAR(hands.inertia(1, 1), 2.0 * m1 * std::pow(0.513 * l, 2), kRoundoff);
  EXPECT_NEAR(hands.inertia(0, 0), 2.0 * m1 * std::pow(0.628 * l, 2), kRoundoff);
}

// upper + middle trunk as one body, against the parallel-axis sum of the two rows
TEST_P(Chinup, CombinedTrunkByParallelAxes) {
  const Model m = load();
  const double s = scale(), bm = GetParam().mass;
  const double l1 = 170.7e-3 * s, l2 = 215.5e-3 * s, m1 = 0.1596 * bm, m2 = 0.1633 * bm;
  const double c1 = 0.2999 * l1, c2 = l1 + 0.4502 * l2;  // distances below SUPR
  const double c = (m1 * c1 + m2 * c2) / (m1 + m2);
  const auto about = [&](double r1, double r2) {
    return m1 * std::pow(r1 * l1, 2) + m1 * std::pow(c1 - c, 2) + m2 * std::pow(r2 * l2, 2) + m2 * std::pow(c2 - c, 2);
  };
  const mbgen::Body& trunk = body(m, "upper_trunk");
  EXPECT_NEAR(trunk.mass, m1 + m2, kRoundoff);
  EXPECT_NEAR(trunk.com.z(), -c, kRoundoff);
  EXPECT_NEAR(trunk.inertia(0, 0), about(0.716, 0.482), kRoundoff);  // sagittal: antero-posterior x
  EXPECT_NEAR(trunk.inertia(1, 1), about(0.454, 0.383), kRoundoff);  // transverse: medio-lateral y
  EXPECT_NEAR(trunk.inertia(2, 2), m1 * std::pow(0.659 * l1, 2) + m2 * std::pow(0.468 * l2, 2), kRoundoff);
  EXPECT_NEAR((trunk.inertia - trunk.inertia.diagonal().asDiagonal().toDenseMatrix()).norm(), 0.0, kRoundoff);
}

// CoM at q = 0 from kinematics vs sum m (origins along the path + com) / sum m;
// at q = 0 every rotation is the identity, so the origins simply add up
TEST_P(Chinup, WholeBodyComAtZeroByHand) {
  const Model m = load();
  Eigen::Vector3d weighted = Eigen::Vector3d::Zero();
  for (const mbgen::Body& b : m.bodies) {
    Eigen::Vector3d p = b.com;
    for (int j = b.parent_joint; j >= 0;) {
      const mbgen::Joint& joint = m.joints[static_cast<std::size_t>(j)];
      EXPECT_EQ(joint.origin_rpy, Eigen::Vector3d::Zero());
      p += joint.origin_xyz;
      j = m.bodies[static_cast<std::size_t>(joint.parent)].parent_joint;
    }
    weighted += b.mass * p;
  }
  const Eigen::Vector3d com = mbgen::whole_body_com(m, mbgen::body_poses(m, Eigen::VectorXd::Zero(m.dof())));
  EXPECT_LE((com - weighted / m.total_mass()).norm(), kRoundoff);
  EXPECT_LT(com.z(), -0.5);  // hanging below the bar
}

// the reconstructed final pose of studies.chinup puts the shoulders near bar height
TEST_P(Chinup, FinalPoseShouldersAtBarHeight) {
  const Model m = load();
  Eigen::VectorXd q = Eigen::VectorXd::Zero(m.dof());
  const double deg = M_PI / 180.0;
  q << 0, 0, 60 * deg, 0, 170 * deg, 155 * deg, 155 * deg, 0, 20 * deg, 0, 60 * deg, 20 * deg, 0, 60 * deg;
  const std::vector<Eigen::Isometry3d> poses = mbgen::body_poses(m, q);
  const std::size_t trunk = static_cast<std::size_t>(joint(m, "shoulder").child);
  const Eigen::Vector3d shoulder = poses[trunk].translation();
  EXPECT_LT(std::abs(shoulder.z()), 0.05);
  EXPECT_LT(std::abs(shoulder.x()), 0.15);
  // trunk at 385 deg = 25 deg from vertical: about +y, its downward axis tilts towards -x
  const Eigen::Vector3d down = poses[trunk].linear() * Eigen::Vector3d(0, 0, -1);
  EXPECT_NEAR(std::atan2(-down.x(), -down.z()), 25.0 * deg, kRoundoff);
}

INSTANTIATE_TEST_SUITE_P(Subjects, Chinup,
                         ::testing::Values(SubjectCase{"A", 1.83, 69.0}, SubjectCase{"B", 1.76, 67.0},
                                           SubjectCase{"C", 1.64, 60.0}),
                         [](const auto& info) { return std::string(info.param.name); });

TEST(ChinupSubjects, DefaultIsCAndUnknownIsAnError) {
  EXPECT_NEAR(mbgen::load_model(kChinup).total_mass(), 60.0, kRoundoff);
  mbgen::LoadOptions o;
  o.subject = "D";
  try {
    mbgen::load_model(kChinup, o);
    FAIL();
  } catch (const mbgen::ModelError& e) {
    EXPECT_NE(std::string(e.what()).find("unknown subject 'D'"), std::string::npos) << e.what();
    EXPECT_EQ(e.file(), kChinup);
  }
}

TEST(SegmentScaling, FemaleRowsAndMeasuredLength) {
  mbgen::Subject f{"f", 1.735, 61.9, Sex::kFemale, {}};
  mbgen::SegmentSpec spec;
  spec.parts = {"shank"};
  spec.from = "KJC";
  spec.to = "AJC";
  spec.axis = -Eigen::Vector3d::UnitZ();
  spec.medio_lateral = Eigen::Vector3d::UnitY();
  // the sample's own stature: table values unchanged
  const mbgen::ScaledSegment s = mbgen::scale_segment(spec, f, std::nullopt);
  EXPECT_NEAR(s.length, 0.4386, kRoundoff);
  EXPECT_NEAR(s.mass, 0.0481 * 61.9, kRoundoff);
  EXPECT_NEAR(s.com.z(), -0.4352 * 0.4386, kRoundoff);
  const mbgen::ScaledSegment measured = mbgen::scale_segment(spec, f, mbgen::SegmentOverride{0.5, std::nullopt});
  EXPECT_NEAR(measured.landmarks.at("AJC").z(), -0.5, kRoundoff);
  EXPECT_NEAR(measured.com.z(), -0.4352 * 0.5, kRoundoff);
  spec.to = "HEEL";
  EXPECT_THROW(mbgen::scale_segment(spec, f, std::nullopt), mbgen::SegmentError);
}

}  // namespace
