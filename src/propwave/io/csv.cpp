#include "propwave/io/csv.hpp"

#include <charconv>
#include <cmath>
#include <fstream>
#include <sstream>

#include <fmt/format.h>

#include "propwave/core/error.hpp"

namespace propwave::io {
namespace {

std::string trim(const std::string& s) {
  const auto a = s.find_first_not_of(" \t\r");
  if (a == std::string::npos) return "";
  const auto b = s.find_last_not_of(" \t\r");
  return s.substr(a, b - a + 1);
}

std::vector<std::string> split(const std::string& line) {
  std::vector<std::string> out;
  std::string cell;
  std::istringstream in(line);
  while (std::getline(in, cell, ',')) out.push_back(trim(cell));
  if (!line.empty() && line.back() == ',') out.emplace_back();
  return out;
}

}  // namespace

bool CsvTable::has_column(const std::string& name) const {
  for (const auto& h : header)
    if (h == name) return true;
  return false;
}

std::size_t CsvTable::column_index(const std::string& name) const {
  for (std::size_t i = 0; i < header.size(); ++i)
    if (header[i] == name) return i;
  std::string list;
  for (const auto& h : header) list += (list.empty() ? "" : ",") + h;
  throw InputError(path.string(), "header", list, "a column named '" + name + "'");
}

std::vector<double> CsvTable::column(const std::string& name) const {
  const std::size_t k = column_index(name);
  std::vector<double> out;
  out.reserve(rows.size());
  for (const auto& r : rows) out.push_back(r[k]);
  return out;
}

std::string CsvTable::where_row(std::size_t row) const {
  return "line " + std::to_string(lines.at(row));
}

CsvTable read_csv(const std::filesystem::path& path) {
  std::ifstream in(path);
  if (!in)
    throw InputError(path.string(), "", "", "a readable CSV file (it does not exist or cannot be opened)");
  CsvTable t;
  t.path = path;
  std::string raw;
  int line_no = 0;
  while (std::getline(in, raw)) {
    ++line_no;
    const std::string line = trim(raw);
    if (line.empty()) continue;
    if (line[0] == '#') {
      t.comments.push_back(trim(line.substr(1)));
      continue;
    }
    auto cells = split(line);
    if (t.header.empty()) {
      for (const auto& c : cells)
        if (c.empty())
          throw InputError(path.string(), "line " + std::to_string(line_no), line,
                           "a header of non-empty column names");
      t.header = std::move(cells);
      continue;
    }
    if (cells.size() != t.header.size())
      throw InputError(path.string(), "line " + std::to_string(line_no), "\"" + line + "\"",
                       std::to_string(t.header.size()) + " comma-separated numbers (" +
                           std::to_string(cells.size()) + " fields found)");
    std::vector<double> row;
    for (std::size_t i = 0; i < cells.size(); ++i) {
      double v = 0;
      const char* b = cells[i].data();
      const char* e = b + cells[i].size();
      if (b != e && *b == '+') ++b;
      auto [p, ec] = std::from_chars(b, e, v);
      if (ec != std::errc() || p != e || !std::isfinite(v))
        throw InputError(path.string(),
                         "line " + std::to_string(line_no) + ", column '" + t.header[i] + "'",
                         "\"" + cells[i] + "\"", "a finite number");
      row.push_back(v);
    }
    t.rows.push_back(std::move(row));
    t.lines.push_back(line_no);
  }
  if (t.header.empty()) throw InputError(path.string(), "", "an empty file", "a header line and data rows");
  if (t.rows.empty()) throw InputError(path.string(), "", "no data rows", "at least one data row");
  return t;
}

std::string format_number(double v) {
  if (!std::isfinite(v)) throw NumericalError("refusing to write a non-finite number");
  return fmt::format("{:.10g}", v);
}

CsvWriter::CsvWriter(std::vector<std::string> header) : width_(header.size()) {
  for (std::size_t i = 0; i < header.size(); ++i) out_ += (i ? "," : "") + header[i];
  out_ += '\n';
}

void CsvWriter::row(const std::vector<double>& values) {
  if (values.size() != width_) throw Error("CsvWriter: row width differs from header");
  for (std::size_t i = 0; i < values.size(); ++i) out_ += (i ? "," : "") + format_number(values[i]);
  out_ += '\n';
}

void CsvWriter::text_row(const std::vector<std::string>& cells) {
  if (cells.size() != width_) throw Error("CsvWriter: row width differs from header");
  for (std::size_t i = 0; i < cells.size(); ++i) out_ += (i ? "," : "") + cells[i];
  out_ += '\n';
}

}  // namespace propwave::io
