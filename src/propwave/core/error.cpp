#include "propwave/core/error.hpp"

namespace propwave {
namespace {
std::string compose(const std::string& source, const std::string& where, const std::string& value,
                    const std::string& expected) {
  std::string msg;
  msg.append(source);
  if (!where.empty()) {
    if (!msg.empty()) msg.append(": ");
    msg.append(where);
  }
  if (!value.empty()) msg.append(" = ").append(value);
  if (!expected.empty()) {
    if (!msg.empty()) msg.append(": ");
    msg.append("expected ").append(expected);
  }
  return msg;
}
}  // namespace

InputError::InputError(std::string source, std::string where, std::string value,
                       std::string expected)
    : Error(compose(source, where, value, expected)),
      source_(std::move(source)),
      where_(std::move(where)),
      value_(std::move(value)),
      expected_(std::move(expected)) {}

}  // namespace propwave
