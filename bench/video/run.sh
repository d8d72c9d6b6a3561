#!/usr/bin/env bash
# Video benchmarks with same-script ffmpeg baselines. Usage: bench/video/run.sh [BUILD_DIR]
# Makes its test files in a temporary folder (deleted afterwards):
#   long1080.mp4  10 min 1080p30 H.264 (a 1-minute testsrc2 piece, GOP 250, 3 B-frames,
#                 x264 superfast, concatenated 10 times without re-encoding)
#   g250.mp4      that 1-minute piece (1080p, GOP 250, B-frames) for decode and seek figures
#   s720.mp4      1 minute 720p30 testsrc2, same settings
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/../.." && pwd)"
build="${1:-$root/build}"
bin="$build/bench/video/kicklab_video_bench"
threads="${KICKLAB_BENCH_THREADS:-2}"
[ -x "$bin" ] || { echo "build kicklab_video_bench first ($bin missing)"; exit 1; }
tmp="$(mktemp -d /tmp/kicklab-video-bench.XXXXXX)"
trap 'rm -rf "$tmp"' EXIT
x264="-c:v libx264 -preset superfast -g 250 -keyint_min 250 -sc_threshold 0 -bf 3 -pix_fmt yuv420p"

echo "== making test files in $tmp"
ffmpeg -nostdin -loglevel error -y -f lavfi -i testsrc2=s=1920x1080:r=30:d=60 $x264 -threads "$threads" "$tmp/g250.mp4"
ffmpeg -nostdin -loglevel error -y -f lavfi -i testsrc2=s=1280x720:r=30:d=60 $x264 -threads "$threads" "$tmp/s720.mp4"
for i in $(seq 10); do echo "file '$tmp/g250.mp4'"; done > "$tmp/list.txt"
ffmpeg -nostdin -loglevel error -y -f concat -safe 0 -i "$tmp/list.txt" -c copy "$tmp/long1080.mp4"
ls -la "$tmp"/*.mp4

echo "== kicklab_video ($threads threads)"
KICKLAB_BENCH_LONG_1080="$tmp/long1080.mp4" KICKLAB_BENCH_1080="$tmp/g250.mp4" \
KICKLAB_BENCH_720="$tmp/s720.mp4" KICKLAB_BENCH_THREADS="$threads" "$bin" "${@:2}"

bench() {  # prints ffmpeg's "rtime" for its arguments
  ffmpeg -nostdin -benchmark "$@" 2>&1 | grep -o 'rtime=[0-9.]*s' | tail -1
}
echo "== baselines: ffmpeg -benchmark, $threads threads"
echo "index build: ffprobe packets only, 10 min 1080p: $( { /usr/bin/time -f '%e s' ffprobe -v error -select_streams v:0 -show_entries packet=pts,flags,pos -of csv "$tmp/long1080.mp4" > /dev/null; } 2>&1 )"
echo "decode 1080p (1 min), -f null: $(bench -threads "$threads" -i "$tmp/g250.mp4" -f null -)"
echo "decode 1080p (1 min), -pix_fmt rgb24 -f null: $(bench -threads "$threads" -i "$tmp/g250.mp4" -pix_fmt rgb24 -f null -)"
# The floor for an exact seek: every reference frame from the keyframe on must be decoded. This
# is ffmpeg decoding only those (1800 frames = 7.2 GOPs of 250); a seek to the end of a GOP costs
# about rtime / 7.2.
echo "decode 1080p (1 min) reference frames only, -skip_frame noref -f null: $(bench -threads "$threads" -skip_frame noref -i "$tmp/g250.mp4" -f null -)"
echo "decode 720p (1 min), -f null: $(bench -threads "$threads" -i "$tmp/s720.mp4" -f null -)"
echo "decode 720p (1 min), -pix_fmt rgb24 -f null: $(bench -threads "$threads" -i "$tmp/s720.mp4" -pix_fmt rgb24 -f null -)"
preset="${KICKLAB_BENCH_PRESET:-superfast}"
echo "encode 720p30 30 s testsrc2 (x264 $preset, GOP 120, 2 B-frames) + AAC: $(bench -f lavfi -i testsrc2=s=1280x720:r=30:d=30 -f lavfi -i sine=f=1000:r=48000:d=30 -c:v libx264 -preset "$preset" -g 120 -bf 2 -threads "$threads" -c:a aac -b:a 96k -y "$tmp/enc.mp4")"
echo "testsrc2 720p30 30 s generation alone: $(bench -f lavfi -i testsrc2=s=1280x720:r=30:d=30 -f null -)"
