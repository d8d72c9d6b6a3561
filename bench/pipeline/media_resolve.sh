#!/usr/bin/env bash
# What finding media through `--media DIR` costs (issue 17): `replay sync`, `suggest` and
# `run --events decisions` on a demo half, best of REPEAT runs each, with the game folder
#   in place          (no --media: the stored paths),
#   in place, --media (the stored paths still hold the files: the folder is not listed),
#   moved, --media    (every file found below DIR by size and content hash),
#   moved, --media + DECOYS sparse files of other sizes below DIR (listed, never hashed).
# Usage: bench/pipeline/media_resolve.sh [BUILD_DIR] [MINUTES] [DECOYS] [REPEAT]
set -euo pipefail
build="$(cd "${1:-build}" && pwd)"
minutes="${2:-10}"
decoys="${3:-200}"
repeat="${4:-3}"
replay="$build/replay/replay"
out="$(mktemp -d)"
trap 'rm -rf "$out"' EXIT

"$replay" demo --out "$out/games" --home rc15 --minutes "$minutes" --size 320x180 >/dev/null 2>&1
"$replay" import "$out/games" --db "$out/k.db" --quiet >/dev/null
game="$(ls "$out/games" | grep -v '\.' | head -n 1)"
mkdir -p "$out/media/copy" "$out/empty"

# Best wall time (ms) of `replay ARGS...` over $repeat runs; a failing run aborts the script.
best_ms() {
  local best="" t0 t1 ms
  for _ in $(seq "$repeat"); do
    t0=$(date +%s%N)
    "$replay" "$@" >/dev/null 2>"$out/err" || { cat "$out/err" >&2; exit 1; }
    t1=$(date +%s%N)
    ms=$(((t1 - t0) / 1000000))
    if [ -z "$best" ] || [ "$ms" -lt "$best" ]; then best=$ms; fi
  done
  echo "$best"
}

row() {  # row LABEL [--media DIR]
  local label="$1"
  shift
  printf "%-34s %9s %9s %9s\n" "$label" \
    "$(best_ms sync --db "$out/k.db" "$@")" \
    "$(best_ms suggest --db "$out/k.db" --quiet "$@")" \
    "$(best_ms run --db "$out/k.db" --events decisions --name media-bench "$@")"
}

size_mb=$(du -sm "$out/games/$game" | cut -f1)
echo "$game: $minutes min, $(find "$out/games/$game" -type f | wc -l) files, $size_mb MB; best of $repeat (ms)"
printf "%-34s %9s %9s %9s\n" "" "sync" "suggest" "run dec."
row "in place"
row "in place, --media" --media "$out/media"
mv "$out/games" "$out/media/copy/games"
row "moved, --media" --media "$out/media"
for i in $(seq "$decoys"); do
  truncate -s "$((i * 16 + 1))M" "$out/media/decoy-$i.mp4"  # sparse, no size of the game's
done
row "moved, --media, $decoys decoys" --media "$out/media"
