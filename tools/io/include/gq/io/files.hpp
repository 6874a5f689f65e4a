// Whole-file input and atomic output, the two file operations every format shares.
#pragma once

#include <cstddef>
#include <memory>
#include <string>
#include <string_view>

namespace gq::io {

/// The whole content of the file at `path`, read with one read where the size is known.
/// Throws gq::InputError(path, 0, "", reason) when the file cannot be opened or read (missing,
/// a directory, unreadable).
std::string read_file(const std::string& path);

/// The same content in a buffer that is not initialised before the read (a big file is read
/// once, without first being filled with zeros as a std::string would be).
class FileText {
 public:
  std::string_view view() const noexcept { return {data_.get(), size_}; }

 private:
  friend FileText read_file_text(const std::string& path);
  std::unique_ptr<char[]> data_;
  std::size_t size_ = 0;
};
FileText read_file_text(const std::string& path);

/// Replaces the file at `path` by `content`, atomically: writes a temporary file in the same
/// directory and renames it over `path`. Post: either `path` holds exactly `content`, or gq::Error
/// naming `path` was thrown, `path` is as it was before, and the temporary file is gone (disk full,
/// unwritable or missing directory, `path` a directory). The new file gets the usual permissions of
/// a created file (0666 less the umask). Not flushed to stable storage (no fsync).
void write_file_atomically(const std::string& path, std::string_view content);

}  // namespace gq::io
