// Inertia as vendor URDFs write it (issue 18): bodies that cannot move are not checked,
// point masses on fixed children are accepted, every impossible tensor on a moving body
// is listed in one error, and --inertia lenient accepts them with a warning each as long
// as M(q) stays positive definite.
#include "cli_runner.hpp"
#include "model_io.hpp"

#include <mbgen/rnea.hpp>

#include <Eigen/Cholesky>
#include <gtest/gtest.h>

#include <string>
#include <vector>

namespace {

using mbgen::test::kTestModelsDir;

std::string vendor_file() { return (kTestModelsDir / "vendor_inertia.urdf").string(); }

// how often `needle` occurs in `text`
int count(const std::string& text, const std::string& needle) {
  int n = 0;
  for (std::size_t at = text.find(needle); at != std::string::npos; at = text.find(needle, at + 1)) ++n;
  return n;
}

TEST(InertiaPolicy, StrictListsEveryImpossibleTensorOnMovingBodiesOnly) {
  try {
    mbgen::load_model(vendor_file());
    FAIL() << "vendor_inertia.urdf loaded under the strict policy";
  } catch (const mbgen::ModelError& e) {
    const std::string what = e.what();
    EXPECT_EQ(e.element(), "link 'link2'") << what;  // the first, in model order
    EXPECT_NE(what.find("2 bodies in all"), std::string::npos) << what;
    EXPECT_NE(what.find("link 'link2': principal moments"), std::string::npos) << what;
    EXPECT_NE(what.find("link 'link3': inertia tensor is not positive definite"), std::string::npos) << what;
    EXPECT_EQ(what.find("antenna"), std::string::npos) << what;  // welded to the root: not checked
    EXPECT_EQ(what.find("'tip'"), std::string::npos) << what;    // point mass on a fixed child
    EXPECT_NE(what.find("--inertia lenient"), std::string::npos) << what;
  }
}

TEST(InertiaPolicy, LenientWarnsOncePerBodyAndKeepsMassMatrixDefinite) {
  mbgen::LoadOptions options;
  options.validation.inertia = mbgen::InertiaPolicy::kLenient;
  std::vector<std::string> warnings;
  options.validation.warning = [&](const std::string& w) { warnings.push_back(w); };
  const mbgen::Model model = mbgen::load_model(vendor_file(), options);
  ASSERT_EQ(warnings.size(), 2u);
  EXPECT_NE(warnings[0].find("link 'link2'"), std::string::npos) << warnings[0];
  EXPECT_NE(warnings[1].find("link 'link3'"), std::string::npos) << warnings[1];
  EXPECT_NE(warnings[0].find("vendor_inertia.urdf:"), std::string::npos) << warnings[0];
  // the hinges are parallel, so only the moments about z enter M: positive definite
  const Eigen::VectorXd q = Eigen::VectorXd::LinSpaced(model.dof(), -1.0, 2.0);
  EXPECT_EQ(Eigen::LLT<Eigen::MatrixXd>(mbgen::mass_matrix(model, q)).info(), Eigen::Success);
}

TEST(InertiaPolicy, LenientRefusesTensorsThatMakeTheMassMatrixIndefinite) {
  mbgen::LoadOptions options;
  options.validation.inertia = mbgen::InertiaPolicy::kLenient;
  try {
    mbgen::load_model((kTestModelsDir / "indefinite_inertia.urdf").string(), options);
    FAIL() << "a hinge with a negative moment about its axis was accepted";
  } catch (const mbgen::ModelError& e) {
    EXPECT_NE(std::string(e.what()).find("mass matrix is not positive definite"), std::string::npos) << e.what();
  }
}

TEST(InertiaPolicy, CommandLine) {
  const auto dir = mbgen::test::scratch("inertia_policy_cli");
  const mbgen::test::Outcome strict = mbgen::test::run_generator(dir, "validate '" + vendor_file() + "'");
  EXPECT_EQ(strict.code, 2) << strict.err;
  EXPECT_EQ(count(strict.err, "mbgen: error:"), 1) << strict.err;
  EXPECT_NE(strict.err.find("link 'link3'"), std::string::npos) << strict.err;

  const mbgen::test::Outcome lenient =
      mbgen::test::run_generator(dir, "validate '" + vendor_file() + "' --inertia lenient");
  EXPECT_EQ(lenient.code, 0) << lenient.err;
  EXPECT_EQ(count(lenient.err, "mbgen: warning:"), 2) << lenient.err;
  EXPECT_NE(lenient.out.find("valid"), std::string::npos) << lenient.out;

  const mbgen::test::Outcome generated = mbgen::test::run_generator(
      dir, "generate '" + vendor_file() + "' --inertia lenient --out '" + (dir / "out").string() + "'");
  ASSERT_EQ(generated.code, 0) << generated.err;
  EXPECT_EQ(count(generated.err, "mbgen: warning:"), 2) << generated.err;
  EXPECT_NE(mbgen::test::slurp(dir / "out" / "vendor_inertia.hpp").find("inertia lenient"), std::string::npos);

  const mbgen::test::Outcome bad = mbgen::test::run_generator(dir, "validate '" + vendor_file() + "' --inertia loose");
  EXPECT_EQ(bad.code, 2);
  EXPECT_NE(bad.err.find("--inertia"), std::string::npos) << bad.err;
}

}  // namespace
