// generated/ is reproducible: two fresh generations in separate processes
// (GiNaC's term order changes from run to run; one by mbgen, one by
// mbgen-generator) are byte-identical to each other and to the checked-in
// headers, and nothing stale is left there.
#include "cli_runner.hpp"

#include <gtest/gtest.h>

#include <set>
#include <sstream>

namespace {

namespace fs = std::filesystem;
using mbgen::test::run_mbgen;
using mbgen::test::scratch;
using mbgen::test::slurp;

const fs::path& kSource = mbgen::test::kSourceDir;

struct Shipped {
  std::string id, model, params;
  std::string constraints;  ///< optional fourth field
};

std::vector<Shipped> shipped_models() {
  std::istringstream in(slurp(kSource / "models" / "shipped.txt"));
  std::vector<Shipped> list;
  for (std::string line; std::getline(in, line);) {
    if (line.empty() || line[0] == '#') continue;
    std::istringstream fields(line);
    Shipped s;
    fields >> s.id >> s.model >> s.params >> s.constraints;
    list.push_back(s);
  }
  return list;
}

std::set<fs::path> files_under(const fs::path& root) {
  std::set<fs::path> files;
  for (const auto& e : fs::recursive_directory_iterator(root))
    if (e.is_regular_file()) files.insert(fs::relative(e.path(), root));
  return files;
}

TEST(Regen, FreshGenerationReproducesGeneratedFolder) {
  const std::vector<Shipped> models = shipped_models();
  ASSERT_GE(models.size(), 4u);
  const fs::path run1 = scratch("regen_1"), run2 = scratch("regen_2");
  for (const Shipped& s : models) {
    for (const fs::path& out : {run1, run2}) {
      const std::string constraints =
          s.constraints.empty() ? "" : " --constraints '" + (kSource / s.constraints).string() + "'";
      // the first run with mbgen, the second with mbgen-generator (what `regen` runs)
      const std::string args = "generate '" + (kSource / s.model).string() + "' --out '" + (out / "h").string() +
                               "' --name " + s.id + " --params " + s.params + constraints;
      const auto r = out == run1 ? run_mbgen(out, args) : mbgen::test::run_generator(out, args);
      ASSERT_EQ(r.code, 0) << r.err;
    }
  }
  const std::set<fs::path> fresh = files_under(run1 / "h");
  EXPECT_EQ(fresh, files_under(run2 / "h"));
  for (const fs::path& f : fresh) {
    const std::string a = slurp(run1 / "h" / f);
    EXPECT_EQ(a, slurp(run2 / "h" / f)) << f << " differs between two runs";
    EXPECT_EQ(a, slurp(kSource / "generated" / f)) << "generated/" << f.string()
                                                   << " is stale: cmake --build build --target regen";
  }
  // everything under generated/ is produced by the regeneration (its build
  // rules and list live in cmake/ and models/, so the folder can be deleted)
  EXPECT_EQ(files_under(kSource / "generated"), fresh);
}

// The shipped models keep their body frames; a random 3D tree is derived in frames turned to
// put its joint axes along z (SymModel::with_axes_along_z): that path is reproducible too, in
// separate processes, and says on stderr which frames it took.
TEST(Regen, TurnedFramesAreReproducible) {
  const fs::path run1 = scratch("regen_turned_1"), run2 = scratch("regen_turned_2");
  std::string err;
  for (const fs::path& out : {run1, run2}) {
    const std::string args = "generate '" + (kSource / "tests" / "models" / "random_tree7.urdf").string() + "' --out '" +
                             (out / "h").string() + "' --name tree7";
    const auto r = out == run1 ? run_mbgen(out, args) : mbgen::test::run_generator(out, args);
    ASSERT_EQ(r.code, 0) << r.err;
    err = r.err;
  }
  EXPECT_NE(err.find("body frames turned to put every joint axis along z"), std::string::npos) << err;
  const std::set<fs::path> fresh = files_under(run1 / "h");
  ASSERT_EQ(fresh, files_under(run2 / "h"));
  for (const fs::path& f : fresh) EXPECT_EQ(slurp(run1 / "h" / f), slurp(run2 / "h" / f)) << f << " differs between two runs";
}

TEST(Regen, BannerNamesVersionModelAndHashButNoPathOrDate) {
  const std::string header = slurp(kSource / "generated" / "chinup14.hpp");
  EXPECT_NE(header.find("DO NOT EDIT"), std::string::npos);
  EXPECT_NE(header.find("mbgen " MBGEN_VERSION_STRING), std::string::npos);
  EXPECT_NE(header.find("from chinup14.yaml"), std::string::npos);
  EXPECT_NE(header.find("SHA-256"), std::string::npos);
  EXPECT_NE(header.find("inverse_dynamics:"), std::string::npos);
  EXPECT_EQ(header.find(MBGEN_SOURCE_DIR), std::string::npos) << "absolute path in the banner";
  EXPECT_EQ(header.find("2026"), std::string::npos) << "a date in the banner";
}

TEST(Regen, ConstrainedBannerNamesTheConstraintsFile) {
  const std::string header = slurp(kSource / "generated" / "chain3_constrained.hpp");
  EXPECT_NE(header.find("from chain3_constrained.yaml with constraints chain3_line.constraints.yaml"), std::string::npos)
      << header;
  EXPECT_NE(header.find("SHA-256 of model, constraints, options and templates"), std::string::npos);
  EXPECT_NE(header.find("constraint_jacobian:"), std::string::npos);
  EXPECT_NE(header.find("#include \"chain3_constrained/constraints.hpp\""), std::string::npos);
}

}  // namespace
