// check_written_mesh INPUT.poly OUTPUT_BASE: reads back what `gqmesh -p INPUT.poly` wrote
// (OUTPUT_BASE.node, .ele, .poly) and checks it with GMP rationals, independently of the library's
// predicates: every triangle strictly counterclockwise in the written coordinates; no directed edge
// used twice; every input vertex written at its input coordinates under its input number; every
// input segment a path of written constrained edges (.poly) from one endpoint to the other whose
// vertices lie within 4 ulps of the segment. Exit 0 when all hold, 1 with the problems on stderr.
// check_written_mesh INPUT.node OUTPUT_BASE: what `gqmesh INPUT.node` wrote (.node, .ele): the
// same checks but the segments', and also every vertex in a triangle or written at the coordinates
// of one that is (nothing lost), and Triangle's markers: a vertex's own nonzero marker, else 1 on
// the boundary of the written triangles, else 0.
// Options after the two names: --min-angle 30 (every written triangle's smallest angle is at least
// 30 degrees, exactly: its shortest edge at least its circumradius) and --max-area A (every written
// triangle's area at most A, exactly), --linear-attributes (the input's vertex attributes are
// linear functions a + b x + c y, fitted from its first three non-collinear vertices: every
// written vertex's attributes are those functions at its coordinates, to 1e-9 of their scale).
#include <gq/io/triangle_format.hpp>

#include <gmpxx.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <exception>
#include <map>
#include <queue>
#include <set>
#include <string>
#include <vector>

namespace {

mpq_class q(double v) { return mpq_class(v); }

int orient(const gq::Point2& a, const gq::Point2& b, const gq::Point2& c) {
  const mpq_class d = (q(b.x) - q(a.x)) * (q(c.y) - q(a.y)) - (q(b.y) - q(a.y)) * (q(c.x) - q(a.x));
  return sgn(d);
}

// Distance from p to the line ab in units of the ulp of the segment's largest coordinate.
double ulps_from_line(const gq::Point2& p, const gq::Point2& a, const gq::Point2& b) {
  const mpq_class cr = (q(b.x) - q(a.x)) * (q(p.y) - q(a.y)) - (q(b.y) - q(a.y)) * (q(p.x) - q(a.x));
  const mpq_class len2 = (q(b.x) - q(a.x)) * (q(b.x) - q(a.x)) + (q(b.y) - q(a.y)) * (q(b.y) - q(a.y));
  const double dist = std::fabs(cr.get_d()) / std::sqrt(len2.get_d());
  const double mag = std::max({std::fabs(a.x), std::fabs(a.y), std::fabs(b.x), std::fabs(b.y)});
  const double ulp = std::nextafter(mag, INFINITY) - mag;
  return dist / ulp;
}

}  // namespace

