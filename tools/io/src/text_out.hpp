// Formatting into a large buffer: each line asks for room for its longest possible form and is
// written with std::to_chars; the buffer is returned whole or streamed to the file in large chunks.
// No per-line allocation, no streams.
#pragma once

#include <gq/io/mesh_data.hpp>

#include <algorithm>
#include <atomic>
#include <charconv>
#include <cstddef>
#include <cstdint>
#include <string>
#include <string_view>
#include <system_error>
#include <thread>
#include <utility>

#include "atomic_file.hpp"

namespace gq::io::detail {

/// Longest shortest-round-trip double ("-2.2250738585072014e-308" is 24) and longest integer
/// (-9223372036854775808 is 20), with a separator.
constexpr std::size_t max_real_chars = 25;
constexpr std::size_t max_int_chars = 21;

/// The text of a file being formatted: either collected whole (take()), or streamed to an
/// AtomicFile in chunks of about a megabyte (finish()), so that a large file is never held in memory
/// twice and the buffer stays in cache.
class TextBuffer {
 public:
  /// Collects the whole text; `expected` is a first capacity.
  explicit TextBuffer(std::size_t expected) { text_.resize(expected < 64 ? 64 : expected); }
  /// Streams the text to `sink`.
  explicit TextBuffer(AtomicFile& sink) : sink_(&sink) { text_.resize(chunk); }

  /// Post: at least n bytes are writable from the returned pointer; commit() the end afterwards.
  char* room(std::size_t n) {
    if (text_.size() - size_ < n) make_room(n);
    return text_.data() + size_;
  }
  void commit(char* end) noexcept { size_ = static_cast<std::size_t>(end - text_.data()); }

  void put(std::string_view s) {
    char* p = room(s.size());
    s.copy(p, s.size());
    commit(p + s.size());
  }

  /// The number of bytes put so far (streamed and still buffered).
  std::uint64_t position() const noexcept { return streamed_ + size_; }

  /// Collecting: the text; the buffer is left empty.
  std::string take() {
    text_.resize(size_);
    size_ = 0;
    return std::move(text_);
  }

  /// Streaming: writes what is left to the sink.
  void finish() {
    sink_->write(text_.data(), size_);
    streamed_ += size_;
    size_ = 0;
  }

 private:
  static constexpr std::size_t chunk = std::size_t{1} << 20;

  void make_room(std::size_t n) {
    if (sink_ != nullptr) {
      sink_->write(text_.data(), size_);
      streamed_ += size_;
      size_ = 0;
      if (text_.size() < n) text_.resize(n);
    } else {
      text_.resize(2 * text_.size() > size_ + n ? 2 * text_.size() : size_ + n);
    }
  }

  std::string text_;
  std::size_t size_ = 0;
  std::uint64_t streamed_ = 0;
  AtomicFile* sink_ = nullptr;
};

/// Appends lines 0 .. count-1, line i written by `write_line(p, i)` (which returns the end of what
/// it wrote, at most line_max bytes, and must not throw). Large sections are formatted by two
/// threads: window by window, each thread claims the next block of lines of the window and formats
/// it into that block's buffer, then the blocks are appended in order. So the bytes are those of one
/// thread, and a helper thread that the machine cannot run costs at most one block's wait.
template <class WriteLine>
void put_lines(TextBuffer& out, std::size_t count, std::size_t line_max, const WriteLine& write_line) {
  constexpr std::size_t block_bytes = std::size_t{1} << 20, window_blocks = 8;
  const std::size_t block = std::max<std::size_t>(block_bytes / line_max, 256);  // lines per block
  std::size_t i = 0;
  // Only where it pays, and with lines short enough for the window's buffers (at most 8 MB).
  if (count >= 2 * window_blocks * block && line_max <= 4096 && std::thread::hardware_concurrency() > 1) {
    std::string buffers[window_blocks];
    std::size_t sizes[window_blocks] = {};
    for (std::string& b : buffers) b.resize(block * line_max);
    for (; i < count; i += window_blocks * block) {
      const std::size_t begin = i;
      const std::size_t blocks = std::min(window_blocks, (count - begin + block - 1) / block);
      std::atomic<std::size_t> next{0};
      const auto work = [&] {
        for (std::size_t b = next.fetch_add(1); b < blocks; b = next.fetch_add(1)) {
          const std::size_t lo = begin + b * block, hi = std::min(lo + block, count);
          char* p = buffers[b].data();
          for (std::size_t k = lo; k < hi; ++k) p = write_line(p, k);
          sizes[b] = static_cast<std::size_t>(p - buffers[b].data());
        }
      };
      std::thread helper;
      try {
        helper = std::thread(work);
      } catch (const std::system_error&) {
        // No thread to be had: this one formats the window alone.
      }
      work();
      if (helper.joinable()) helper.join();
      for (std::size_t b = 0; b < blocks; ++b) out.put(std::string_view(buffers[b].data(), sizes[b]));
    }
    return;
  }
  for (; i < count; ++i) {
    char* p = out.room(line_max);
    out.commit(write_line(p, i));
  }
}

/// The text that put(TextBuffer&) formats, as a string (`expected`: its likely size).
template <class Put>
std::string format_text(std::size_t expected, Put&& put) {
  TextBuffer out(expected);
  put(out);
  return out.take();
}

/// Writes the text that put(TextBuffer&) formats to `path`, atomically, streaming.
template <class Put>
void write_text(const std::string& path, Put&& put) {
  AtomicFile file(path);
  TextBuffer out(file);
  put(out);
  out.finish();
  file.commit();
}

/// Writers into room obtained from TextBuffer::room (which has space for them).
inline char* put_real(char* p, double x) noexcept { return std::to_chars(p, p + max_real_chars, x).ptr; }
inline char* put_uint(char* p, std::uint64_t v) noexcept { return std::to_chars(p, p + max_int_chars, v).ptr; }
inline char* put_int(char* p, std::int64_t v) noexcept { return std::to_chars(p, p + max_int_chars, v).ptr; }
inline char* put_char(char* p, char c) noexcept {
  *p = c;
  return p + 1;
}
inline char* put_text(char* p, std::string_view s) noexcept { return p + s.copy(p, s.size()); }

/// Throws gq::Error when `mesh` breaks a precondition of the writers (see MeshData) that `what`
/// relies on. `writer` names the function in the message.
struct Needs {
  bool triangles = false;
  bool neighbors = false;
  bool edges = false;
  bool segments = false;
};
void check_mesh(const MeshData& mesh, const Needs& needs, const char* writer);

/// Throws gq::Error "<writer>: invalid mesh: <what>", the message of every broken writer precondition.
[[noreturn]] void broken(const char* writer, const std::string& what);

/// `text` with every line break (CR, LF) replaced by a space.
std::string one_line(std::string_view text);

}  // namespace gq::io::detail
