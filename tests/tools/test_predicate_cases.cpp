// The predicate-case reader and sign functions behind `gqmesh predicates`: the bundled hard cases
// against the mpq oracle, the file format (exact numbers, comments, line numbers) and its errors.
#define BOOST_TEST_MODULE tools
#include <boost/test/unit_test.hpp>

#include <gq/kernel/error.hpp>

#include <exact_oracle.hpp>

#include <cfloat>
#include <cmath>
#include <fstream>
#include <map>
#include <sstream>
#include <string>
#include <vector>

#include "generators.hpp"
#include "predicate_cases.hpp"

namespace {

using gq::tools::PredicateCase;

int oracle_sign(const PredicateCase& c) {
  const double* p = c.coords.data();
  if (c.name == "orient2d") return gq::testing::oracle_orient2d(p, p + 2, p + 4);
  if (c.name == "incircle") return gq::testing::oracle_incircle(p, p + 2, p + 4, p + 6);
  if (c.name == "orient3d") return gq::testing::oracle_orient3d(p, p + 3, p + 6, p + 9);
  BOOST_TEST_REQUIRE(c.name == "insphere");
  return gq::testing::oracle_insphere(p, p + 3, p + 6, p + 9, p + 12);
}

std::vector<PredicateCase> parse(const std::string& text) {
  std::istringstream in(text);
  return gq::tools::read_predicate_cases(in, "cases.txt");
}

std::vector<PredicateCase> read_hard_cases() {
  std::ifstream in(GQ_HARD_CASES_FILE);
  BOOST_TEST_REQUIRE(in.good(), "cannot open " << GQ_HARD_CASES_FILE);
  return gq::tools::read_predicate_cases(in, GQ_HARD_CASES_FILE);
}

// Parsing `text` must throw gq::InputError for `line`, naming the source and the line.
void expect_input_error(const std::string& text, std::size_t line) {
  BOOST_TEST_CONTEXT("input: " << text) {
    try {
      parse(text);
      BOOST_ERROR("no error");
    } catch (const gq::InputError& e) {
      BOOST_TEST(e.source() == "cases.txt");
      BOOST_TEST(e.line() == line);
      BOOST_TEST(std::string(e.what()).find("cases.txt:" + std::to_string(line) + ":") != std::string::npos, e.what());
    }
  }
}

template <class P>
PredicateCase to_case(const typename P::Points& x) {
  PredicateCase c;
  c.name = std::string(P::name);
  c.coords.assign(x.begin(), x.end());
  return c;
}

}  // namespace

BOOST_AUTO_TEST_SUITE(hard_cases_file)

BOOST_AUTO_TEST_CASE(every_hard_case_has_the_oracle_sign) {
  const auto cases = read_hard_cases();
  BOOST_TEST_REQUIRE(!cases.empty());
  std::map<std::string, int> per_predicate;
  int naive_wrong = 0;
  for (const auto& c : cases) {
    ++per_predicate[c.name];
    const int truth = oracle_sign(c);
    BOOST_TEST(gq::tools::exact_sign(c) == truth, "line " << c.line << " (" << c.name << ", " << c.comment << ")");
    if (gq::tools::naive_sign(c) != truth) ++naive_wrong;
  }
  for (const char* name : {"orient2d", "incircle", "orient3d", "insphere"})
    BOOST_TEST(per_predicate[name] > 0, "no " << name << " case in " << GQ_HARD_CASES_FILE);
  BOOST_TEST_MESSAGE(cases.size() << " hard cases; plain double arithmetic gets " << naive_wrong << " wrong");
}

// Comments that state the sign ("...; exact +1") must state the oracle's.
BOOST_AUTO_TEST_CASE(stated_signs_in_comments_are_the_oracle_signs) {
  int stated = 0;
  for (const auto& c : read_hard_cases()) {
    const auto at = c.comment.rfind("exact ");
    if (at == std::string::npos) continue;
    const std::string word = c.comment.substr(at + 6, 2);
    const int sign = word == "+1" ? 1 : word == "-1" ? -1 : word == "+0" || word.substr(0, 1) == "0" ? 0 : 2;
    if (sign == 2) continue;
    ++stated;
    BOOST_TEST(sign == oracle_sign(c), "line " << c.line << ": " << c.comment);
  }
  BOOST_TEST_MESSAGE(stated << " comments state a sign");
}

BOOST_AUTO_TEST_SUITE_END()

BOOST_AUTO_TEST_SUITE(predicate_case_reader)

