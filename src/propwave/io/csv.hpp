#pragma once
// The project's one table reader and writer. Files are plain comma-separated text: lines
// starting with '#' are comments (kept, they carry provenance), blank lines are skipped, the
// first other line is the header, and every data row must have one number per header field.
#include <filesystem>
#include <string>
#include <vector>

namespace propwave::io {

struct CsvTable {
  std::filesystem::path path;
  std::vector<std::string> header;
  std::vector<std::vector<double>> rows;
  std::vector<int> lines;  // source line of each row, for messages
  std::vector<std::string> comments;

  bool has_column(const std::string& name) const;
  // Throws InputError naming the file and the missing column.
  std::size_t column_index(const std::string& name) const;
  std::vector<double> column(const std::string& name) const;
  std::string where_row(std::size_t row) const;  // "line N"
};

// Throws InputError: file missing or unreadable, no header, a row with the wrong number of
// fields or a field that is not a finite number (message names file, line and field).
CsvTable read_csv(const std::filesystem::path& path);

// Writes tables with full precision; values must be finite (NumericalError otherwise).
class CsvWriter {
 public:
  explicit CsvWriter(std::vector<std::string> header);
  void row(const std::vector<double>& values);
  // A row whose cells are already text (for mixed tables); same width as the header.
  void text_row(const std::vector<std::string>& cells);
  std::string str() const { return out_; }

 private:
  std::size_t width_;
  std::string out_;
};

std::string format_number(double v);  // %.10g, throws NumericalError for NaN/inf

}  // namespace propwave::io
