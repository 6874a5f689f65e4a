#include "predicate_cases.hpp"

#include <gq/kernel/error.hpp>
#include <gq/predicates.hpp>

#include <cerrno>
#include <cmath>
#include <cstdlib>
#include <istream>
#include <sstream>

namespace gq::tools {

namespace {

std::size_t arity(const std::string& name) {
  if (name == "orient2d") return 6;
  if (name == "incircle") return 8;
  if (name == "orient3d") return 12;
  if (name == "insphere") return 15;
  return 0;
}

std::string trim(const std::string& s) {
  const auto b = s.find_first_not_of(" \t\r");
  if (b == std::string::npos) return {};
  const auto e = s.find_last_not_of(" \t\r");
  return s.substr(b, e - b + 1);
}

double parse_number(const std::string& tok, const std::string& source, std::size_t line, std::size_t index) {
  const std::string item = "coordinate " + std::to_string(index + 1);
  errno = 0;
  char* end = nullptr;
  const double v = std::strtod(tok.c_str(), &end);
  if (end == tok.c_str() || *end != '\0') throw InputError(source, line, item, "not a number: '" + tok + "'");
  if (!std::isfinite(v)) throw InputError(source, line, item, "coordinate is not finite: '" + tok + "'");
  if (errno == ERANGE && v != 0.0 && std::fabs(v) >= 1.0)
    throw InputError(source, line, item, "coordinate overflows a double: '" + tok + "'");
  return v;  // underflow to a subnormal or zero is the correctly rounded value
}

}  // namespace

std::vector<PredicateCase> read_predicate_cases(std::istream& in, const std::string& source) {
  std::vector<PredicateCase> cases;
  std::string raw;
  std::size_t line = 0;
  while (std::getline(in, raw)) {
    ++line;
    PredicateCase c;
    c.line = line;
    std::string body = raw;
    if (const auto hash = raw.find('#'); hash != std::string::npos) {
      body = raw.substr(0, hash);
      c.comment = trim(raw.substr(hash + 1));
    }
    std::istringstream fields(body);
    if (!(fields >> c.name)) continue;
    const std::size_t n = arity(c.name);
    if (n == 0)
      throw InputError(source, line, c.name, "unknown predicate (expected orient2d, incircle, orient3d or insphere)");
    std::string tok;
    while (fields >> tok) {
      if (c.coords.size() == n) throw InputError(source, line, c.name, "more than " + std::to_string(n) + " coordinates");
      c.coords.push_back(parse_number(tok, source, line, c.coords.size()));
    }
    if (c.coords.size() != n)
      throw InputError(source, line, c.name,
                       "expected " + std::to_string(n) + " coordinates, found " + std::to_string(c.coords.size()));
    cases.push_back(std::move(c));
  }
  if (in.bad()) throw InputError(source, line, "", "read error");
  return cases;
}

int exact_sign(const PredicateCase& c) {
  const double* p = c.coords.data();
  if (c.name == "orient2d") return orient2d(p, p + 2, p + 4);
  if (c.name == "incircle") return incircle(p, p + 2, p + 4, p + 6);
  if (c.name == "orient3d") return orient3d(p, p + 3, p + 6, p + 9);
  return insphere(p, p + 3, p + 6, p + 9, p + 12);
}

namespace {
int sgn(double x) { return (x > 0.0) - (x < 0.0); }
}  // namespace

int naive_sign(const PredicateCase& c) {
  const double* p = c.coords.data();
  if (c.name == "orient2d") {
    return sgn((p[0] - p[4]) * (p[3] - p[5]) - (p[1] - p[5]) * (p[2] - p[4]));
  }
  if (c.name == "incircle") {
    double m[3][3];
    for (int i = 0; i < 3; ++i) {
      const double dx = p[2 * i] - p[6], dy = p[2 * i + 1] - p[7];
      m[i][0] = dx;
      m[i][1] = dy;
      m[i][2] = dx * dx + dy * dy;
    }
    return sgn(m[0][0] * (m[1][1] * m[2][2] - m[1][2] * m[2][1]) - m[0][1] * (m[1][0] * m[2][2] - m[1][2] * m[2][0]) +
               m[0][2] * (m[1][0] * m[2][1] - m[1][1] * m[2][0]));
  }
  if (c.name == "orient3d") {
    double m[3][3];
    for (int i = 0; i < 3; ++i)
      for (int j = 0; j < 3; ++j) m[i][j] = p[3 * i + j] - p[9 + j];
    return sgn(m[0][0] * (m[1][1] * m[2][2] - m[1][2] * m[2][1]) - m[0][1] * (m[1][0] * m[2][2] - m[1][2] * m[2][0]) +
               m[0][2] * (m[1][0] * m[2][1] - m[1][1] * m[2][0]));
  }
  double m[4][4];
  for (int i = 0; i < 4; ++i) {
    double lift = 0.0;
    for (int j = 0; j < 3; ++j) {
      m[i][j] = p[3 * i + j] - p[12 + j];
      lift += m[i][j] * m[i][j];
    }
    m[i][3] = lift;
  }
  double det = 0.0;
  for (int col = 0; col < 4; ++col) {
    double minor[3][3];
    for (int r = 1; r < 4; ++r)
      for (int c2 = 0, k = 0; c2 < 4; ++c2)
        if (c2 != col) minor[r - 1][k++] = m[r][c2];
    const double d3 = minor[0][0] * (minor[1][1] * minor[2][2] - minor[1][2] * minor[2][1]) -
                      minor[0][1] * (minor[1][0] * minor[2][2] - minor[1][2] * minor[2][0]) +
                      minor[0][2] * (minor[1][0] * minor[2][1] - minor[1][1] * minor[2][0]);
    det += (col % 2 == 0 ? 1.0 : -1.0) * m[0][col] * d3;
  }
  return sgn(det);
}

}  // namespace gq::tools
