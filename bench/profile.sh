#!/bin/sh
# Where gqmesh's time goes in one cell of the predicate benchmark: samples gq_bench_predicates with
# perf (software clock, so it also works in VMs without hardware counters) while it times only
# gqmesh, and prints the hottest functions.
#
#   bench/profile.sh BUILD_DIR PRED CATEGORY [IMPL]
#   bench/profile.sh build-bench insphere exactly          # gqmesh on exactly degenerate input
#   bench/profile.sh build-bench orient2d subnormal cgal   # CGAL on subnormal input
#
# CATEGORY is a substring of a row label ("random", "near", "exactly", "extreme scales", "mixed
# exponents", "uniform", "subnormal", "per-point", "huge"). The untimed set-up (input generation,
# the sign-agreement pass) is in the profile too, at a few percent.
set -eu
build=${1:?build dir}
pred=${2:?predicate}
category=${3:?category}
impl=${4:-gq}
bench="$build/bench/gq_bench_predicates"
data=$(mktemp /tmp/gq_bench_perf.XXXXXX)
trap 'rm -f "$data"' EXIT
perf record -q -e cpu-clock -F 4000 -o "$data" "$bench" --pred "$pred" --category "$category" \
  --impl "$impl" --reps 15 >/dev/null 2>&1
perf report -i "$data" --no-children --stdio --sort dso,symbol 2>/dev/null |
  grep -E '^ +[0-9]' | head -"${GQ_PROFILE_TOP:-12}" | cut -c1-160 | sed 's/ *$//'
