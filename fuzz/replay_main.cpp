// A main for the fuzz targets that needs no libFuzzer: runs LLVMFuzzerTestOneInput once over every
// file named on the command line, and over every regular file below every directory named there
// (in sorted order, so runs are reproducible). Any compiler builds it; CTest runs it over the
// checked-in corpus. A failing input aborts inside the target, after a handler here has printed
// which file it was.
//
//   fuzz_orient2d_replay [-v] PATH...    exit 0: all inputs passed; 2: bad usage, unreadable or no input
#include <algorithm>
#include <csignal>
#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <string>
#include <system_error>
#include <vector>

#if defined(_WIN32)
#include <io.h>
#else
#include <unistd.h>
#endif

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size);

namespace {

// The input being run, for the signal handler. Written before each run; the handler only reads it.
char current_input[4096];

// Async-signal-safe output for the handler below.
void write_stderr(const char* s) noexcept {
#if defined(_WIN32)
  const int r = ::_write(2, s, static_cast<unsigned>(std::strlen(s)));
#else
  const auto r = ::write(STDERR_FILENO, s, std::strlen(s));
#endif
  static_cast<void>(r);  // nothing left to do if stderr is gone
}

void report_input_and_die(int sig) {
  write_stderr("\nreplay: failing input: ");
  write_stderr(current_input);
  write_stderr("\n");
  std::signal(sig, SIG_DFL);
  std::raise(sig);
}

bool read_file(const std::filesystem::path& path, std::vector<std::uint8_t>& out) {
  std::ifstream f(path, std::ios::binary);
  if (!f) return false;
  out.assign(std::istreambuf_iterator<char>(f), std::istreambuf_iterator<char>());
  return !f.bad();
}

}  // namespace

int main(int argc, char** argv) {
  bool verbose = false;
  std::vector<std::filesystem::path> inputs;
  for (int i = 1; i < argc; ++i) {
    const std::string arg = argv[i];
    if (arg == "-v") {
      verbose = true;
      continue;
    }
    if (arg == "-h" || arg == "--help") {
      std::printf("usage: %s [-v] FILE_OR_DIRECTORY...\n", argv[0]);
      return 0;
    }
    std::error_code ec;
    const std::filesystem::path path = arg;
    if (std::filesystem::is_directory(path, ec)) {
      std::vector<std::filesystem::path> found;
      for (const auto& entry : std::filesystem::recursive_directory_iterator(path, ec))
        if (entry.is_regular_file()) found.push_back(entry.path());
      if (ec) {
        std::fprintf(stderr, "replay: cannot list %s: %s\n", arg.c_str(), ec.message().c_str());
        return 2;
      }
      std::sort(found.begin(), found.end());
      inputs.insert(inputs.end(), found.begin(), found.end());
    } else if (std::filesystem::is_regular_file(path, ec)) {
      inputs.push_back(path);
    } else {
      std::fprintf(stderr, "replay: no such file or directory: %s\n", arg.c_str());
      return 2;
    }
  }
  if (inputs.empty()) {
    std::fprintf(stderr, "replay: no inputs (usage: %s [-v] FILE_OR_DIRECTORY...)\n", argv[0]);
    return 2;
  }

  for (int sig : {SIGABRT, SIGSEGV, SIGILL, SIGFPE}) std::signal(sig, report_input_and_die);

  std::vector<std::uint8_t> bytes;
  for (const auto& path : inputs) {
    const std::string name = path.string();
    std::snprintf(current_input, sizeof current_input, "%s", name.c_str());
    if (!read_file(path, bytes)) {
      std::fprintf(stderr, "replay: cannot read %s\n", name.c_str());
      return 2;
    }
    if (verbose) std::fprintf(stderr, "replay: %s (%zu bytes)\n", name.c_str(), bytes.size());
    LLVMFuzzerTestOneInput(bytes.data(), bytes.size());
  }
  std::printf("replay: %zu inputs passed\n", inputs.size());
  return 0;
}
