#!/usr/bin/env bash
# cli_bench.sh: the file-to-file benchmark. Times `gqmesh FILE.node` against the CGAL program
# `gq_cgal_triangulate_node FILE.node` (Delaunay_triangulation_2<Epick>, bench/cgal_triangulate_node.cpp):
# both read the Triangle .node file and write FILE.1.node and FILE.1.ele. Each program runs R times
# (default 3, the two alternating) under /usr/bin/time -v; the table gives the minimum elapsed (wall clock) time and the
# largest peak RSS ("Maximum resident set size") of the runs, the ratios gqmesh/CGAL, and whether the
# two .1.ele files hold the same triangles.
#
#   bench/cli_bench.sh [--build DIR] [--gqmesh PATH] [--runs R] [--n N] [--keep] [FILE.node]
#
#   --build DIR    build directory with bench/gq_cgal_triangulate_node and bench/gq_bench_cdt
#                  (default: build-cdt-bench, then build-bench, relative to the repository)
#   --gqmesh PATH  the gqmesh executable (default: build-bench/tools/gqmesh, then DIR/tools/gqmesh)
#   --runs R       runs per program (default 3)
#   --n N          without FILE: the number of uniform random points to generate (default 1000000,
#                  written with `gq_bench_cdt --write-node`)
#   --keep         keep the scratch directory (input copies and outputs) and print its path
# When gqmesh cannot triangulate a .node file yet (it exits non-zero or writes no .1.ele for a
# four-point file), the script says so and measures the CGAL program alone.
# Targets (from the issue): gqmesh time <= 0.6x the CGAL program's, gqmesh peak RSS <= 130 MB.
set -euo pipefail

repo=$(cd "$(dirname "$0")/.." && pwd)
build="" gqmesh="" runs=3 n=1000000 keep=0 input=""
while [ $# -gt 0 ]; do
  case "$1" in
    --build) build=$2; shift 2 ;;
    --gqmesh) gqmesh=$2; shift 2 ;;
    --runs) runs=$2; shift 2 ;;
    --n) n=$2; shift 2 ;;
    --keep) keep=1; shift ;;
    -h|--help) sed -n '2,21p' "$0"; exit 0 ;;
    -*) echo "cli_bench.sh: unknown option '$1' (see --help)" >&2; exit 2 ;;
    *) input=$1; shift ;;
  esac
done

# Absolute paths: the programs run from scratch directories.
if [ -n "$build" ]; then build=$(cd "$build" && pwd); fi
if [ -n "$gqmesh" ]; then gqmesh=$(cd "$(dirname "$gqmesh")" && pwd)/$(basename "$gqmesh"); fi
if [ -z "$build" ]; then
  for d in "$repo/build-cdt-bench" "$repo/build-bench"; do
    if [ -x "$d/bench/gq_cgal_triangulate_node" ]; then build=$d; break; fi
  done
fi
cgal=${build:+$build/bench/gq_cgal_triangulate_node}
if [ -z "$cgal" ] || [ ! -x "$cgal" ]; then
  echo "cli_bench.sh: gq_cgal_triangulate_node not found (build it: cmake --build DIR --target gq_cgal_triangulate_node; it needs CGAL)" >&2
  exit 1
fi
if [ -z "$gqmesh" ]; then
  for g in "$repo/build-bench/tools/gqmesh" "$build/tools/gqmesh"; do
    if [ -x "$g" ]; then gqmesh=$g; break; fi
  done
fi
if [ ! -x /usr/bin/time ]; then
  echo "cli_bench.sh: /usr/bin/time is missing (Debian package 'time')" >&2
  exit 1
fi

scratch=$(mktemp -d "${TMPDIR:-/tmp}/gq-cli-bench.XXXXXX")
if [ "$keep" -eq 0 ]; then trap 'rm -rf "$scratch"' EXIT; fi

if [ -z "$input" ]; then
  input=$scratch/uniform.node
  "$build/bench/gq_bench_cdt" --write-node "$input" --n "$n" >&2
fi
if [ ! -r "$input" ]; then echo "cli_bench.sh: cannot read $input" >&2; exit 1; fi
npoints=$(awk '!/^[[:space:]]*(#|$)/ {print $1; exit}' "$input")

# Can gqmesh triangulate a .node file?
gq_ok=0 gq_why=""
if [ -z "$gqmesh" ]; then
  gq_why="no gqmesh executable found (looked in build-bench/tools and $build/tools)"
else
  mkdir -p "$scratch/probe"
  printf '4 2 0 0\n1 0 0\n2 1 0\n3 1 1\n4 0 1\n' > "$scratch/probe/square.node"
  if (cd "$scratch/probe" && "$gqmesh" square.node) > "$scratch/probe/log" 2>&1 && [ -s "$scratch/probe/square.1.ele" ]; then
    gq_ok=1
  else
    gq_why="$gqmesh cannot triangulate a .node file yet ($(head -c 200 "$scratch/probe/log" | tr '\n' ' '))"
  fi
fi

