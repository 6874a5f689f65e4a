#include <gq/kernel/error.hpp>

#include <gq/kernel/interval.hpp>

#include <ostream>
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

std::ostream& operator<<(std::ostream& out, Sign s) {
  return out << (s == Sign::negative ? "negative" : (s == Sign::zero ? "zero" : "positive"));
}

std::ostream& operator<<(std::ostream& out, UncertainSign s) {
  if (s == UncertainSign::uncertain) return out << "uncertain";
  return out << static_cast<Sign>(static_cast<int>(s));
}

InputError::InputError(std::string source, std::size_t line, std::string item, const std::string& message)
    : Error(locate(source, line, item, message)), source_(std::move(source)), line_(line), item_(std::move(item)) {}

}  // namespace gq
