// Read and write speed of Triangle-format files: a 1,000,000-vertex .node (about 40 MB) and a
// 2,000,000-triangle .ele. Prints the best of five runs of each step.
//
//   io_speed [DIR]    files go to DIR (default: the system's temporary directory) and are removed
#include <gq/io/files.hpp>
#include <gq/io/triangle_format.hpp>
#include <gq/io/writers.hpp>

#include <algorithm>
#include <chrono>
#include <cstdint>
#include <ctime>
#include <cstdio>
#include <exception>
#include <filesystem>
#include <functional>
#include <random>
#include <string>

namespace {

// The best wall-clock time of five runs, and the process CPU time of that run (this machine may be
// shared: CPU time shows the work, wall time what a user waits).
struct Timing {
  double wall = 1e300, cpu = 0.0;
};

Timing best_of_5(const std::function<void()>& f) {
  Timing best;
  for (int i = 0; i < 5; ++i) {
    const std::clock_t c0 = std::clock();
    const auto t0 = std::chrono::steady_clock::now();
    f();
    const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    const double cpu = static_cast<double>(std::clock() - c0) / CLOCKS_PER_SEC;
    if (wall < best.wall) best = {wall, cpu};
  }
  return best;
}

}  // namespace

int main(int argc, char** argv) try {
  const std::filesystem::path dir = argc > 1 ? std::filesystem::path(argv[1]) : std::filesystem::temp_directory_path();
  const std::string node = (dir / "gq-io-speed.node").string(), ele = (dir / "gq-io-speed.ele").string();
  constexpr std::uint32_t n = 1000000, m = 2000000;

  std::mt19937_64 rng(42);
  const auto unit = [&rng] { return static_cast<double>(rng() >> 11) * 0x1p-53; };
  gq::io::MeshData mesh;
  mesh.points.reserve(n);
  for (std::uint32_t i = 0; i < n; ++i) mesh.points.push_back({1000.0 * unit(), 1000.0 * unit()});
  mesh.triangles.reserve(m);
  for (std::uint32_t i = 0; i < m; ++i)
    mesh.triangles.push_back({static_cast<std::uint32_t>(rng() % n), static_cast<std::uint32_t>(rng() % n),
                              static_cast<std::uint32_t>(rng() % n)});
  gq::io::WriteOptions options;
  options.first_index = 1;
  options.generated_by = "io_speed";

  const Timing write_node_s = best_of_5([&] { gq::io::write_node(node, mesh, options); });
  const Timing write_ele_s = best_of_5([&] { gq::io::write_ele(ele, mesh, options); });
  const double node_mb = static_cast<double>(std::filesystem::file_size(node)) / 1e6;
  const double ele_mb = static_cast<double>(std::filesystem::file_size(ele)) / 1e6;
  std::string text;
  const Timing read_file_s = best_of_5([&] { text = gq::io::read_file(node); });
  const Timing parse_node_s = best_of_5([&] { gq::io::parse_node(text, node); });
  std::size_t points = 0;
  const Timing read_node_s = best_of_5([&] { points = gq::io::read_node(node).points.size(); });
  std::size_t triangles = 0;
  const Timing read_ele_s = best_of_5([&] { triangles = gq::io::read_ele(ele, n, 1).triangles.size(); });
  const Timing format_node_s = best_of_5([&] { text = gq::io::format_node(mesh, options); });

  std::printf("%-40s %9s %9s %9s\n", "step (best of 5)", "wall s", "cpu s", "MB/s");
  const auto row = [](const char* name, const Timing& t, double mb) {
    std::printf("%-40s %9.4f %9.4f %9.0f\n", name, t.wall, t.cpu, mb / t.wall);
  };
  row("write_node  1,000,000 vertices", write_node_s, node_mb);
  row("  format_node (to a string)", format_node_s, node_mb);
  row("write_ele   2,000,000 triangles", write_ele_s, ele_mb);
  row("write_node + write_ele", {write_node_s.wall + write_ele_s.wall, write_node_s.cpu + write_ele_s.cpu},
      node_mb + ele_mb);
  row("read_node   1,000,000 vertices", read_node_s, node_mb);
  row("  read_file (one read)", read_file_s, node_mb);
  row("  parse_node", parse_node_s, node_mb);
  row("read_ele    2,000,000 triangles", read_ele_s, ele_mb);
  std::printf("files: .node %.1f MB (%zu vertices read back), .ele %.1f MB (%zu triangles read back)\n", node_mb,
              points, ele_mb, triangles);
  std::filesystem::remove(node);
  std::filesystem::remove(ele);
  return 0;
} catch (const std::exception& e) {
  std::fprintf(stderr, "io_speed: %s\n", e.what());
  return 1;
}