# The programs' runs alternate (CGAL run 1, gqmesh run 1, CGAL run 2, ...), so that a slow spell of
# the machine hits both alike. Per program NAME: best[NAME] (s), peak[NAME] (kB), stat[NAME].
declare -A best peak stat
prepare() {  # prepare NAME: a private copy of the input
  local dir=$scratch/$1
  mkdir -p "$dir"
  ln -f "$input" "$dir/in.node" 2>/dev/null || cp "$input" "$dir/in.node"
  cat "$dir/in.node" > /dev/null  # warm the page cache for every run alike
  best[$1]="" peak[$1]=0 stat[$1]=ok
}
run_once() {  # run_once NAME EXE R
  local name=$1 exe=$2 r=$3 dir=$scratch/$1 elapsed kb s
  rm -f "$dir/in.1.node" "$dir/in.1.ele"
  if ! (cd "$dir" && /usr/bin/time -v "$exe" in.node) > "$dir/out.$r" 2> "$dir/time.$r"; then
    stat[$name]="failed (exit status, see $dir/time.$r)"
  fi
  elapsed=$(sed -n 's/^[[:space:]]*Elapsed (wall clock) time (h:mm:ss or m:ss): //p' "$dir/time.$r")
  kb=$(sed -n 's/^[[:space:]]*Maximum resident set size (kbytes): //p' "$dir/time.$r")
  # h:mm:ss or m:ss(.xx) -> seconds
  s=$(awk -F: '{ t = 0; for (i = 1; i <= NF; i++) t = t * 60 + $i; printf "%.2f", t }' <<< "$elapsed")
  echo "cli_bench.sh: $name run $r: ${s} s, ${kb} kB" >&2
  if [ -z "${best[$name]}" ] || awk -v a="$s" -v b="${best[$name]}" 'BEGIN { exit !(a < b) }'; then best[$name]=$s; fi
  if [ "${kb:-0}" -gt "${peak[$name]}" ]; then peak[$name]=$kb; fi
}
triangles_of() {  # triangles_of NAME: the .1.ele's triangle count, or "-" (and the status says so)
  local dir=$scratch/$1
  if [ -s "$dir/in.1.ele" ]; then
    awk '!/^[[:space:]]*(#|$)/ {print $1; exit}' "$dir/in.1.ele"
  else
    echo "-"
  fi
}

# The triangles of a .ele file, each rotated to start at its smallest vertex, sorted.
canonical_ele() {
  awk 'NR > 1 && !/^[[:space:]]*(#|$)/ {
         a = $2; b = $3; c = $4
         if (b < a && b < c) print b, c, a; else if (c < a && c < b) print c, a, b; else print a, b, c
       }' "$1" | LC_ALL=C sort
}

prepare cgal
[ "$gq_ok" -eq 1 ] && prepare gqmesh
for ((r = 1; r <= runs; r++)); do
  run_once cgal "$cgal" "$r"
  [ "$gq_ok" -eq 1 ] && run_once gqmesh "$gqmesh" "$r"
done
cgal_s=${best[cgal]} cgal_kb=${peak[cgal]} cgal_tris=$(triangles_of cgal) cgal_status=${stat[cgal]}
[ "$cgal_tris" = "-" ] && cgal_status="no .1.ele written"
if [ "$gq_ok" -eq 1 ]; then
  gq_s=${best[gqmesh]} gq_kb=${peak[gqmesh]} gq_tris=$(triangles_of gqmesh) gq_status=${stat[gqmesh]}
  [ "$gq_tris" = "-" ] && gq_status="no .1.ele written"
  same="-"
  if [ "$gq_status" = ok ] && [ "$cgal_status" = ok ]; then
    if cmp -s <(canonical_ele "$scratch/cgal/in.1.ele") <(canonical_ele "$scratch/gqmesh/in.1.ele"); then
      same=identical
    else
      same=differ
    fi
  fi
fi

mb() { awk -v k="$1" 'BEGIN { printf "%.1f", k * 1024 / 1e6 }'; }
ratio() { awk -v a="$1" -v b="$2" 'BEGIN { if (b > 0) printf "%.2f", a / b; else print "n/a" }'; }

echo "## gqmesh file-to-file benchmark (bench/cli_bench.sh)"
echo
echo "- date: $(date -u '+%Y-%m-%d %H:%M UTC')"
echo "- machine: $(sed -n 's/^model name[[:space:]]*: //p' /proc/cpuinfo | head -1), $(nproc) cores"
echo "- input: $input ($npoints points$( [ "$input" = "$scratch/uniform.node" ] && echo ", uniform random, written by gq_bench_cdt --write-node"))"
echo "- each program run $runs times (alternating) under /usr/bin/time -v: minimum elapsed (wall clock) time, largest peak RSS; MB = 10^6 bytes"
echo
echo "| program | command | elapsed s | peak RSS MB | time / CGAL | RSS / CGAL | triangles | status |"
echo "|---|---|--:|--:|--:|--:|--:|---|"
echo "| CGAL Delaunay_triangulation_2<Epick> | gq_cgal_triangulate_node FILE.node | $cgal_s | $(mb "$cgal_kb") | 1.00 | 1.00 | $cgal_tris | $cgal_status |"
if [ "$gq_ok" -eq 1 ]; then
  echo "| gqmesh | gqmesh FILE.node | $gq_s | $(mb "$gq_kb") | $(ratio "$gq_s" "$cgal_s") | $(ratio "$gq_kb" "$cgal_kb") | $gq_tris | $gq_status |"
  echo
  echo "- triangles of the two .1.ele files (as sets): $same"
  echo
  echo "### Targets"
  echo
  t_ok=$(awk -v a="$gq_s" -v b="$cgal_s" 'BEGIN { print (a <= 0.6 * b) ? "PASS" : "FAIL" }')
  m_ok=$(awk -v k="$gq_kb" 'BEGIN { print (k * 1024 <= 130e6) ? "PASS" : "FAIL" }')
  echo "- $t_ok gqmesh time / CGAL program time = $(ratio "$gq_s" "$cgal_s") (target <= 0.6)"
  echo "- $m_ok gqmesh peak RSS = $(mb "$gq_kb") MB (target <= 130 MB)"
else
  echo "| gqmesh | gqmesh FILE.node | not measured yet | | | | | $gq_why |"
  echo
  echo "gqmesh is not measured yet: $gq_why"
fi
if [ "$keep" -eq 1 ]; then echo; echo "(scratch directory kept: $scratch)"; fi
