// The one exception hierarchy of gqmesh. Library code never calls exit(); it throws a gq::Error, and
// the CLI turns it into a message on stderr and a non-zero exit status.
#pragma once

#include <cstddef>
#include <stdexcept>
#include <string>

namespace gq {

/// Base of every exception gqmesh throws.
class Error : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

/// Bad input: names the source (a file name, or "<input>"), the 1-based line (0 when unknown) and the
/// item (a vertex or segment number, or a field name) it is about.
class InputError : public Error {
 public:
  /// Post: what() reads "source:line: item: message" (parts left out when empty or zero).
  InputError(std::string source, std::size_t line, std::string item, const std::string& message);

  const std::string& source() const noexcept { return source_; }
  std::size_t line() const noexcept { return line_; }
  const std::string& item() const noexcept { return item_; }

 private:
  std::string source_;
  std::size_t line_;
  std::string item_;
};

/// Work stopped because its budget ran out or its progress callback asked it to stop.
class Cancelled : public Error {
 public:
  using Error::Error;
};

}  // namespace gq
