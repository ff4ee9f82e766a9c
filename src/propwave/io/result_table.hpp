#pragma once
// One way to print results: a table of named columns rendered as CSV (spreadsheets, pandas),
// JSON (an array of objects, for programs) or aligned text (for people).
#include <string>
#include <variant>
#include <vector>

#include <nlohmann/json.hpp>

namespace propwave::io {

enum class OutputFormat { table, csv, json };
OutputFormat parse_output_format(const std::string& s);  // InputError for an unknown name

using Cell = std::variant<double, std::string>;

struct ResultTable {
  std::vector<std::string> columns;
  std::vector<std::vector<Cell>> rows;
  void add(std::vector<Cell> row);  // width must match columns
  nlohmann::json to_json() const;
};

std::string render(const ResultTable& t, OutputFormat f);

// The named columns of t, in the given order (Error for an unknown name).
ResultTable select(const ResultTable& t, const std::vector<std::string>& columns);

}  // namespace propwave::io

namespace propwave::io {
// A GitHub-flavoured Markdown table, numbers to 'digits' significant figures.
std::string markdown(const ResultTable& t, int digits = 4);
}  // namespace propwave::io
