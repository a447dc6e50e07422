// Reading and writing comma-separated tables with a header row.
#pragma once

#include <filesystem>
#include <stdexcept>
#include <string>
#include <variant>
#include <vector>

namespace mbgen {

/// \brief A malformed or missing data file: the message names file, line and column.
/// The CLI maps it to exit code 2 (bad input).
class DataError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

/// \brief A CSV file read into memory: the header and the text of every cell.
///
/// Fields may be quoted ("a, b" and "" for a literal quote). Every row has as many
/// fields as the header. Numbers are parsed on request so that text columns
/// (event, phase) can live beside numeric ones.
class CsvTable {
 public:
  /// \brief Read and check the shape of a CSV file.
  /// \param path: the file; its name is quoted in every error message.
  /// \throw DataError when the file is missing or empty, a header name repeats or
  ///        is empty, a quote is unterminated, or a row is ragged.
  static CsvTable read(const std::filesystem::path& path);

  const std::filesystem::path& path() const { return path_; }
  const std::vector<std::string>& header() const { return header_; }
  std::size_t rows() const { return cells_.size(); }
  bool has_column(const std::string& name) const;

  /// \brief The text cells of a column, one per row.
  /// \throw DataError if the column is missing.
  std::vector<std::string> text(const std::string& name) const;

  /// \brief A column parsed as finite doubles, one per row.
  /// \throw DataError naming file, line and column if the column is missing, or a
  ///        cell is empty, not a number, or NaN/inf.
  std::vector<double> numbers(const std::string& name) const;

 private:
  std::size_t index_of(const std::string& name) const;

  std::filesystem::path path_;
  std::vector<std::string> header_;
  std::vector<std::vector<std::string>> cells_;
  std::vector<std::size_t> line_;  // 1-based source line of each row
};

/// \brief One output column: numbers (printed round-trip with fmt "{}") or text.
struct CsvColumn {
  std::string name;
  std::variant<std::vector<double>, std::vector<std::string>> values;
};

/// \brief Write columns of equal length as a CSV file, atomically: the table goes to
/// a temporary file in the same folder, which is then renamed over `path`.
/// Text containing a comma, quote or newline is quoted.
/// \param path: the file to create or replace.
/// \param columns: at least one column; all of the same length.
/// \throw std::invalid_argument on ragged columns; std::runtime_error on I/O failure
///        (the temporary file is removed).
void write_csv(const std::filesystem::path& path, const std::vector<CsvColumn>& columns);

}  // namespace mbgen
