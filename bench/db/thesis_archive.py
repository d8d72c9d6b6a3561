#!/usr/bin/env python3
"""Writes a merged label archive (labeling-tool JSON) with the counts of thesis Table 4.1:
163 kicks in a RC15 game ("new") and 196 in a GO15 game ("old"), one robot log each, annotator
"thesis"; a second annotator "second" relabels the first 20 RC15 kicks, disagreeing on a few.
Usage: thesis_archive.py OUT.json   (then: replay labels import OUT.json --db k.db
       --group '*_GO15_*=old' --group '*_RC15_*=new')"""
import json
import random
import sys

GROUPS = {  # plus, zero, minus, oppOut among zero, success+delocalized, failed pushed/technical/deloc
    "2015-07-22_RC15_NaoDevils-1": (67, 15, 4, 1, 7, 33, 37, 6),
    "2015-04-24_GO15_HTWK-1": (88, 39, 4, 8, 22, 14, 29, 9),
}


def labels(basis, situation, result):
    return {"basisLabels": basis, "situationLabels": situation, "resultLabels": result,
            "comment": ""}


def kinds(c):
    plus, zero, minus, opp_out, succ_deloc, pushed, technical, fail_deloc = c
    out = []
    out += [([], ["moved", "balldirection"], ["oppgoal" if i % 10 == 0 else "ballToOppGoal"], 2500)
            for i in range(plus)]
    out += [([], ["moved", "balldirection"], ["oppOut"] if i < opp_out else ["sideOut"], 3800)
            for i in range(zero)]
    out += [([], ["moved", "balldirection"], ["ballToOwnGoal"], -2500) for _ in range(minus)]
    out += [(["delocalized"], ["moved", "balldirection"], ["ballToOppGoal"], 1000)
            for _ in range(succ_deloc)]
    out += [([], ["moved", "pushed"], [], -500) for _ in range(pushed)]
    out += [(["nokick", "delocalized"] if i < fail_deloc else ["nokick"], [], [], -1500)
            for i in range(technical)]
    return out


def main():
    rng = random.Random(2015)
    archive = {}
    for key, counts in GROUPS.items():
        intervals = []
        for n, (b, s, r, x) in enumerate(kinds(counts)):
            begin = 300 * (n + 1)
            intervals.append({"type": "kick_short", "begin": begin, "end": begin + 30,
                              "pose": {"x": x + rng.uniform(-600, 600),
                                       "y": rng.uniform(-2800, 2800), "r": rng.uniform(-3, 3)},
                              "ball": {"x": x + 150, "y": 0}, "labels": labels(b, s, r)})
        entry = {"thesis": {"intervals": intervals}}
        if "RC15" in key:
            second = json.loads(json.dumps(intervals[:20]))
            for i in (3, 11, 17):
                second[i]["labels"]["resultLabels"] = []
            entry["second"] = {"intervals": second}
        archive[key] = [entry]
    with open(sys.argv[1], "w") as f:
        json.dump(archive, f, indent=1)


if __name__ == "__main__":
    main()
