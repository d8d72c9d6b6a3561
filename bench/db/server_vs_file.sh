#!/usr/bin/env bash
# Issue 17's figures, SQLite file against a local PostgreSQL server, in one run on one machine:
# label commit p50/p99 (kicklab_db_bench, both in the same process), 8 writer processes x 1,000
# label changes, and `replay import` / `replay report` of the demo games on both backends.
# The server is started here with fsync on (durable, as a team's server would run), listening
# on a Unix socket only, and stopped at the end.
#
# usage: bench/db/server_vs_file.sh [BUILD_DIR] [MINUTES]   (default: build, 10-minute demo)
set -euo pipefail
root=$(cd "$(dirname "$0")/../.." && pwd)
build=$(cd "${1:-$root/build}" && pwd)
minutes=${2:-10}
replay="$build/replay/replay"
writer="$build/tests/db/kicklab_db_label_writer"
work=$(mktemp -d /tmp/kicklab-bench-XXXXXX)
pgdir="$work/pg"
trap '"$root/tests/pg/pg_test_server.sh" stop "$pgdir" >/dev/null 2>&1 || true; rm -rf "$work"' EXIT
chmod 755 "$work"

"$root/tests/pg/pg_test_server.sh" start "$pgdir" --durable
uri() { echo "postgresql:///$1?host=$pgdir&user=kicklab"; }
createdb() { psql -q "$(uri kicklab)" -c "CREATE DATABASE $1" >/dev/null; }
now() { date +%s.%N; }
elapsed() { awk -v a="$1" -v b="$(now)" 'BEGIN { printf "%.2f", b - a }'; }

echo "== label commit latency (file on $(df --output=source "$work" | tail -1), server on the same disk)"
createdb bench_labels
KICKLAB_BENCH_DIR="$work" KICKLAB_BENCH_PG="$(uri bench_labels)" \
  "$build/bench/db/kicklab_db_bench" --benchmark_filter='LabelChange|Fdatasync' \
  --benchmark_counters_tabular=true 2>/dev/null

echo "== 8 writer processes x 1000 label changes on one game"
"$replay" demo --out "$work/games" --minutes "$minutes" --seed 1 >/dev/null 2>&1
if [ -x "$writer" ]; then
  for backend in file server; do
    if [ "$backend" = file ]; then db="$work/writers.db"; else createdb writers; db=$(uri writers); fi
    "$replay" import "$work/games/GO15-demo-half1" --db "$db" -q >/dev/null
    for f in "$work"/games/GO15-demo-half1/game_logs/*/labels-truth.json; do  # stores the scheme
      "$replay" labels import "$f" --db "$db" --annotator truth >/dev/null 2>&1
    done
    start=$(now)
    for w in 0 1 2 3 4 5 6 7; do "$writer" "$db" "writer$w" 0 1 1000 0 default15 >/dev/null & done
    wait
    t=$(elapsed "$start")
    echo "$backend: 8000 label changes in ${t} s = $(awk -v t="$t" 'BEGIN { printf "%.0f", 8000 / t }') changes/s"
  done
else
  echo "(no $writer: build the tests to measure this)"
fi

echo "== replay import and replay report of the ${minutes}-minute demo games"
createdb demo
for backend in file server; do
  if [ "$backend" = file ]; then db="$work/demo.db"; else db=$(uri demo); fi
  start=$(now)
  "$replay" import "$work/games" --db "$db" -q >/dev/null
  ti=$(elapsed "$start")
  for f in "$work"/games/*/game_logs/*/labels-truth.json; do
    "$replay" labels import "$f" --db "$db" --annotator truth >/dev/null 2>&1
  done
  start=$(now)
  "$replay" report --db "$db" --format md --out "$work/report-$backend.md"
  tr=$(elapsed "$start")
  echo "$backend: import ${ti} s, report ${tr} s"
done
cmp "$work/report-file.md" "$work/report-server.md" && echo "reports equal"
start=$(now); cat "$work"/games/*/game_logs/*/game.log >/dev/null; echo "baseline: cat of the logs $(elapsed "$start") s"
