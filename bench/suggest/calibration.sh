#!/usr/bin/env bash
# Calibration of the label suggestions (issue 27), measured as a new user would: `replay
# calibrate` learns each kind of suggestion's share of agreement from the demo's truth labels
# (labels-truth.json) of the TRAIN seeds, and the suggestions are then compared with the truth of
# other seeds, before (the rules' own confidences) and after (the calibrated rules): per label
# kappa and expected calibration error (ECE), pooled over the test seeds, both robot-log styles.
# With OUT_RULES the calibrated rules are also copied there (data/suggestion_rules.json is made
# this way: see docs/formats.md, "Calibration").
# Usage: bench/suggest/calibration.sh [BUILD_DIR=build] [MINUTES=5] [OUT_RULES]
#        (TRAIN="1 2 7" TEST="3 4 5 6 8 9 10 11 12 13" STYLES="2015 2019" in the environment)
set -euo pipefail
build="$(cd "${1:-build}" && pwd)"
minutes="${2:-5}"
out_rules="${3:-}"
train="${TRAIN:-1 2 7}"
test="${TEST:-3 4 5 6 8 9 10 11 12 13}"
styles="${STYLES:-2015 2019}"
replay="$build/replay/replay"
work="$(mktemp -d /tmp/kicklab-calibration.XXXXXX)"
trap 'rm -rf "$work"' EXIT
cd "$work"

# games KIND SEEDS: demo games of every seed and style, each in its own database
# KIND-SEED-STYLE.db (every seed's games have the same names), with the truth as annotator 'truth'
games() {
  local seed style g f db
  for seed in $2; do
    for style in $styles; do
      db="$1-$seed-$style.db"
      "$replay" demo --out "g-$seed-$style" --minutes "$minutes" --seed "$seed" --size 64x64 \
        --log-style "$style" >/dev/null 2>&1
      for g in "g-$seed-$style"/*/; do "$replay" import "$g" --db "$db" --quiet >/dev/null; done
      find "g-$seed-$style" -name labels-truth.json | sort | while read -r f; do
        "$replay" labels import "$f" --db "$db" >/dev/null 2>&1
      done
      rm -rf "g-$seed-$style"/*/videos  # not needed after import; keeps /tmp small
    done
  done
}
games train "$train"
games test "$test"

# The rules without their calibration section: each suggestion at its rule's own confidence.
python3 - "$build/share/kicklab/suggestion_rules.json" > raw.json <<'PY'
import json, sys
rules = json.load(open(sys.argv[1]))
rules.pop("calibration", None)
print(json.dumps(rules, indent=2))
PY
dbs=()
for f in train-*.db; do dbs+=(--db "$f"); done
"$replay" calibrate "${dbs[@]}" --annotator truth --rules ./raw.json --out cal.json --quiet \
  --note "the demo's truth (labels-truth.json) of seeds ${train// /, }, log styles ${styles// /, }, $minutes-minute halves: bench/suggest/calibration.sh" \
  2> >(grep -v "left out of the suggestions" >&2)

for f in test-*.db; do
  "$replay" suggest --db "$f" --rules ./raw.json --quiet >/dev/null 2>&1
  "$replay" report --db "$f" --compare auto,truth --format json --out "${f%.db}.before.json"
  "$replay" suggest --db "$f" --rules ./cal.json --quiet >/dev/null 2>&1
  "$replay" report --db "$f" --compare auto,truth --format json --out "${f%.db}.after.json"
done

echo "train seeds: $train; test seeds: $test; styles: $styles; $minutes-minute halves"
python3 - test-*.before.json -- test-*.after.json <<'PY'
import json, sys
split = sys.argv.index("--")
def pooled(files):
    labels, events, allbins = {}, 0, {}
    for f in files:
        s = json.load(open(f))["suggestions"]
        events += s["events"]
        for l in s["labels"]:
            p = labels.setdefault(l["label"], {"tp": 0, "fp": 0, "fn": 0, "tn": 0, "unknown": 0, "bins": {}})
            for k, j in (("tp", "true_positive"), ("fp", "false_positive"), ("fn", "false_negative"),
                         ("tn", "true_negative"), ("unknown", "unknown")):
                p[k] += l[j]
            for b in l["reliability"]:
                for bins in (p["bins"], allbins):
                    x = bins.setdefault(b["from"], [0, 0, 0.0])
                    x[0] += b["suggestions"]; x[1] += b["agreed"]
                    x[2] += (b["mean_confidence"] or 0) * b["suggestions"]
    return labels, events, allbins
def ece(bins):
    n = sum(x[0] for x in bins.values())
    if n == 0: return None
    return sum(abs(x[1] / x[0] - x[2] / x[0]) * x[0] for x in bins.values() if x[0]) / n
def kappa(p):
    n = p["tp"] + p["fp"] + p["fn"] + p["tn"]
    if n == 0: return None
    po = (p["tp"] + p["tn"]) / n
    pe = ((p["tp"] + p["fp"]) * (p["tp"] + p["fn"]) + (p["fn"] + p["tn"]) * (p["fp"] + p["tn"])) / n / n
    return None if pe == 1 else (po - pe) / (1 - pe)
def f(v): return "n/a" if v is None else "%.3f" % v
b, events, ball = pooled(sys.argv[1:split])
a, _, aall = pooled(sys.argv[split + 1:])
print("%d test events in %d databases" % (events, split - 1))
print("%-14s %8s %8s %8s | %8s %8s %8s" % ("label", "kappa", "ECE", "unknown", "kappa", "ECE", "unknown"))
print("%-14s %26s | %26s" % ("", "before (rules' own)", "after (calibrated)"))
for k in b:
    print("%-14s %8s %8s %8d | %8s %8s %8d" % (k, f(kappa(b[k])), f(ece(b[k]["bins"])), b[k]["unknown"],
          f(kappa(a[k])), f(ece(a[k]["bins"])), a[k]["unknown"]))
print("%-14s %8s %8s %8s | %8s %8s" % ("all labels", "", f(ece(ball)), "", "", f(ece(aall))))
PY
if [ -n "$out_rules" ]; then cp cal.json "$out_rules"; echo "wrote $out_rules"; fi
