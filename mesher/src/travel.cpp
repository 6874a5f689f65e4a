// Travel: walk from a vertex toward a point along the sight line, triangle by triangle, until the
// triangle containing the point or the first constrained edge the sight line crosses at a point
// other than the edge's endpoints. A sight line through a vertex continues from that vertex.
#include <gq/kernel/error.hpp>
#include <gq/kernel/predicates.hpp>
#include <gq/mesher/triangulation.hpp>

#include <string>

#include "detail/triangulation_impl.hpp"

namespace gq {

using Impl = TriangulationImpl;

TravelResult Triangulation::travel(VertexId s0, const Point2& d) const {
  if (!is_live(s0) || vertex_corner_[s0] == no_index) throw Error("travel: source is not a vertex of a triangle");
  if (!is_finite(d)) throw InputError("<input>", 0, "travel destination", "non-finite coordinate (NaN or Inf)");
  TravelResult result;
  VertexId s = s0;
  std::size_t restarts = 0;
  for (;;) {
    if (++restarts > points_.size() + 2) throw Error("travel: did not terminate (internal error)");
    const PointRef2 ps = Impl::ref(*this, s);
    if (!ps.is_exact() && ps.plain() == d) {
      // The destination is the vertex: any real triangle at it.
      const CornerId start = vertex_corner_[s];
      CornerId c = start;
      do {
        if (is_real(Impl::tri(c))) {
          result.reached = true;
          result.triangle = Impl::tri(c);
          return result;
        }
        c = next(opp_[next(c)]);
      } while (c != start);
      throw Error("travel: vertex without a real triangle (internal error)");
    }
    // The wedge at s holding d.
    CornerId exit = no_index;
    VertexId through = no_index;
    {
      const CornerId start = vertex_corner_[s];
      CornerId c = start;
      do {
        const VertexId x = tv_[next(c)], y = tv_[prev(c)];
        if (x != infinite_vertex && y != infinite_vertex) {
          const Sign ox = orientation(ps, Impl::ref(*this, x), d), oy = orientation(ps, Impl::ref(*this, y), d);
          const bool in_wedge = ox != Sign::negative && oy != Sign::positive;
          if (in_wedge) {
            if (ox == Sign::zero && dot_sign(Impl::ref(*this, x), ps, d) == Sign::positive) {
              // Along the edge s - x: d before x (or at x) is in this triangle, else pass through x.
              if (compare_squared_distance(ps, d, ps, Impl::ref(*this, x)) != Sign::positive) {
                result.reached = true;
                result.triangle = Impl::tri(c);
                return result;
              }
              through = x;
              break;
            }
            if (oy == Sign::zero && dot_sign(Impl::ref(*this, y), ps, d) == Sign::positive) {
              if (compare_squared_distance(ps, d, ps, Impl::ref(*this, y)) != Sign::positive) {
                result.reached = true;
                result.triangle = Impl::tri(c);
                return result;
              }
              through = y;
              break;
            }
            if (ox == Sign::positive && oy == Sign::negative) {
              if (orientation(Impl::ref(*this, x), Impl::ref(*this, y), d) != Sign::negative) {
                result.reached = true;
                result.triangle = Impl::tri(c);
                return result;
              }
              exit = c;
              break;
            }
          }
        }
        c = next(opp_[next(c)]);
      } while (c != start);
    }
    if (through != no_index) {
      s = through;
      continue;
    }
    if (exit == no_index) {
      // No real wedge holds d: s is on the hull and d outside it, beyond one of the two hull edges
      // at s. Report that edge (from the inside): in the ghost triangle at s, the corner at infinity
      // faces the hull edge, and its opposite corner is in the real triangle.
      const CornerId start = vertex_corner_[s];
      CornerId c = start;
      do {
        for (CornerId k = 3 * Impl::tri(c); k < 3 * Impl::tri(c) + 3; ++k) {
          if (tv_[k] != infinite_vertex) continue;
          const CornerId inner = opp_[k];
          const PointRef2 x = Impl::ref(*this, tv_[next(inner)]);
          const PointRef2 y = Impl::ref(*this, tv_[prev(inner)]);
          if (orientation(x, y, d) == Sign::negative) {
            result.corner = inner;
            return result;
          }
        }
        c = next(opp_[next(c)]);
      } while (c != start);
      throw Error("travel: no wedge at the source (internal error)");
    }
    // Cross edges. c faces the edge x -> y with x right of s -> d and y left.
    CornerId c = exit;
    for (;;) {
      if (is_constrained(c)) {
        result.corner = c;
        return result;
      }
      const CornerId o = opp_[c];
      const VertexId z = tv_[o];
      if (z == infinite_vertex) {
        result.corner = c;  // leaving the triangulation through a hull edge
        return result;
      }
      const VertexId x = tv_[next(c)], y = tv_[prev(c)];
      // The triangle across is (z, y, x); d is beyond x -> y (left of y -> x), so it is inside the
      // closed triangle iff it is not right of z -> y nor of x -> z.
      if (orientation(Impl::ref(*this, z), Impl::ref(*this, y), d) != Sign::negative &&
          orientation(Impl::ref(*this, x), Impl::ref(*this, z), d) != Sign::negative) {
        result.reached = true;
        result.triangle = Impl::tri(o);
        return result;
      }
      const Sign oz = orientation(ps, d, Impl::ref(*this, z));
      if (oz == Sign::zero) {
        s = z;  // the sight line passes through z (d is beyond it)
        break;
      }
      c = oz == Sign::positive ? next(o) : prev(o);
    }
  }
}

}  // namespace gq