BOOST_AUTO_TEST_CASE(reads_hex_and_decimal_numbers_exactly) {
  const auto cases = parse("orient2d 0x1p-1074 0.1 -0x1.fffffffffffffp+1023 4.9e-324 0 -0\n");
  BOOST_TEST_REQUIRE(cases.size() == 1u);
  const auto& x = cases[0].coords;
  BOOST_TEST_REQUIRE(x.size() == 6u);
  BOOST_TEST(x[0] == 0x1p-1074);
  BOOST_TEST(x[1] == 0.1);
  BOOST_TEST(x[2] == -DBL_MAX);
  BOOST_TEST(x[3] == 0x1p-1074);
  BOOST_TEST(x[4] == 0.0);
  BOOST_TEST((x[5] == 0.0 && std::signbit(x[5])));
}

BOOST_AUTO_TEST_CASE(skips_comments_and_blank_lines_and_keeps_line_numbers) {
  const auto cases = parse("# header\n\n   \t\nincircle 1 0 0 1 -1 0 0 0   #  centre  \r\n"
                           "orient3d 0 0 0 1 0 0 0 1 0 0 0 -1\n# trailer");
  BOOST_TEST_REQUIRE(cases.size() == 2u);
  BOOST_TEST(cases[0].name == "incircle");
  BOOST_TEST(cases[0].line == 4u);
  BOOST_TEST(cases[0].comment == "centre");
  BOOST_TEST(cases[1].name == "orient3d");
  BOOST_TEST(cases[1].line == 5u);
  BOOST_TEST(cases[1].comment.empty());
  BOOST_TEST(parse("").empty());
}

BOOST_AUTO_TEST_CASE(rejects_bad_lines_naming_the_line) {
  const std::string ok = "orient2d 0 0 1 0 0 1\n";
  expect_input_error(ok + "orient4d 0 0 1 0 0 1\n", 2);
  expect_input_error(ok + ok + "orient3d 0 0 0 1 0 0 0 1 0 0 0\n", 3);
  expect_input_error("insphere 0 0 0 1 0 0 0 1 0 0 0 1 0 0 0 0\n", 1);
  expect_input_error(ok + "orient2d 0 0 1 0 0 1x\n", 2);
  expect_input_error(ok + "orient2d 0 0 1 0 0 --1\n", 2);
  expect_input_error(ok + "orient2d 0 0 nan 0 0 1\n", 2);
  expect_input_error(ok + "orient2d 0 0 -inf 0 0 1\n", 2);
  expect_input_error(ok + "orient2d 0 0 1e309 0 0 1\n", 2);
  expect_input_error(ok + "orient2d 0 0 0x1p1024 0 0 1\n", 2);
}

BOOST_AUTO_TEST_SUITE_END()

BOOST_AUTO_TEST_SUITE(case_signs)

// exact_sign dispatches to the right predicate with the points in the right order.
template <class P>
void exact_sign_is_the_oracle_sign() {
  gq::test::Rng rng(P::size);
  for (int i = 0; i < 2000; ++i) {
    const auto x = i % 2 == 0 ? gq::test::near_degenerate<P>(rng) : gq::test::degenerate_lattice<P>(rng);
    const PredicateCase c = to_case<P>(x);
    BOOST_TEST(gq::tools::exact_sign(c) == P::oracle(x), gq::test::describe<P>(x));
  }
}

// With coordinates in [-4, 4] every product and sum is exact in double, so the naive sign the tool
// prints beside the exact one must agree with the oracle: it uses the same sign conventions.
template <class P>
void naive_sign_is_exact_on_small_integers() {
  gq::test::Rng rng(P::size + 1);
  for (int i = 0; i < 2000; ++i) {
    typename P::Points x;
    for (double& v : x) v = static_cast<double>(rng.small(-4, 4));
    BOOST_TEST(gq::tools::naive_sign(to_case<P>(x)) == P::oracle(x), gq::test::describe<P>(x));
  }
}

BOOST_AUTO_TEST_CASE(exact_sign_matches_the_oracle) {
  exact_sign_is_the_oracle_sign<gq::test::Orient2d>();
  exact_sign_is_the_oracle_sign<gq::test::Incircle>();
  exact_sign_is_the_oracle_sign<gq::test::Orient3d>();
  exact_sign_is_the_oracle_sign<gq::test::Insphere>();
}

BOOST_AUTO_TEST_CASE(naive_sign_uses_the_same_conventions) {
  naive_sign_is_exact_on_small_integers<gq::test::Orient2d>();
  naive_sign_is_exact_on_small_integers<gq::test::Incircle>();
  naive_sign_is_exact_on_small_integers<gq::test::Orient3d>();
  naive_sign_is_exact_on_small_integers<gq::test::Insphere>();
}

BOOST_AUTO_TEST_SUITE_END()
