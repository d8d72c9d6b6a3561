#!/usr/bin/env bash
# Does the sync's ± cover the true error (issue 27)? Over many seeds and both robot-log styles,
# `replay sync --check-against truth.json` on demo halves: per half the worst robot and how many
# robots the ± covered, then per style the worst robot of all and the share covered.
# Usage: bench/pipeline/sync_coverage.sh [BUILD_DIR=build] [MINUTES=5]
#        (SEEDS="3 4 5 6 8 9 10 11 12 13" STYLES="2015 2019" GC_LOG=auto|java|gc3 in the
#        environment; auto: the Java program's whole-second log for 2015, GameController 3 for 2019)
set -euo pipefail
build="$(cd "${1:-build}" && pwd)"
minutes="${2:-5}"
seeds="${SEEDS:-3 4 5 6 8 9 10 11 12 13}"
styles="${STYLES:-2015 2019}"
gclog="${GC_LOG:-auto}"
replay="$build/replay/replay"
work="$(mktemp -d /tmp/kicklab-sync-coverage.XXXXXX)"
trap 'rm -rf "$work"' EXIT
for style in $styles; do
  covered=0 total=0 worst=0
  for seed in $seeds; do
    dir="$work/$style-$seed"
    "$replay" demo --out "$dir" --home rc15 --minutes "$minutes" --size 160x96 --log-style "$style" \
      --seed "$seed" --gc-log "$gclog" >/dev/null 2>&1
    "$replay" import "$dir/rc15-demo-half1" --db "$dir/k.db" --quiet >/dev/null
    line=$("$replay" sync --db "$dir/k.db" --check-against "$dir/rc15-demo-half1/truth.json" \
      2>/dev/null | tail -1)
    echo "style $style seed $seed: $line"
    read -r c t w < <(echo "$line" | sed -E 's/.* for ([0-9]+) of ([0-9]+) robot logs.*worst error ([0-9.]+) ms/\1 \2 \3/')
    covered=$((covered + c)) total=$((total + t))
    worst=$(echo "$w $worst" | awk '{print ($1 > $2) ? $1 : $2}')
    rm -rf "$dir"
  done
  echo "style $style, GameController log $gclog, $minutes-minute halves, seeds $seeds: ± covered $covered of $total robot logs; worst robot $worst ms"
done
