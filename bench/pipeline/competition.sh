#!/usr/bin/env bash
# A whole competition (issue 28): a folder of HALVES demo halves (copies of the halves of one
# demo seed under distinct game names, as a team's archive of a tournament), then `replay
# import` and `replay run --events decisions` on it, each beside its baseline measured in this
# script: `cat` of every file of the folder (import) and the core benchmark's decisions per
# second and core on the states of one of the halves (run; BM_DecideMidfield, one fixed state,
# for reference); for import also its robot logs alone beside `cat` of them, and ffmpeg reading
# every video packet. Wall time, CPU time and max RSS from /usr/bin/time.
# Usage: bench/pipeline/competition.sh [BUILD_DIR=build] [HALVES=40] [MINUTES=10] [THREADS=0]
set -euo pipefail
build="$(cd "${1:-build}" && pwd)"
halves="${2:-40}"
minutes="${3:-10}"
threads="${4:-0}"
replay="$build/replay/replay"
work="$(mktemp -d "${TMPDIR:-/tmp}/kicklab-competition.XXXXXX")"
trap 'rm -rf "$work"' EXIT

"$replay" demo --out "$work/demo" --minutes "$minutes" --seed 1 --size 320x180 >/dev/null 2>&1
mkdir "$work/competition"
i=0
while [ "$i" -lt "$halves" ]; do
  for half in "$work"/demo/*/; do
    [ "$i" -lt "$halves" ] || break
    name="$(basename "$half")"
    cp -r "$half" "$work/competition/game$((i / 2))-${name}"
    i=$((i + 1))
  done
done
files=$(find "$work/competition" -type f | wc -l)
bytes=$(du -sb "$work/competition" | cut -f1)
logs=$(find "$work/competition" -name game.log | wc -l)
echo "folder: $halves halves of $minutes minutes, $logs robot logs, $files files, $((bytes / 1000000)) MB"

timed() {  # LABEL CMD...: prints LABEL wall / cpu / max RSS
  local label="$1"; shift
  /usr/bin/time -f "%e %U %S %M" -o "$work/time" "$@" >"$work/out" 2>"$work/err" || {
    cat "$work/err" >&2; return 1; }
  read -r wall user sys rss < "$work/time"
  printf '%-34s wall %6.2f s  cpu %6.2f s  max RSS %5d MB\n' "$label" "$wall" \
    "$(echo "$user + $sys" | bc -l)" $((rss / 1024))
}
# The folder was just written: let writeback finish, warm the page cache, then the best of three
# `cat` runs (the first after a copy can be twice as slow as the rest).
sync
find "$work/competition" -type f -exec cat {} + >/dev/null
best_cat() {  # LABEL DIR NAME-PATTERN: the fastest of three `cat` runs of those files
  local label="$1" dir="$2" pattern="$3" best="" line
  wall() { sed -E 's/.* wall +([0-9.]+) s.*/\1/' <<<"$1"; }
  for _ in 1 2 3; do
    # To /dev/null: timed() keeps a command's stdout in a file, and writing 1.3 GB there would
    # be timed too.
    line="$(timed "$label" sh -c 'find "$1" -type f -name "$2" -exec cat {} + >/dev/null' sh \
      "$dir" "$pattern")"
    if [ -z "$best" ] || awk -v a="$(wall "$line")" -v b="$(wall "$best")" 'BEGIN { exit !(a < b) }'; then
      best="$line"
    fi
  done
  echo "$best"
}
best_cat "cat (every file, best of 3)" "$work/competition" '*'
timed "replay import --threads $threads" "$replay" import "$work/competition" --db "$work/k.db" \
  --threads "$threads" -q
# Where import's time goes: the robot logs alone (the same folder without its videos, hard
# links), and the least libav needs to read every video packet (ffmpeg copying each video's
# stream to nowhere, one file after another: CPU time is the figure to compare).
cp -al "$work/competition" "$work/logs-only"
rm -rf "$work"/logs-only/*/videos
timed "replay import, robot logs only" "$replay" import "$work/logs-only" --db "$work/logs.db" \
  --threads "$threads" -q
best_cat "cat (robot logs only, best of 3)" "$work/logs-only" game.log
timed "ffmpeg -c copy of every video" find "$work/competition" -name '*.mp4' -exec \
  ffmpeg -v error -nostdin -i {} -map 0:v -c copy -f null - \;
timed "replay run --events decisions" "$replay" run --db "$work/k.db" --events decisions \
  --threads "$threads"
grep "replayed states" "$work/out"
# The baseline on the same work: one half's decision states, decided by the core benchmark on one
# thread (BM_DecideLoggedStates), beside the pipeline on that half on one thread.
first="$(basename "$(ls -d "$work"/competition/*/ | head -1)")"
timed "replay run, one half, 1 thread" "$replay" run --db "$work/k.db" --events decisions \
  --game "$first" --threads 1 --out "$work/states.csv" -q
grep "replayed states" "$work/out"
KICKLAB_BENCH_STATES="$work/states.csv" "$build/bench/core/kicklab_core_bench" \
  --benchmark_filter='BM_DecideMidfield|BM_DecideLoggedStates' --benchmark_min_time=2 2>/dev/null |
  grep BM_ || true
