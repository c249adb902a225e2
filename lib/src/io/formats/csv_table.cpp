#include "platoon/io/formats/csv_table.hpp"

#include <cmath>
#include <cstdlib>
#include <fstream>
#include <sstream>

namespace platoon {
namespace {

std::vector<std::string> splitCells(const std::string& line) {
  std::vector<std::string> out;
  std::stringstream ss(line);
  for (std::string cell; std::getline(ss, cell, ',');) {
    cell.erase(0, cell.find_first_not_of(" \t\r"));
    cell.erase(cell.find_last_not_of(" \t\r") + 1);
    out.push_back(cell);
  }
  return out;
}

}  // namespace

CsvTable::CsvTable(const std::string& path, const std::vector<std::string>& required)
    : path_(std::make_shared<const std::string>(path)) {
  std::ifstream in(path);
  if (!in) throw ConfigError("", "cannot open", path);
  std::string line;
  if (!std::getline(in, line)) throw ConfigError("", "empty file (a header row is needed)", path);
  auto columns = std::make_shared<std::map<std::string, std::size_t>>();
  const auto header = splitCells(line);
  for (std::size_t k = 0; k < header.size(); ++k) columns->emplace(header[k], k);
  for (const std::string& r : required)
    if (!columns->count(r)) throw ConfigError(r, "column missing from the header", path);
  for (std::size_t n = 2; std::getline(in, line); ++n) {
    if (line.find_first_not_of(" \t\r") == std::string::npos) continue;
    rows_.push_back(Row(columns, splitCells(line), path_, n));
  }
}

std::map<unsigned long, const CsvTable::Row*> CsvTable::rowsBy(const std::string& column) const {
  std::map<unsigned long, const Row*> by;
  for (const Row& r : rows_) {
    const auto [it, fresh] = by.emplace(r.integer(column), &r);
    if (!fresh)
      throw r.error(column,
                    "duplicate " + r.text(column) + " (first on line " + std::to_string(it->second->line()) + ")");
  }
  return by;
}

ConfigError CsvTable::Row::error(const std::string& column, const std::string& reason) const {
  return ConfigError("line " + std::to_string(line_) + ", " + column, reason, *path_);
}

const std::string& CsvTable::Row::text(const std::string& column) const {
  const auto it = columns_->find(column);
  if (it == columns_->end()) throw ConfigError(column, "column missing from the header", *path_);
  if (it->second >= cells_.size()) throw error(column, "missing value");
  return cells_[it->second];
}

double CsvTable::Row::number(const std::string& column) const {
  const std::string& t = text(column);
  char* end = nullptr;
  const double v = std::strtod(t.c_str(), &end);
  if (t.empty() || *end != '\0' || !std::isfinite(v)) throw error(column, "not a number: '" + t + "'");
  return v;
}

unsigned long CsvTable::Row::integer(const std::string& column) const {
  const std::string& t = text(column);
  if (t.empty() || t.find_first_not_of("0123456789") != std::string::npos || t.size() > 9)
    throw error(column, "not a non-negative integer: '" + t + "'");
  return std::stoul(t);
}

}  // namespace platoon
