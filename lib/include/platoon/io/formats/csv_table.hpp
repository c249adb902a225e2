#pragma once
// The project's small CSV reader for side files (ground truth, timestamps): a header row naming the
// columns, then one row per record; cells looked up by column name, so columns may come in any order
// and unknown ones are ignored. Cells are trimmed of spaces, tabs and CR; blank lines are skipped.
// No quoting: a cell holds no comma. Errors are one-line ConfigErrors "FILE: line N, COLUMN: reason".

#include <map>
#include <memory>
#include <string>
#include <vector>

#include "platoon/core/config_error.hpp"

namespace platoon {

class CsvTable {
 public:
  /// Reads the whole file. @throws ConfigError "FILE: cannot open", "FILE: empty file" or
  /// "FILE: COLUMN: column missing from the header" for a column of `required`.
  explicit CsvTable(const std::string& path, const std::vector<std::string>& required = {});

  class Row {
   public:
    /// The cell's text. @throws ConfigError "missing value" (the row is shorter than the header) or
    /// "column missing from the header".
    const std::string& text(const std::string& column) const;
    /// The cell as a finite number. @throws ConfigError "not a number: 'CELL'".
    double number(const std::string& column) const;
    /// The cell as a non-negative integer (1 to 9 decimal digits). @throws ConfigError otherwise.
    unsigned long integer(const std::string& column) const;
    bool has(const std::string& column) const { return columns_->count(column) != 0; }  ///< in the header
    /// "FILE: line N, COLUMN: reason", for checks the caller makes on a value.
    ConfigError error(const std::string& column, const std::string& reason) const;
    std::size_t line() const { return line_; }  ///< line number in the file (the header is line 1)

   private:
    friend class CsvTable;
    Row(std::shared_ptr<const std::map<std::string, std::size_t>> columns, std::vector<std::string> cells,
        std::shared_ptr<const std::string> path, std::size_t line)
        : columns_(std::move(columns)), cells_(std::move(cells)), path_(std::move(path)), line_(line) {}
    std::shared_ptr<const std::map<std::string, std::size_t>> columns_;
    std::vector<std::string> cells_;
    std::shared_ptr<const std::string> path_;
    std::size_t line_;
  };

  const std::vector<Row>& rows() const { return rows_; }
  /// The rows by the non-negative integer in `column` (a frame number), in increasing order.
  /// @throws ConfigError "FILE: line N, COLUMN: duplicate K (first on line M)", or the cell's own error.
  std::map<unsigned long, const Row*> rowsBy(const std::string& column) const;
  const std::string& path() const { return *path_; }

 private:
  std::shared_ptr<const std::string> path_;
  std::vector<Row> rows_;
};

}  // namespace platoon
