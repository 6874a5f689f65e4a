#include <gq/io/files.hpp>

#include <gq/kernel/error.hpp>

#include <atomic>
#include <cerrno>
#include <chrono>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <limits>
#include <memory>
#include <system_error>

#include "atomic_file.hpp"

namespace gq::io {

namespace {

namespace fs = std::filesystem;

struct FileCloser {
  void operator()(std::FILE* f) const noexcept { std::fclose(f); }
};

// A name for the temporary file beside the target: hidden, unlikely to collide (fopen's "x" mode and
// a retry handle the rest).
std::string temporary_name(const std::string& name, unsigned attempt) {
  static std::atomic<unsigned long long> counter{0};
  const auto ticks = static_cast<unsigned long long>(std::chrono::steady_clock::now().time_since_epoch().count());
  const unsigned long long n = counter.fetch_add(1) * 0x9e3779b97f4a7c15ull ^ ticks ^ (attempt * 0xbf58476d1ce4e5b9ull);
  char suffix[32];
  std::snprintf(suffix, sizeof suffix, "%016llx", n);
  return "." + name + ".tmp-" + suffix;
}

}  // namespace

FileText read_file_text(const std::string& path) {
  std::error_code ec;
  const fs::file_status status = fs::status(path, ec);
  if (fs::is_directory(status)) throw InputError(path, 0, "", "cannot read: it is a directory");
  std::size_t expected = 0;
  if (fs::is_regular_file(status)) {
    const std::uintmax_t size = fs::file_size(path, ec);
    if (!ec) expected = static_cast<std::size_t>(size);
  }
  errno = 0;
  const std::unique_ptr<std::FILE, FileCloser> f(std::fopen(path.c_str(), "rb"));
  if (!f) throw InputError(path, 0, "", std::string("cannot open: ") + std::strerror(errno != 0 ? errno : ENOENT));

  // One read of the size the file system reports (plus one byte, to see the end at once); more only
  // when the file grew or its size was unknown (a pipe).
  FileText text;
  std::size_t capacity = expected + 1;
  text.data_.reset(new char[capacity]);
  for (;;) {
    if (text.size_ == capacity) {
      const std::size_t grown = capacity < 4096 ? 4096 : 2 * capacity;
      std::unique_ptr<char[]> bigger(new char[grown]);
      std::memcpy(bigger.get(), text.data_.get(), text.size_);
      text.data_ = std::move(bigger);
      capacity = grown;
    }
    const std::size_t got = std::fread(text.data_.get() + text.size_, 1, capacity - text.size_, f.get());
    text.size_ += got;
    if (got == 0) break;
  }
  if (std::ferror(f.get())) throw InputError(path, 0, "", std::string("cannot read: ") + std::strerror(errno));
  return text;
}

std::string read_file(const std::string& path) { return std::string(read_file_text(path).view()); }

void write_file_atomically(const std::string& path, std::string_view content) {
  detail::AtomicFile file(path);
  file.write(content.data(), content.size());
  file.commit();
}

namespace detail {

AtomicFile::AtomicFile(const std::string& path) : path_(path) {
  const fs::path target(path);
  const std::string name = target.filename().string();
  if (name.empty() || name == "." || name == "..") throw Error("cannot write " + path + ": not a file name");
  int error = 0;
  for (unsigned attempt = 0; attempt < 16 && file_ == nullptr; ++attempt) {
    temporary_ = target.parent_path() / temporary_name(name, attempt);
    errno = 0;
    file_ = std::fopen(temporary_.string().c_str(), "wbx");
    error = errno;
    if (file_ == nullptr && error != EEXIST) break;
  }
  if (file_ == nullptr) {
    temporary_.clear();
    throw Error("cannot write " + path + ": " + std::strerror(error != 0 ? error : EIO));
  }
}

AtomicFile::~AtomicFile() {
  if (file_ != nullptr) std::fclose(file_);
  if (!temporary_.empty()) {
    std::error_code ignored;
    fs::remove(temporary_, ignored);
  }
}

void AtomicFile::fail(int error) {
  throw Error("cannot write " + path_ + ": " + std::strerror(error != 0 ? error : EIO));
}

void AtomicFile::write(const char* data, std::size_t n) {
  if (n == 0) return;
  errno = 0;
  if (std::fwrite(data, 1, n, file_) != n) fail(errno);
}

void AtomicFile::write_at(std::uint64_t offset, const char* data, std::size_t n) {
  if (n == 0) return;
  errno = 0;
  if (offset > static_cast<std::uint64_t>(std::numeric_limits<long>::max())) fail(EFBIG);
  if (std::fseek(file_, static_cast<long>(offset), SEEK_SET) != 0) fail(errno);
  if (std::fwrite(data, 1, n, file_) != n) fail(errno);
  if (std::fseek(file_, 0, SEEK_END) != 0) fail(errno);
}

void AtomicFile::commit() {
  errno = 0;
  const int closed = std::fclose(file_);
  file_ = nullptr;
  if (closed != 0) fail(errno);
  std::error_code ec;
  fs::rename(temporary_, fs::path(path_), ec);
  if (ec) throw Error("cannot write " + path_ + ": " + ec.message());  // the destructor removes the temporary
  temporary_.clear();
}

}  // namespace detail

}  // namespace gq::io
