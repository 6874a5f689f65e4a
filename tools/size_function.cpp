#include "size_function.hpp"

#include <gq/io/triangle_format.hpp>
#include <gq/kernel/error.hpp>
#include <gq/mesher/triangulation.hpp>

#include <charconv>
#include <cmath>
#include <cstddef>
#include <limits>
#include <memory>
#include <numbers>
#include <string_view>
#include <vector>

namespace gq::tools {

namespace {

// --- Expressions --------------------------------------------------------------------------------

// A compiled expression: nodes in postfix order, evaluated on a small stack.
struct Op {
  enum Kind { number, x, y, neg, add, sub, mul, div, pow, fn1, fn2 } kind;
  double value = 0.0;
  double (*f1)(double) = nullptr;
  double (*f2)(double, double) = nullptr;
};

class Parser {
 public:
  Parser(std::string_view text, std::string spec) : s_(text), spec_(std::move(spec)) {}

  std::vector<Op> parse() {
    expr();
    skip();
    if (i_ != s_.size()) fail("unexpected '" + std::string(1, s_[i_]) + "'");
    return std::move(out_);
  }

 private:
  [[noreturn]] void fail(const std::string& why) const {
    throw InputError(spec_, 0, "size expression", why + " at position " + std::to_string(i_ + 1));
  }
  void skip() {
    while (i_ < s_.size() && (s_[i_] == ' ' || s_[i_] == '\t')) ++i_;
  }
  bool eat(char c) {
    skip();
    if (i_ < s_.size() && s_[i_] == c) {
      ++i_;
      return true;
    }
    return false;
  }
  void expr() {
    term();
    for (;;) {
      if (eat('+')) {
        term();
        out_.push_back({Op::add});
      } else if (eat('-')) {
        term();
        out_.push_back({Op::sub});
      } else {
        return;
      }
    }
  }
  void term() {
    unary();
    for (;;) {
      if (eat('*')) {
        unary();
        out_.push_back({Op::mul});
      } else if (eat('/')) {
        unary();
        out_.push_back({Op::div});
      } else {
        return;
      }
    }
  }
  void unary() {
    if (eat('-')) {
      unary();
      out_.push_back({Op::neg});
    } else if (eat('+')) {
      unary();
    } else {
      power();
    }
  }
  void power() {
    primary();
    if (eat('^')) {
      unary();  // right-associative, and 2^-1 allowed
      out_.push_back({Op::pow});
    }
  }
  void primary() {
    skip();
    if (i_ >= s_.size()) fail("expression ends early");
    const char c = s_[i_];
    if (c == '(') {
      ++i_;
      expr();
      if (!eat(')')) fail("')' expected");
      return;
    }
    if ((c >= '0' && c <= '9') || c == '.') {
      double v = 0;
      const auto [end, ec] = std::from_chars(s_.data() + i_, s_.data() + s_.size(), v);
      if (ec != std::errc()) fail("bad number");
      i_ = static_cast<std::size_t>(end - s_.data());
      out_.push_back({Op::number, v});
      return;
    }
    std::size_t j = i_;
    while (j < s_.size() && ((s_[j] >= 'a' && s_[j] <= 'z') || (s_[j] >= 'A' && s_[j] <= 'Z') || s_[j] == '_')) ++j;
    if (j == i_) fail("unexpected '" + std::string(1, c) + "'");
    const std::string name(s_.substr(i_, j - i_));
    i_ = j;
    if (name == "x") return out_.push_back({Op::x});
    if (name == "y") return out_.push_back({Op::y});
    if (name == "pi") return out_.push_back({Op::number, std::numbers::pi});
    if (name == "e") return out_.push_back({Op::number, std::numbers::e});
    using F1 = double (*)(double);
    using F2 = double (*)(double, double);
    static const std::pair<const char*, F1> one[] = {
        {"sqrt", [](double v) { return std::sqrt(v); }}, {"abs", [](double v) { return std::fabs(v); }},
        {"exp", [](double v) { return std::exp(v); }},   {"log", [](double v) { return std::log(v); }},
        {"sin", [](double v) { return std::sin(v); }},   {"cos", [](double v) { return std::cos(v); }},
        {"tan", [](double v) { return std::tan(v); }},   {"floor", [](double v) { return std::floor(v); }},
        {"ceil", [](double v) { return std::ceil(v); }}};
    static const std::pair<const char*, F2> two[] = {{"min", [](double a, double b) { return std::fmin(a, b); }},
                                                     {"max", [](double a, double b) { return std::fmax(a, b); }},
                                                     {"pow", [](double a, double b) { return std::pow(a, b); }},
                                                     {"hypot", [](double a, double b) { return std::hypot(a, b); }}};
    for (const auto& [n, f] : one)
      if (name == n) {
        if (!eat('(')) fail("'(' expected after " + name);
        expr();
        if (!eat(')')) fail("')' expected");
        Op op{Op::fn1};
        op.f1 = f;
        return out_.push_back(op);
      }
    for (const auto& [n, f] : two)
      if (name == n) {
        if (!eat('(')) fail("'(' expected after " + name);
        expr();
        if (!eat(',')) fail("',' expected (" + name + " takes two arguments)");
        expr();
        if (!eat(')')) fail("')' expected");
        Op op{Op::fn2};
        op.f2 = f;
        return out_.push_back(op);
      }
    fail("unknown name '" + name + "'");
  }

