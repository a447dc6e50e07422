// CSV reading (shape and number checks with located errors) and atomic writing.
#include "csv.hpp"
#include "cli_runner.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <limits>

namespace {

namespace fs = std::filesystem;
using mbgen::test::scratch;

fs::path write_text(const fs::path& path, const std::string& text) {
  std::ofstream(path, std::ios::binary) << text;
  return path;
}

// the DataError message of reading `text` as a file, or "" if it reads and parses
std::string read_error(const std::string& text, const std::string& column) {
  const fs::path p = write_text(scratch("err") / "bad.csv", text);
  try {
    const mbgen::CsvTable t = mbgen::CsvTable::read(p);
    t.numbers(column);
  } catch (const mbgen::DataError& e) {
    return e.what();
  }
  return "";
}

TEST(CsvRead, NumbersTextAndQuotedFields) {
  const fs::path p = write_text(scratch("ok") / "t.csv",
                                "a,b,note\r\n1,-2.5e-3,\"x, \"\"y\"\"\"\n3,4,plain\n");
  const mbgen::CsvTable t = mbgen::CsvTable::read(p);
  ASSERT_EQ(t.rows(), 2u);
  EXPECT_EQ(t.header(), (std::vector<std::string>{"a", "b", "note"}));
  EXPECT_EQ(t.numbers("a"), (std::vector<double>{1.0, 3.0}));
  EXPECT_EQ(t.numbers("b")[0], -2.5e-3);
  EXPECT_EQ(t.text("note")[0], "x, \"y\"");
  EXPECT_TRUE(t.has_column("note"));
  EXPECT_FALSE(t.has_column("missing"));
}

TEST(CsvRead, MalformedNumberNamesFileLineAndColumn) {
  const std::string msg = read_error("a,b\n1,2\n3,4x\n", "b");
  EXPECT_NE(msg.find("bad.csv:3:"), std::string::npos) << msg;
  EXPECT_NE(msg.find("column 2 'b'"), std::string::npos) << msg;
  EXPECT_NE(msg.find("'4x'"), std::string::npos) << msg;
}

TEST(CsvRead, RejectsNanInfAndEmptyCells) {
  for (const char* bad : {"nan", "NaN", "inf", "-inf", "", "1e999", " 1", "+1"}) {
    const std::string msg = read_error(std::string("a,b\n0,0\n") + bad + ",1\n", "a");
    EXPECT_NE(msg.find("bad.csv:3: column 1 'a'"), std::string::npos) << "cell '" << bad << "': " << msg;
  }
}

TEST(CsvRead, RaggedRowNamesLine) {
  const std::string msg = read_error("a,b\n1,2\n3\n", "a");
  EXPECT_NE(msg.find("bad.csv:3: ragged row: 1 fields, the header has 2"), std::string::npos) << msg;
}

TEST(CsvRead, MissingFileAndColumn) {
  EXPECT_THROW(mbgen::CsvTable::read(scratch("none") / "absent.csv"), mbgen::DataError);
  const std::string msg = read_error("a,b\n1,2\n", "c");
  EXPECT_NE(msg.find("bad.csv:1: no column 'c'"), std::string::npos) << msg;
}

TEST(CsvRead, UnterminatedQuoteAndRepeatedHeader) {
  EXPECT_NE(read_error("a,b\n1,\"2\n", "a").find("bad.csv:2: unterminated"), std::string::npos);
  EXPECT_NE(read_error("a,a\n1,2\n", "a").find("repeats"), std::string::npos);
}

TEST(CsvWrite, RoundTripsDoublesExactlyAndQuotesText) {
  const fs::path dir = scratch("write");
  const std::vector<double> x = {0.1, 1.0 / 3.0, -1e-300, 6.02214076e23, M_PI,
                                 std::numeric_limits<double>::denorm_min(), -0.0};
  const std::vector<std::string> s = {"plain", "a,b", "say \"hi\"", "", "x", "y", "z"};
  mbgen::write_csv(dir / "out.csv", {{"x", x}, {"label", s}});

  const mbgen::CsvTable t = mbgen::CsvTable::read(dir / "out.csv");
  const std::vector<double> back = t.numbers("x");
  ASSERT_EQ(back.size(), x.size());
  for (std::size_t i = 0; i < x.size(); ++i) EXPECT_EQ(back[i], x[i]) << i;
  EXPECT_TRUE(std::signbit(back.back()));
  EXPECT_EQ(t.text("label"), s);
  // only the final file remains: the temporary was renamed
  EXPECT_EQ(std::distance(fs::directory_iterator(dir), fs::directory_iterator{}), 1);
}

TEST(CsvWrite, RaggedColumnsWriteNothing) {
  const fs::path dir = scratch("ragged");
  EXPECT_THROW(mbgen::write_csv(dir / "out.csv", {{"a", std::vector<double>{1, 2}},
                                                  {"b", std::vector<double>{1}}}),
               std::invalid_argument);
  EXPECT_TRUE(fs::is_empty(dir));
}

TEST(CsvWrite, ReplacesExistingFile) {
  const fs::path p = write_text(scratch("replace") / "out.csv", "old\n");
  mbgen::write_csv(p, {{"a", std::vector<double>{2.5}}});
  EXPECT_EQ(mbgen::CsvTable::read(p).numbers("a"), std::vector<double>{2.5});
}

}  // namespace
