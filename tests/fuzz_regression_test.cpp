// Replays the fuzzers' findings (tests/fuzz/regressions/<harness>-*) and the
// loaders' seed corpus (tests/fuzz/corpus/) through the code the harnesses
// drive: every input must end in a Model or a ModelError, and a model small
// enough for fuzz_generate must emit its headers.
#include "generate.hpp"
#include "model_io.hpp"
#include "paths.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

namespace {

using mbgen::test::slurp;

namespace fs = std::filesystem;
const fs::path kFuzz = fs::path(MBGEN_SOURCE_DIR) / "tests" / "fuzz";


std::vector<fs::path> files_in(const fs::path& dir, const std::string& prefix = "") {
  std::vector<fs::path> out;
  if (!fs::is_directory(dir)) return out;
  for (const fs::directory_entry& e : fs::directory_iterator(dir))
    if (e.is_regular_file() && e.path().filename().string().rfind(prefix, 0) == 0 && e.path().extension() != ".md")
      out.push_back(e.path());
  std::sort(out.begin(), out.end());
  return out;
}

// "ok", "ModelError" or "other: ..." for the bytes loaded as `extension`
std::string load_outcome(const std::string& text, const std::string& extension, mbgen::Model* model = nullptr) {
  try {
    const std::string path = "fuzz_input" + extension;
    mbgen::Model m = extension == ".yaml" ? mbgen::load_yaml_model_text(text, path) : mbgen::load_urdf_model_text(text, path);
    if (model) *model = std::move(m);
    return "ok";
  } catch (const mbgen::ModelError&) {
    return "ModelError";
  } catch (const std::exception& e) {
    return std::string("other: ") + e.what();
  }
}

// the fuzz_generate harness: first byte picks the format and parameter mode
void replay_generate(const std::string& bytes, const std::string& name) {
  if (bytes.empty() || bytes.size() > 4096) return;
  const auto tag = static_cast<unsigned char>(bytes[0]);
  const std::string extension = tag % 2 == 0 ? ".yaml" : ".urdf";
  mbgen::Model model;
  const std::string o = load_outcome(bytes.substr(1), extension, &model);
  ASSERT_NE(o.rfind("other", 0), 0u) << name << ": " << o;
  if (o != "ok" || model.dof() > 3 || model.bodies.size() > 4) return;
  mbgen::GenerateOptions g;
  g.name = "fuzz";
  g.mode = tag & 2 ? mbgen::ParamMode::kSymbolic : mbgen::ParamMode::kNumeric;
  g.template_dir = fs::path(MBGEN_SOURCE_DIR) / "templates";
  g.model_file_name = "fuzz_input" + extension;
  g.model_text = bytes;
  try {
    EXPECT_FALSE(mbgen::generate_headers(model, g).empty()) << name;
  } catch (const mbgen::ModelError&) {
  }
}

TEST(FuzzRegression, LoaderFindingsEndInModelOrModelError) {
  for (const auto& [prefix, extension] : {std::pair{"fuzz_yaml-", ".yaml"}, std::pair{"fuzz_urdf-", ".urdf"}})
    for (const fs::path& p : files_in(kFuzz / "regressions", prefix)) {
      const std::string o = load_outcome(slurp(p), extension);
      EXPECT_NE(o.rfind("other", 0), 0u) << p << ": " << o;
    }
}

TEST(FuzzRegression, GenerateFindingsEmitOrRefuseCleanly) {
  for (const fs::path& p : files_in(kFuzz / "regressions", "fuzz_generate-")) replay_generate(slurp(p), p.string());
}

TEST(FuzzRegression, SeedCorpusLoads) {
  // the shipped models load; the bad fixtures fail with a ModelError
  int loaded = 0;
  for (const auto& [dir, extension] : {std::pair{"fuzz_yaml", ".yaml"}, std::pair{"fuzz_urdf", ".urdf"}})
    for (const fs::path& p : files_in(kFuzz / "corpus" / dir)) {
      const std::string o = load_outcome(slurp(p), extension);
      EXPECT_NE(o.rfind("other", 0), 0u) << p << ": " << o;
      loaded += o == "ok";
    }
  EXPECT_GE(loaded, 3);
}

}  // namespace
