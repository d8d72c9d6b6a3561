#!/usr/bin/env bash
# Sync accuracy on a demo half against its truth.json: per robot, the largest error of the
# automatic mapping over the logged span (begin and end of the log), the reported uncertainty
# and what the fit rests on. Default: a 10-minute 2015-style half (no robot whistles: the fit
# rests on game-state changes and the GameController log).
# GC_LOG: the demo's GameController log (auto: the 2015 Java program's text log for the 2015
# style, GameController 3 for 2019; java; gc3).
# Usage: bench/pipeline/sync_accuracy.sh [BUILD_DIR] [MINUTES] [LOG_STYLE] [SEED] [GC_LOG]
set -euo pipefail
build="${1:-build}"
minutes="${2:-10}"
style="${3:-2015}"
seed="${4:-1}"
gclog="${5:-auto}"
out="$(mktemp -d)"
trap 'rm -rf "$out"' EXIT

"$build/replay/replay" demo --out "$out" --home rc15 --minutes "$minutes" --size 320x180 \
  --log-style "$style" --seed "$seed" --gc-log "$gclog" >/dev/null 2>&1
"$build/replay/replay" import "$out" --db "$out/k.db" --quiet >/dev/null
"$build/replay/replay" sync --db "$out/k.db" --json >"$out/sync.json"
sqlite3 -readonly -separator ' ' "$out/k.db" \
  "SELECT id, begin_ms, end_ms FROM robot_logs" >"$out/spans.txt"
python3 - "$out" <<'PY'
import json, sys, pathlib
out = pathlib.Path(sys.argv[1])
truth = json.loads(next(out.glob("*/truth.json")).read_text())
spans = {int(i): (int(b) / 1000, int(e) / 1000)
         for i, b, e in (l.split() for l in (out / "spans.txt").read_text().split("\n") if l)}
rows = json.loads((out / "sync.json").read_text())
print(f"{truth['game']}: {truth['minutes']} min, log style {truth['log_style']}, "
      f"GameController log {truth.get('gc_log', {}).get('format', 'gc3')}")
print(f"{'robot':>5} {'max error ms':>13} {'± ms':>6}  basis")
worst = 0
for r in rows:
    t = next(x for x in truth["robots"] if x["number"] == r["robot"])
    b, e = spans[r["robot_log_id"]]
    if "offset_s" not in r:
        print(f"{r['robot']:>5}  failed: {r['error']}")
        continue
    err = max(abs((1 + r["drift_ppm"] * 1e-6) * s + r["offset_s"] - ((1 + t["drift"]) * s + t["offset_s"]))
              for s in (b, e))
    worst = max(worst, err)
    print(f"{r['robot']:>5} {err * 1000:13.1f} {r['uncertainty_ms']:6.0f}  {r['basis']}")
print(f"worst: {worst * 1000:.1f} ms ({worst * 30:.2f} video frames)")
d = truth.get("gc_log", {}).get("operator_delays_s", [])
if d:
    print(f"operator's reaction after the {len(d)} whistles: mean {sum(d) / len(d) * 1000:.0f} ms "
          f"(sync assumes 650 ms), range {min(d) * 1000:.0f}..{max(d) * 1000:.0f} ms")
PY
