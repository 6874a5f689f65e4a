// classify_domain(): flood fills over the triangle adjacency that stop at constrained edges.
#include <gq/mesher/domain.hpp>

#include <vector>

namespace gq {

namespace {

// Marks (sets inside[t] = value) every real triangle reachable from the seeds through unconstrained
// edges whose mark differs from value; explicit stack, no recursion.
void flood(const Triangulation& tr, std::vector<TriangleId>& stack, std::vector<std::uint8_t>& inside,
           std::uint8_t value) {
  while (!stack.empty()) {
    const TriangleId t = stack.back();
    stack.pop_back();
    for (CornerId c = 3 * t; c < 3 * t + 3; ++c) {
      if (tr.is_constrained(c)) continue;
      const TriangleId n = tr.opposite(c) / 3;
      if (!tr.is_real(n) || inside[n] == value) continue;
      inside[n] = value;
      stack.push_back(n);
    }
  }
}

}  // namespace

Domain classify_domain(const Triangulation& tr, const DomainOptions& options) {
  const std::size_t slots = tr.triangle_slots();
  Domain d;
  d.inside.assign(slots, 0);
  if (!options.regions.empty()) {  // 16 bytes per slot: only when there are regions
    d.attribute.assign(slots, 0.0);
    d.max_area.assign(slots, -1.0);
  }
  for (TriangleId t = 0; t < slots; ++t) d.inside[t] = tr.is_real(t) ? 1 : 0;
  std::vector<TriangleId> stack;
  if (!options.convex_hull) {
    // Eat inward from the hull: real triangles with an unconstrained hull edge.
    for (TriangleId t = 0; t < slots; ++t) {
      if (!d.inside[t]) continue;
      for (CornerId c = 3 * t; c < 3 * t + 3; ++c) {
        if (!tr.is_constrained(c) && tr.is_ghost(tr.opposite(c) / 3)) {
          d.inside[t] = 0;
          stack.push_back(t);
          break;
        }
      }
    }
    flood(tr, stack, d.inside, 0);
  }
  for (const Point2& h : options.holes) {
    const TriangleId t = tr.locate(h);
    if (t == no_index || !d.inside[t]) continue;
    d.inside[t] = 0;
    stack.push_back(t);
    flood(tr, stack, d.inside, 0);
  }
  // Regions: a second mark array so a region's flood does not leak into removed triangles.
  std::vector<std::uint8_t> seen(slots, 0);
  std::vector<TriangleId> visited;
  for (const RegionSeed& r : options.regions) {
    const TriangleId t0 = tr.locate(r.point);
    if (t0 == no_index || !d.inside[t0]) continue;
    for (const TriangleId t : visited) seen[t] = 0;
    visited.clear();
    seen[t0] = 1;
    stack.push_back(t0);
    while (!stack.empty()) {
      const TriangleId t = stack.back();
      stack.pop_back();
      visited.push_back(t);
      d.attribute[t] = r.attribute;
      d.max_area[t] = r.max_area > 0.0 ? r.max_area : d.max_area[t];
      for (CornerId c = 3 * t; c < 3 * t + 3; ++c) {
        if (tr.is_constrained(c)) continue;
        const TriangleId n = tr.opposite(c) / 3;
        if (!d.inside[n] || seen[n]) continue;
        seen[n] = 1;
        stack.push_back(n);
      }
    }
  }
  for (TriangleId t = 0; t < slots; ++t) d.kept += d.inside[t];
  return d;
}

}  // namespace gq
