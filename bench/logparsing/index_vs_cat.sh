#!/usr/bin/env bash
# Index throughput on a >= 1 GB generated game.log against `cat LOG > /dev/null`, page cache warm,
# both timed in this script (best of 5: wall time, and user+sys CPU time, which is what counts
# when other jobs share the machine). The log is deleted afterwards.
# Usage: bench/logparsing/index_vs_cat.sh [BUILD_DIR=build] [FRAMES=330000] [TMPDIR]
set -euo pipefail
build="${1:-build}"
frames="${2:-330000}"
dir="$(mktemp -d "${3:-${TMPDIR:-/tmp}}/kicklab-index-bench.XXXXXX")"
log="$dir/game.log"
trap 'rm -rf "$dir"' EXIT

"$build/bench/logparsing/kicklab_loggen" "$log" "$frames" 3000
bytes=$(stat -c %s "$log")
cat "$log" > /dev/null  # warm the page cache

# best CMD...: prints "<best wall s> <best cpu s>" over 5 runs
best() {
  local bw="" bc=""
  for _ in 1 2 3 4 5; do
    local out w c
    out=$( { /usr/bin/time -f '%e %U %S' "$@" > /dev/null; } 2>&1 | tail -1)
    w=$(echo "$out" | awk '{print $1}')
    c=$(echo "$out" | awk '{print $2 + $3}')
    if [ -z "$bw" ] || [ "$(echo "$w < $bw" | bc -l)" = 1 ]; then bw=$w; fi
    if [ -z "$bc" ] || [ "$(echo "$c < $bc" | bc -l)" = 1 ]; then bc=$c; fi
  done
  echo "$bw $bc"
}
read -r cat_w cat_c < <(best cat "$log")
read -r idx_w idx_c < <(best "$build/bench/logparsing/kicklab_logindex" "$log")
"$build/bench/logparsing/kicklab_logindex" "$log"

mb=$(echo "$bytes / 1048576" | bc -l)
pct() { echo "100 * $1 / $2" | bc -l; }
printf 'log:   %d bytes (%.0f MiB), %d frames\n' "$bytes" "$mb" "$frames"
printf 'cat:   wall %.2f s (%.0f MiB/s), cpu %.2f s\n' "$cat_w" "$(echo "$mb / $cat_w" | bc -l)" "$cat_c"
printf 'index: wall %.2f s (%.0f MiB/s), cpu %.2f s\n' "$idx_w" "$(echo "$mb / $idx_w" | bc -l)" "$idx_c"
printf 'index throughput vs cat: %.0f %% (wall), %.0f %% (cpu)\n' "$(pct "$cat_w" "$idx_w")" \
  "$(pct "$cat_c" "$idx_c")"
