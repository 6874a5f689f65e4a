// The temporary file behind an atomic write: created beside the target, renamed over it by commit(),
// removed by the destructor when commit() was not reached (an exception on the way).
#pragma once

#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <filesystem>
#include <string>

namespace gq::io::detail {

class AtomicFile {
 public:
  /// Post: a new, empty temporary file beside `path` is open. Throws gq::Error naming `path` when the
  /// directory is missing or unwritable.
  explicit AtomicFile(const std::string& path);
  ~AtomicFile();
  AtomicFile(const AtomicFile&) = delete;
  AtomicFile& operator=(const AtomicFile&) = delete;

  /// Appends n bytes. Throws gq::Error naming the target (disk full, ...); the destructor then removes
  /// the temporary.
  void write(const char* data, std::size_t n);
  /// Overwrites n bytes at byte `offset` of what was written (offset + n at most the bytes written
  /// so far); later write() calls append again. Throws gq::Error as write() does.
  void write_at(std::uint64_t offset, const char* data, std::size_t n);
  /// Closes the temporary and renames it over the target. Throws gq::Error (temporary removed).
  void commit();

 private:
  [[noreturn]] void fail(int error);

  std::string path_;
  std::filesystem::path temporary_;
  std::FILE* file_ = nullptr;
};

}  // namespace gq::io::detail
