#include "csv.hpp"

#include "atomic_file.hpp"
#include "number.hpp"

#include <fmt/format.h>

#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <charconv>
#include <cmath>
#include <cstring>
#include <fstream>

namespace mbgen {
namespace {

// split one record into fields; `line` is the record's first line (for errors).
// A quoted field may span lines, so the record is read from the stream here.
std::vector<std::string> split_record(std::istream& in, std::string record, std::size_t& line,
                                      const std::filesystem::path& path) {
  std::vector<std::string> fields(1);
  bool quoted = false;
  const std::size_t first_line = line;
  for (std::size_t i = 0;; ++i) {
    if (i == record.size()) {
      if (!quoted) break;
      std::string next;
      if (!std::getline(in, next)) {
        throw DataError(fmt::format("{}:{}: unterminated quoted field", path.string(), first_line));
      }
      ++line;
      if (!next.empty() && next.back() == '\r') next.pop_back();
      record += '\n';
      record += next;
    }
    const char c = record[i];
    if (quoted) {
      if (c == '"' && i + 1 < record.size() && record[i + 1] == '"') {
        fields.back() += '"';
        ++i;
      } else if (c == '"') {
        quoted = false;
      } else {
        fields.back() += c;
      }
    } else if (c == '"' && fields.back().empty()) {
      quoted = true;
    } else if (c == ',') {
      fields.emplace_back();
    } else {
      fields.back() += c;
    }
  }
  return fields;
}

// the text as written: quoted if it holds a separator, quote or line break.
std::string quote_if_needed(const std::string& s) {
  if (s.find_first_of(",\"\n\r") == std::string::npos) return s;
  std::string out = "\"";
  for (const char c : s) {
    if (c == '"') out += '"';
    out += c;
  }
  return out + '"';
}

}  // namespace

CsvTable CsvTable::read(const std::filesystem::path& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) {
    throw DataError(fmt::format("{}: cannot open: {}", path.string(), std::strerror(errno)));
  }
  CsvTable t;
  t.path_ = path;
  std::string record;
  std::size_t line = 0;
  while (std::getline(in, record)) {
    ++line;
    if (!record.empty() && record.back() == '\r') record.pop_back();
    const std::size_t first_line = line;
    if (record.empty()) {
      // a blank last line is tolerated; a blank line inside the table is not
      if (in.peek() == std::char_traits<char>::eof()) break;
      throw DataError(fmt::format("{}:{}: blank line inside the table", path.string(), line));
    }
    std::vector<std::string> fields = split_record(in, record, line, path);
    if (t.header_.empty()) {
      for (std::size_t j = 0; j < fields.size(); ++j) {
        if (fields[j].empty()) {
          throw DataError(fmt::format("{}:{}: column {} has an empty name", path.string(), line, j + 1));
        }
        if (std::count(fields.begin(), fields.end(), fields[j]) > 1) {
          throw DataError(fmt::format("{}:{}: column name '{}' repeats", path.string(), line, fields[j]));
        }
      }
      t.header_ = std::move(fields);
      continue;
    }
    if (fields.size() != t.header_.size()) {
      throw DataError(fmt::format("{}:{}: ragged row: {} fields, the header has {}", path.string(),
                                  first_line, fields.size(), t.header_.size()));
    }
    t.cells_.push_back(std::move(fields));
    t.line_.push_back(first_line);
  }
  if (t.header_.empty()) throw DataError(fmt::format("{}: empty file (no header)", path.string()));
  return t;
}

bool CsvTable::has_column(const std::string& name) const {
  return std::find(header_.begin(), header_.end(), name) != header_.end();
}

std::size_t CsvTable::index_of(const std::string& name) const {
  const auto it = std::find(header_.begin(), header_.end(), name);
  if (it == header_.end()) {
    throw DataError(fmt::format("{}:1: no column '{}' in the header", path_.string(), name));
  }
  return static_cast<std::size_t>(it - header_.begin());
}

std::vector<std::string> CsvTable::text(const std::string& name) const {
  const std::size_t j = index_of(name);
  std::vector<std::string> out;
  out.reserve(cells_.size());
  for (const auto& row : cells_) out.push_back(row[j]);
  return out;
}

std::vector<double> CsvTable::numbers(const std::string& name) const {
  const std::size_t j = index_of(name);
  std::vector<double> out;
  out.reserve(cells_.size());
  for (std::size_t i = 0; i < cells_.size(); ++i) {
    const std::string& s = cells_[i][j];
    const auto where = [&] {
      return fmt::format("{}:{}: column {} '{}'", path_.string(), line_[i], j + 1, name);
    };
    if (s.empty()) throw DataError(where() + ": empty cell, expected a number");
    const std::optional<double> v = to_number(s);
    if (!v) throw DataError(where() + ": not a finite number: '" + s + "'");
    out.push_back(*v);
  }
  return out;
}

void write_csv(const std::filesystem::path& path, const std::vector<CsvColumn>& columns) {
  if (columns.empty()) throw std::invalid_argument("write_csv: no columns");
  const auto size_of = [](const CsvColumn& c) {
    return std::visit([](const auto& v) { return v.size(); }, c.values);
  };
  const std::size_t n = size_of(columns.front());
  std::string text;
  for (std::size_t j = 0; j < columns.size(); ++j) {
    if (size_of(columns[j]) != n) {
      throw std::invalid_argument(fmt::format("write_csv {}: column '{}' has {} rows, expected {}",
                                              path.string(), columns[j].name, size_of(columns[j]), n));
    }
    text += (j ? "," : "") + quote_if_needed(columns[j].name);
  }
  text += '\n';
  for (std::size_t i = 0; i < n; ++i) {
    for (std::size_t j = 0; j < columns.size(); ++j) {
      if (j) text += ',';
      if (const auto* num = std::get_if<std::vector<double>>(&columns[j].values)) {
        text += fmt::format("{}", (*num)[i]);  // shortest round-trip form
      } else {
        text += quote_if_needed(std::get<std::vector<std::string>>(columns[j].values)[i]);
      }
    }
    text += '\n';
  }
  write_file_atomic(path, text);
}

}  // namespace mbgen
