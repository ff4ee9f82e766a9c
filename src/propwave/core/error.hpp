#pragma once
// The project's one error family. Library code throws these; only main turns them into
// exit codes (InputError -> 2, NumericalError -> 3).
#include <stdexcept>
#include <string>

namespace propwave {

class Error : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

// Bad input: names where it came from (a file, a command-line option), where in it (a key, a
// line, a column), the offending value and what was expected.
class InputError : public Error {
 public:
  InputError(std::string source, std::string where, std::string value, std::string expected);
  const std::string& source() const { return source_; }
  const std::string& where() const { return where_; }
  const std::string& value() const { return value_; }
  const std::string& expected() const { return expected_; }

 private:
  std::string source_, where_, value_, expected_;
};

// A computation that failed numerically (no convergence, no root, a NaN). Never written out
// as a number.
class NumericalError : public Error {
 public:
  using Error::Error;
};

}  // namespace propwave
