#include <gq/kernel/error.hpp>

#include <utility>

namespace gq {

namespace {
std::string locate(const std::string& source, std::size_t line, const std::string& item,
                   const std::string& message) {
  std::string out;
  if (!source.empty()) out += source;
  if (line != 0) out += (out.empty() ? "line " : ":") + std::to_string(line);
  if (!out.empty()) out += ": ";
  if (!item.empty()) out += item + ": ";
  return out + message;
}
}  // namespace

InputError::InputError(std::string source, std::size_t line, std::string item, const std::string& message)
    : Error(locate(source, line, item, message)), source_(std::move(source)), line_(line), item_(std::move(item)) {}

}  // namespace gq
