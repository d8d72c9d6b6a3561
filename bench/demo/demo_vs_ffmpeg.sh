#!/usr/bin/env bash
# Times `replay demo` for one half (default 10 min at 1280x720) and, in the same script, ffmpeg
# encoding testsrc2 for as long with the same codec settings (libx264 ultrafast, GOP 120, 2
# B-frames, CRF 26, AAC audio), so the figure can be compared on this noisy machine.
# Usage: bench/demo/demo_vs_ffmpeg.sh [BUILD_DIR] [MINUTES] [WxH]
set -euo pipefail
build="${1:-build}"
minutes="${2:-10}"
size="${3:-1280x720}"
out="$(mktemp -d)"
trap 'rm -rf "$out"' EXIT

start=$(date +%s.%N)
"$build/replay/replay" demo --out "$out" --home rc15 --minutes "$minutes" --size "$size" >/dev/null 2>&1
demo=$(awk -v a="$start" -v b="$(date +%s.%N)" 'BEGIN{print b-a}')
video=$(ls "$out"/*/videos/*.mp4)
seconds=$(ffprobe -v error -show_entries format=duration -of csv=p=0 "$video")
frames=$(awk -v s="$seconds" 'BEGIN{printf "%d", s*30}')

start=$(date +%s.%N)
ffmpeg -v error -f lavfi -i "testsrc2=size=$size:rate=30" -f lavfi -i "anoisesrc=r=48000:a=0.05" \
  -t "$seconds" -c:v libx264 -preset ultrafast -g 120 -bf 2 -crf 26 -threads 2 -c:a aac -b:a 96k \
  -y "$out/testsrc2.mp4"
ffm=$(awk -v a="$start" -v b="$(date +%s.%N)" 'BEGIN{print b-a}')

printf 'replay demo (%s min half, %s, %s frames): %.1f s (%.0f frames/s, everything: simulation, 5 logs, rendering, encoding)\n' \
  "$minutes" "$size" "$frames" "$demo" "$(awk -v f="$frames" -v t="$demo" 'BEGIN{print f/t}')"
printf 'ffmpeg testsrc2, same length, size and codec settings: %.1f s (%.0f frames/s)\n' \
  "$ffm" "$(awk -v f="$frames" -v t="$ffm" 'BEGIN{print f/t}')"
