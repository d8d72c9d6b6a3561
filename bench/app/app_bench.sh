#!/usr/bin/env bash
# Instrumented runs of the real kicklab window (offscreen Qt), issue 8's performance figures:
#   1. event-to-event jump latency with prefetch (cursor move → new frame ready on the GUI
#      thread), over N jumps through the demo game's events;
#   2. 720p/30 fps playback at 1×: frames shown vs. dropped during S seconds.
# Usage: bench/app/app_bench.sh [BUILD_DIR] [WORK_DIR]   (needs build/replay/replay and
# build/app/kicklab-scripted; the demo game is generated once into WORK_DIR and reused).
set -euo pipefail
build=${1:-build}
work=${2:-/tmp/kicklab-app-bench}
mkdir -p "$work"
if [[ ! -f "$work/demo/complete" ]]; then
  rm -rf "$work/demo" "$work/bench.db"*
  "$build/replay/replay" demo --out "$work/demo" --minutes 1 --size 1280x720 >/dev/null 2>&1
  touch "$work/demo/complete"
fi
if [[ ! -f "$work/bench.db" ]]; then
  "$build/replay/replay" import "$work/demo/RC15-demo-half1" --db "$work/bench.db" --group new >/dev/null
  "$build/replay/replay" run --db "$work/bench.db" --preset rc15 >/dev/null
fi
export QT_QPA_PLATFORM=${QT_QPA_PLATFORM:-offscreen}
export XDG_CONFIG_HOME="$work/config"
"$build/app/kicklab-scripted" "$work/bench.db" --annotator bench --bench-jumps "${JUMPS:-30}"
"$build/app/kicklab-scripted" "$work/bench.db" --annotator bench --bench-playback "${SECONDS_PLAYED:-10}"
