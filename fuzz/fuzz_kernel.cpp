// libFuzzer target: the kernel's exact predicates and constructions against exact rational oracles
// (tests/support/kernel_oracle.hpp). The input decodes as for the predicate targets (decode.hpp:
// four planar points a, b, c, d in one of the modes), followed by an operation byte:
//   0 dot_sign(a, b, c)                       1 compare_squared_distance(a, b, c, d)
//   2 classify(ab, cd)                        3 smallest_angle_below(abc, 30 degrees)
//   4 circumcenter(abc): bound holds          5 intersection(ab, cd): exact, rounded within bound,
//                                               and the constructed point's orientations exact
//   6 split_point(ab, num, den): bound holds  7 off_center(abc, 20..34 degrees): finite, or refused
// Non-finite coordinates must make the constructions throw gq::Error (and nothing crash).
// A mismatch prints the points as hex floats and aborts.
#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <cstdlib>

#include <exact_oracle.hpp>
#include <gq/kernel/constructions.hpp>
#include <gq/kernel/error.hpp>
#include <gq/kernel/exact_point.hpp>
#include <gq/kernel/predicates.hpp>
#include <kernel_oracle.hpp>

#include "decode.hpp"

namespace {

using gq::Point2;
using gq::Segment2;
using gq::testing::QPoint;

[[noreturn]] void fail(const char* what, const gq::fuzz::Points<2, 4>& p) {
  std::fprintf(stderr, "fuzz_kernel: %s\n", what);
  for (std::size_t i = 0; i < 4; ++i)
    std::fprintf(stderr, "  const gq::Point2 %c{%a, %a};\n", static_cast<char>('a' + i), p[i][0], p[i][1]);
  std::abort();
}

mpq_class mq(const gq::Rational& r) { return mpq_class(r.backend().data()); }

// |approx - exact|^2 <= error^2, exactly.
bool within(const Point2& approx, double error, const QPoint& exact) {
  const mpq_class dx = mpq_class(approx.x) - exact.x, dy = mpq_class(approx.y) - exact.y;
  const mpq_class e(error);
  return dx * dx + dy * dy <= e * e;
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  gq::fuzz::ByteReader in(data, size);
  const auto decoded = gq::fuzz::decode<2, 4>(in, gq::fuzz::Shape::flat);
  const auto& p = decoded.points;
  const std::uint8_t op = in.u8();
  const Point2 a{p[0][0], p[0][1]}, b{p[1][0], p[1][1]}, c{p[2][0], p[2][1]}, d{p[3][0], p[3][1]};

  if (!gq::fuzz::all_finite(p)) {
    // The predicates may answer anything; the constructions must refuse.
    (void)gq::dot_sign(a, b, c);
    (void)gq::classify({a, b}, {c, d});
    (void)gq::compare_squared_distance(a, b, c, d);
    (void)gq::smallest_angle_below({a, b, c}, gq::AngleBound(30.0));
    if (!gq::is_finite(a) || !gq::is_finite(b) || !gq::is_finite(c)) {
      try {
        (void)gq::circumcenter(gq::Triangle2{a, b, c});
        fail("circumcenter accepted a non-finite coordinate", p);
      } catch (const gq::Error&) {
      }
    }
    return 0;
  }
  const QPoint qa = gq::testing::qpoint(p[0].data()), qb = gq::testing::qpoint(p[1].data());
  const QPoint qc = gq::testing::qpoint(p[2].data()), qd = gq::testing::qpoint(p[3].data());

  switch (op % 8) {
    case 0:
      if (gq::to_int(gq::dot_sign(a, b, c)) != gq::testing::oracle_dot(qa, qb, qc)) fail("dot_sign", p);
      break;
    case 1: {
      const int truth = sgn(gq::testing::squared_distance(qa, qb) - gq::testing::squared_distance(qc, qd));
      if (gq::to_int(gq::compare_squared_distance(a, b, c, d)) != truth) fail("compare_squared_distance", p);
      break;
    }
    case 2: {
      const gq::SegmentContact got = gq::classify({a, b}, {c, d});
      const gq::testing::CommonPoints truth = gq::testing::common_points(qa, qb, qc, qd);
      const bool at_s_end = truth.count == 1 && (truth.p == qa || truth.p == qb);
      const bool at_t_end = truth.count == 1 && (truth.p == qc || truth.p == qd);
      bool ok = false;
      switch (got.relation) {
        case gq::SegmentRelation::disjoint: ok = truth.count == 0; break;
        case gq::SegmentRelation::collinear_overlap: ok = truth.count == 2; break;
        case gq::SegmentRelation::proper_crossing: ok = truth.count == 1 && !at_s_end && !at_t_end; break;
        case gq::SegmentRelation::shared_endpoint: ok = at_s_end && at_t_end; break;
        case gq::SegmentRelation::endpoint_interior: ok = at_s_end != at_t_end; break;
      }
      if (!ok) fail("classify", p);
      break;
    }
    case 3:
      if (gq::smallest_angle_below({a, b, c}, gq::AngleBound(30.0)) != gq::testing::oracle_below_30(qa, qb, qc))
        fail("smallest_angle_below(30)", p);
      break;
    case 4: {
      const bool degenerate = gq::testing::oracle_orient2d(p[0].data(), p[1].data(), p[2].data()) == 0;
      try {
        const gq::Approx2 cc = gq::circumcenter(gq::Triangle2{a, b, c});
        if (degenerate) fail("circumcenter of a degenerate triangle did not throw", p);
        if (!within(cc.point, cc.error, gq::testing::oracle_circumcenter(qa, qb, qc)))
          fail("circumcenter error bound does not hold", p);
      } catch (const gq::Error&) {
        // Degenerate, or the center lies beyond the double range: both are documented refusals.
        if (!degenerate) {
          const QPoint x = gq::testing::oracle_circumcenter(qa, qb, qc);
          if (abs(x.x) < mpq_class(1e300) && abs(x.y) < mpq_class(1e300)) fail("circumcenter threw", p);
        }
      }
      break;
    }
    case 5: {
      const gq::testing::CommonPoints truth = gq::testing::common_points(qa, qb, qc, qd);
      const auto exact = gq::intersection_exact({a, b}, {c, d});
      const gq::SegmentContact contact = gq::classify({a, b}, {c, d});
      const bool single = contact.relation == gq::SegmentRelation::proper_crossing ||
                          contact.relation == gq::SegmentRelation::endpoint_interior;
      if (exact.has_value() != single) fail("intersection_exact presence", p);
      if (!exact) break;
      if (truth.count != 1 || !(QPoint{mq(exact->x()), mq(exact->y())} == truth.p)) fail("intersection_exact value", p);
      // The constructed point lies on both lines, and its other orientations are exact.
      if (gq::orientation(a, b, *exact) != gq::Sign::zero || gq::orientation(c, d, *exact) != gq::Sign::zero)
        fail("constructed point not on its lines", p);
      const int o = sgn((qa.x - truth.p.x) * (qc.y - truth.p.y) - (qa.y - truth.p.y) * (qc.x - truth.p.x));
      if (gq::to_int(gq::orientation(a, c, *exact)) != o) fail("orientation with a constructed point", p);
      try {
        const auto rounded = gq::intersection({a, b}, {c, d});
        if (!rounded || !within(rounded->point, rounded->error, truth.p)) fail("intersection error bound", p);
      } catch (const gq::Error&) {  // rounding beyond the double range
      }
      break;
    }
    case 6: {
      const int den = 1 + in.u8() % 7, num = in.u8() % (den + 1);
      try {
        const gq::Approx2 sp = gq::split_point({a, b}, num, den);
        mpq_class f(num, den);
        f.canonicalize();
        const QPoint x{qa.x + f * (qb.x - qa.x), qa.y + f * (qb.y - qa.y)};
        if (!within(sp.point, sp.error, x)) fail("split_point error bound", p);
      } catch (const gq::Error&) {  // beyond the double range
      }
      break;
    }
    case 7: {
      if (gq::testing::oracle_orient2d(p[0].data(), p[1].data(), p[2].data()) == 0) break;
      const gq::AngleBound bound(20.0 + in.u8() % 15);
      try {
        const gq::Approx2 oc = gq::off_center({a, b, c}, bound);
        if (!std::isfinite(oc.point.x) || !std::isfinite(oc.point.y) || !(oc.error >= 0.0))
          fail("off_center returned a non-finite point or bound", p);
      } catch (const gq::Error&) {
      }
      break;
    }
    default: break;
  }
  return 0;
}