  std::string_view s_;
  std::string spec_;
  std::size_t i_ = 0;
  std::vector<Op> out_;
};

double evaluate(const std::vector<Op>& ops, const Point2& p) {
  double stack[64];
  std::size_t n = 0;
  for (const Op& op : ops) {
    switch (op.kind) {
      case Op::number: stack[n++] = op.value; break;
      case Op::x: stack[n++] = p.x; break;
      case Op::y: stack[n++] = p.y; break;
      case Op::neg: stack[n - 1] = -stack[n - 1]; break;
      case Op::fn1: stack[n - 1] = op.f1(stack[n - 1]); break;
      default: {
        const double b = stack[--n], a = stack[n - 1];
        double r = 0;
        switch (op.kind) {
          case Op::add: r = a + b; break;
          case Op::sub: r = a - b; break;
          case Op::mul: r = a * b; break;
          case Op::div: r = a / b; break;
          case Op::pow: r = std::pow(a, b); break;
          default: r = op.f2(a, b); break;
        }
        stack[n - 1] = r;
      }
    }
  }
  return stack[0];
}

// The deepest stack the postfix program needs (so that evaluate's fixed stack suffices).
std::size_t stack_depth(const std::vector<Op>& ops) {
  std::size_t n = 0, most = 0;
  for (const Op& op : ops) {
    if (op.kind == Op::number || op.kind == Op::x || op.kind == Op::y) ++n;
    else if (op.kind != Op::neg && op.kind != Op::fn1) --n;
    most = std::max(most, n);
  }
  return most;
}

// --- Background meshes ----------------------------------------------------------------------------

struct Background {
  Triangulation tr;
  std::vector<double> size;  // per vertex of tr
  std::vector<Point2> points;
  std::vector<double> point_size;
};

double interpolate(const Background& bg, const Point2& p, VertexId& last) {
  if (bg.tr.real_triangle_count() > 0) {
    const TravelResult r = bg.tr.travel(last, p);
    if (r.reached) {
      const TriangleId t = r.triangle;
      const VertexId a = bg.tr.vertex(3 * t), b = bg.tr.vertex(3 * t + 1), c = bg.tr.vertex(3 * t + 2);
      last = a;
      const Point2 &pa = bg.tr.point(a), &pb = bg.tr.point(b), &pc = bg.tr.point(c);
      const double area = (pb.x - pa.x) * (pc.y - pa.y) - (pb.y - pa.y) * (pc.x - pa.x);
      const double wa = ((pb.x - p.x) * (pc.y - p.y) - (pb.y - p.y) * (pc.x - p.x)) / area;
      const double wb = ((pc.x - p.x) * (pa.y - p.y) - (pc.y - p.y) * (pa.x - p.x)) / area;
      const double wc = 1.0 - wa - wb;
      return wa * bg.size[a] + wb * bg.size[b] + wc * bg.size[c];
    }
  }
  // Outside the background mesh: the nearest vertex's size.
  double best = INFINITY, value = bg.point_size.empty() ? 0.0 : bg.point_size[0];
  for (std::size_t i = 0; i < bg.points.size(); ++i) {
    const double d = std::hypot(bg.points[i].x - p.x, bg.points[i].y - p.y);
    if (d < best) {
      best = d;
      value = bg.point_size[i];
    }
  }
  return value;
}

}  // namespace

std::function<double(const Point2&)> make_size_function(const std::string& spec) {
  if (spec.size() > 5 && spec.compare(spec.size() - 5, 5, ".node") == 0) {
    const io::PlanarInput in = io::read_node(spec);
    if (in.attributes_per_point < 1)
      throw InputError(spec, 0, "", "a background mesh needs the size as the first attribute of each vertex");
    auto bg = std::make_shared<Background>();
    bg->points = in.points;
    for (std::size_t i = 0; i < in.points.size(); ++i) {
      const double h = in.point_attributes[i * in.attributes_per_point];
      if (!(h > 0) || !std::isfinite(h))
        throw InputError(spec, i < in.point_lines.size() ? in.point_lines[i] : 0, "vertex " + std::to_string(i),
                         "the size must be finite and positive");
      bg->point_size.push_back(h);
    }
    if (bg->points.empty()) throw InputError(spec, 0, "", "the background mesh has no vertex");
    bg->tr = Triangulation::build(bg->points, {});
    bg->size.assign(bg->tr.vertex_count(), 0.0);
    for (std::size_t i = 0; i < bg->points.size(); ++i) bg->size[bg->tr.input_vertex(i)] = bg->point_size[i];
    // One walk cache per function object; the refinement calls it from one thread.
    auto last = std::make_shared<VertexId>(0);
    return [bg, last](const Point2& p) { return interpolate(*bg, p, *last); };
  }
  std::vector<Op> ops = Parser(spec, spec).parse();
  if (stack_depth(ops) > 64) throw InputError(spec, 0, "size expression", "too deeply nested");
  return [ops = std::move(ops)](const Point2& p) { return evaluate(ops, p); };
}

}  // namespace gq::tools