int main(int argc, char** argv) {
  bool min_angle_30 = false, linear_attributes = false;
  double max_area = 0;
  for (int i = 3; i < argc; ++i) {
    const std::string o = argv[i];
    if (o == "--min-angle" && i + 1 < argc && std::string(argv[i + 1]) == "30") {
      min_angle_30 = true;
      ++i;
    } else if (o == "--linear-attributes") {
      linear_attributes = true;
    } else if (o == "--max-area" && i + 1 < argc) {
      max_area = std::strtod(argv[++i], nullptr);
    } else {
      argc = 0;
    }
  }
  if (argc < 3) {
    std::fprintf(stderr, "usage: check_written_mesh INPUT.poly|INPUT.node OUTPUT_BASE [--min-angle 30] [--max-area A] [--linear-attributes]\n");
    return 2;
  }
  const std::string base = argv[2];
  std::vector<std::string> problems;
  try {
    const std::string input = argv[1];
    const bool points_only = input.size() > 5 && input.substr(input.size() - 5) == ".node";
    const gq::io::PlanarInput in = points_only ? gq::io::read_node(input) : gq::io::read_poly(input);
    const gq::io::PlanarInput out = gq::io::read_node(base + ".node");
    const gq::io::ElementList ele = gq::io::read_ele(base + ".ele", out.points.size(), out.first_index);
    const gq::io::PlanarInput segs = points_only ? gq::io::PlanarInput{} : gq::io::read_poly(base + ".poly");
    const auto& P = out.points;
    if (linear_attributes) {
      const std::size_t k = in.attributes_per_point;
      if (k == 0 || out.attributes_per_point != k || in.points.size() < 3) {
        problems.push_back("no attributes to check (input " + std::to_string(k) + ", written " +
                           std::to_string(out.attributes_per_point) + " per vertex)");
      } else {
        // Fit a + b x + c y through vertices 0, 1 and the first one not on their line.
        std::size_t third = 2;
        while (third < in.points.size() && orient(in.points[0], in.points[1], in.points[third]) == 0) ++third;
        const gq::Point2 &p0 = in.points[0], &p1 = in.points[1], &p2 = in.points[third];
        const double det = (p1.x - p0.x) * (p2.y - p0.y) - (p2.x - p0.x) * (p1.y - p0.y);
        for (std::size_t j = 0; j < k && third < in.points.size(); ++j) {
          const double f0 = in.point_attributes[j], f1 = in.point_attributes[k + j], f2 = in.point_attributes[third * k + j];
          const double b = ((f1 - f0) * (p2.y - p0.y) - (f2 - f0) * (p1.y - p0.y)) / det;
          const double c = ((p1.x - p0.x) * (f2 - f0) - (p2.x - p0.x) * (f1 - f0)) / det;
          const double a = f0 - b * p0.x - c * p0.y;
          double scale = 1;
          for (std::size_t i = 0; i < in.points.size(); ++i) scale = std::max(scale, std::fabs(in.point_attributes[i * k + j]));
          std::size_t off = 0;
          for (std::size_t i = 0; i < P.size(); ++i) {
            const double want = a + b * P[i].x + c * P[i].y, got = out.point_attributes[i * k + j];
            if (!(std::fabs(got - want) <= 1e-9 * scale) && off++ < 5)
              problems.push_back("vertex " + std::to_string(i) + " attribute " + std::to_string(j) + " is " +
                                 std::to_string(got) + ", the linear function gives " + std::to_string(want));
          }
        }
      }
    }
    for (std::size_t i = 0; i < in.points.size(); ++i)
      if (i >= P.size() || !(P[i] == in.points[i])) problems.push_back("input vertex " + std::to_string(i) + " not written at its coordinates");
    std::set<std::pair<std::uint32_t, std::uint32_t>> directed;
    for (std::size_t t = 0; t < ele.triangles.size(); ++t) {
      const auto& tr = ele.triangles[t];
      if (orient(P[tr[0]], P[tr[1]], P[tr[2]]) <= 0)
        problems.push_back("triangle " + std::to_string(t) + " is not strictly counterclockwise in the written coordinates");
      if (min_angle_30) {
        // The smallest angle is at least 30 degrees iff the shortest edge is at least the
        // circumradius: 4 s^2 cross^2 >= a^2 b^2 c^2 (squared lengths a^2, b^2, c^2, s^2 the least).
        mpq_class l2[3];
        for (std::size_t k = 0; k < 3; ++k) {
          const gq::Point2 &u = P[tr[k]], &w = P[tr[(k + 1) % 3]];
          l2[k] = (q(w.x) - q(u.x)) * (q(w.x) - q(u.x)) + (q(w.y) - q(u.y)) * (q(w.y) - q(u.y));
        }
        const gq::Point2 &a = P[tr[0]], &b = P[tr[1]], &c = P[tr[2]];
        const mpq_class cross = (q(b.x) - q(a.x)) * (q(c.y) - q(a.y)) - (q(b.y) - q(a.y)) * (q(c.x) - q(a.x));
        const mpq_class s2 = std::min({l2[0], l2[1], l2[2]});
        if (4 * s2 * cross * cross < l2[0] * l2[1] * l2[2])
          problems.push_back("triangle " + std::to_string(t) + " has an angle below 30 degrees");
      }
      if (max_area > 0) {
        const gq::Point2 &a = P[tr[0]], &b = P[tr[1]], &c = P[tr[2]];
        const mpq_class cross = (q(b.x) - q(a.x)) * (q(c.y) - q(a.y)) - (q(b.y) - q(a.y)) * (q(c.x) - q(a.x));
        if (cross > 2 * q(max_area)) problems.push_back("triangle " + std::to_string(t) + " is larger than the area bound");
      }
      for (std::size_t k = 0; k < 3; ++k)
        if (!directed.insert({tr[k], tr[(k + 1) % 3]}).second)
          problems.push_back("directed edge " + std::to_string(tr[k]) + "->" + std::to_string(tr[(k + 1) % 3]) + " used twice");
    }
    if (points_only) {
      // Nothing lost: a vertex in no triangle is a duplicate of one in a triangle.
      std::vector<bool> used(P.size(), false), boundary(P.size(), false);
      for (const auto& tr : ele.triangles)
        for (std::size_t k = 0; k < 3; ++k) {
          used[tr[k]] = true;
          if (directed.count({tr[(k + 1) % 3], tr[k]}) == 0) boundary[tr[k]] = boundary[tr[(k + 1) % 3]] = true;
        }
      std::set<std::pair<double, double>> in_triangles;
      for (std::size_t i = 0; i < P.size(); ++i)
        if (used[i]) in_triangles.insert({P[i].x, P[i].y});
      for (std::size_t i = 0; i < P.size(); ++i)
        if (!used[i] && !ele.triangles.empty() && in_triangles.count({P[i].x, P[i].y}) == 0)
          problems.push_back("vertex " + std::to_string(i) + " is in no triangle and no duplicate of one that is");
      if (out.has_point_markers) {
        std::size_t wrong = 0;
        for (std::size_t i = 0; i < P.size() && i < in.points.size(); ++i) {
          const int own = in.has_point_markers ? in.point_markers[i] : 0;
          const int expected = own != 0 ? own : (boundary[i] ? 1 : 0);
          if (out.point_markers[i] != expected && wrong++ < 5)
            problems.push_back("vertex " + std::to_string(i) + " has marker " + std::to_string(out.point_markers[i]) +
                               ", expected " + std::to_string(expected));
        }
        if (wrong > 5) problems.push_back(std::to_string(wrong) + " vertices with a wrong marker in all");
      }
    }
    // Constrained edges must be triangle edges.
    std::map<std::uint32_t, std::vector<std::uint32_t>> adj;
    for (const auto& e : segs.segments) {
      if (directed.count({e.a, e.b}) == 0 && directed.count({e.b, e.a}) == 0)
        problems.push_back("written segment " + std::to_string(e.a) + "-" + std::to_string(e.b) + " is not a triangle edge");
      adj[e.a].push_back(e.b);
      adj[e.b].push_back(e.a);
    }
    for (std::size_t s = 0; s < in.segments.size(); ++s) {
      const std::uint32_t a = in.segments[s].a, b = in.segments[s].b;
      if (in.points[a] == in.points[b]) continue;
      // Breadth-first search over constrained edges whose vertices are near the segment.
      std::map<std::uint32_t, bool> seen{{a, true}};
      std::queue<std::uint32_t> todo;
      todo.push(a);
      bool found = false;
      while (!todo.empty() && !found) {
        const std::uint32_t u = todo.front();
        todo.pop();
        for (const std::uint32_t w : adj[u]) {
          if (seen.count(w) != 0 || ulps_from_line(P[w], in.points[a], in.points[b]) > 4.0) continue;
          if (w == b) found = true;
          seen[w] = true;
          todo.push(w);
        }
      }
      if (!found) {
        // Say how far the nearest path strays (a search without the distance limit).
        std::map<std::uint32_t, std::uint32_t> parent{{a, a}};
        std::queue<std::uint32_t> all;
        all.push(a);
        while (!all.empty()) {
          const std::uint32_t u = all.front();
          all.pop();
          for (const std::uint32_t w : adj[u])
            if (parent.emplace(w, u).second) all.push(w);
        }
        std::string detail = "no path at all";
        if (parent.count(b) != 0) {
          double worst = 0.0;
          for (std::uint32_t u = b; u != a; u = parent[u]) worst = std::max(worst, ulps_from_line(P[u], in.points[a], in.points[b]));
          detail = "the nearest path strays " + std::to_string(worst) + " ulps";
        }
        problems.push_back("input segment " + std::to_string(s) + " is not a chain of written constrained edges within 4 ulps (" +
                           detail + ")");
      }
    }
    std::printf("%zu triangles, %zu vertices, %zu constrained edges checked\n", ele.triangles.size(), P.size(),
                segs.segments.size());
  } catch (const std::exception& e) {
    problems.push_back(e.what());
  }
  for (std::size_t i = 0; i < problems.size() && i < 20; ++i) std::fprintf(stderr, "check_written_mesh: %s\n", problems[i].c_str());
  return problems.empty() ? 0 : 1;
}
