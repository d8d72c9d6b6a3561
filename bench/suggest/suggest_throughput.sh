#!/usr/bin/env bash
# `replay suggest` throughput (issue 16): events per second on synthetic halves, against `cat`
# of the same robot logs and GameController logs as the baseline (the machine's read speed).
# Usage: bench/suggest/suggest_throughput.sh [BUILD_DIR] [MINUTES] [SEED]
set -euo pipefail
build="${1:-build}"
minutes="${2:-10}"
seed="${3:-1}"
replay="$build/replay/replay"
work="$(mktemp -d /tmp/kicklab-suggest-bench.XXXXXX)"
trap 'rm -rf "$work"' EXIT
"$replay" demo --out "$work/games" --minutes "$minutes" --seed "$seed" --size 320x180 >/dev/null 2>&1
for g in "$work"/games/*/; do "$replay" import "$g" --db "$work/k.db" --quiet >/dev/null; done
cat "$work"/games/*/game_logs/*/game.log "$work"/games/*/gc_logs/* >/dev/null  # warm the cache
now() { date +%s.%N; }
t0=$(now); cat "$work"/games/*/game_logs/*/game.log "$work"/games/*/gc_logs/* >/dev/null; t1=$(now)
line=$("$replay" suggest --db "$work/k.db" --quiet); t2=$(now)
events=$(echo "$line" | awk '{print $2}')
"$replay" suggest --db "$work/k.db" --quiet >/dev/null; t3=$(now)
bytes=$(cat "$work"/games/*/game_logs/*/game.log | wc -c)
awk -v e="$events" -v t0="$t0" -v t1="$t1" -v t2="$t2" -v t3="$t3" -v b="$bytes" -v m="$minutes" 'BEGIN {
  c = t1 - t0; s = t2 - t1; r = t3 - t2;
  printf "%d-minute halves x2: %d kick events, %.1f MB of robot logs\n", m, e, b / 1e6;
  printf "cat (baseline)      %.3f s\n", c;
  printf "suggest (first)     %.3f s  %.0f events/s\n", s, e / s;
  printf "suggest (rerun)     %.3f s  %.0f events/s (nothing changes: no write)\n", r, e / r;
}'
