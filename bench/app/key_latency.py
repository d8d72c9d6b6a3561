#!/usr/bin/env python3
"""Key-to-effect latency of the real kicklab binary (issue 24), as an annotator's keys reach it.

  bench/app/key_latency.py [BUILD_DIR] [N]

Starts Xvfb at 1366x768 with openbox, generates a 2-minute demo game (replay demo, import,
suggest) and runs build/app/kicklab on it. Then, N times each, with real key events (xdotool):
- a label hotkey (Q): from sending the key to its change committed in the database (the panel is
  redrawn in the same GUI-thread slot, right after the commit returns);
- Return on a suggested kick (stores what is shown and moves on): to the stored annotation;
- ↓ / ↑: to the window title naming the new event.
The baseline, in the same run: `xdotool key` to the same window of a key kicklab ignores (F12),
i.e. what sending costs, and one title read. Prints p50/p95/max per kind. No timing assertion:
figures for docs/performance.md. Needs Xvfb, openbox, xdotool (scripts/setup installs them).
"""
import os
import re
import sqlite3
import subprocess
import sys
import tempfile
import time


def run(args, **kw):
    return subprocess.run(args, check=True, capture_output=True, text=True, **kw).stdout


def percentiles(values):
    v = sorted(values)
    pick = lambda q: v[min(len(v) - 1, int(round(q * (len(v) - 1))))]
    return "p50 %.1f ms, p95 %.1f ms, max %.1f ms (n=%d)" % (pick(0.5), pick(0.95), v[-1], len(v))


def main():
    build = os.path.abspath(sys.argv[1] if len(sys.argv) > 1 else "build")
    n = int(sys.argv[2]) if len(sys.argv) > 2 else 40
    replay = os.path.join(build, "replay", "replay")
    kicklab = os.path.join(build, "app", "kicklab")
    work = tempfile.mkdtemp(prefix="kicklab-key-latency-")
    env = dict(os.environ, HOME=work, XDG_CONFIG_HOME=os.path.join(work, "config"))
    run([replay, "demo", "--out", os.path.join(work, "games"), "--minutes", "2", "--seed", "11"])
    db = os.path.join(work, "k.db")
    run([replay, "import", os.path.join(work, "games", "RC15-demo-half1"), "--db", db, "--quiet"])
    run([replay, "sync", "--db", db])
    run([replay, "suggest", "--db", db, "--quiet"])

    xvfb = subprocess.Popen(["Xvfb", ":91", "-screen", "0", "1366x768x24", "-nolisten", "tcp"],
                            stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)
    time.sleep(1)
    env["DISPLAY"] = ":91"
    wm = subprocess.Popen(["openbox", "--sm-disable"], env=env, stdout=subprocess.DEVNULL,
                          stderr=subprocess.DEVNULL)
    time.sleep(1)
    app = subprocess.Popen([kicklab, db, "--annotator", "bench"], env=env,
                           stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)
    try:
        window = ""
        for _ in range(300):
            out = subprocess.run(["xdotool", "search", "--onlyvisible", "--name", "^KickLab — "],
                                 env=env, capture_output=True, text=True).stdout.split()
            if out:
                window = out[-1]
                break
            time.sleep(0.1)
        if not window:
            sys.exit("key_latency: no kicklab window")
        time.sleep(3)  # the tracks and the first frame
        subprocess.run(["xdotool", "windowactivate", "--sync", window], env=env)
        title = lambda: subprocess.run(["xdotool", "getwindowname", window], env=env,
                                       capture_output=True, text=True).stdout
        event_of = lambda t: int(re.search(r"event (\d+)/", t).group(1))
        con = sqlite3.connect("file:%s?mode=ro" % db, uri=True, isolation_level=None)
        last_audit = lambda: con.execute("SELECT coalesce(max(id), 0) FROM audit").fetchone()[0]

        def timed_key(key, done):
            start = time.perf_counter()
            subprocess.run(["xdotool", "key", "--delay", "0", key], env=env)
            while not done():
                if time.perf_counter() - start > 5:
                    sys.exit("key_latency: %s had no effect within 5 s" % key)
                time.sleep(0.0005)
            return (time.perf_counter() - start) * 1000

        baseline = [timed_key("F12", lambda: True) for _ in range(n)]
        reads = []
        for _ in range(n):
            s = time.perf_counter()
            title()
            reads.append((time.perf_counter() - s) * 1000)
        toggles = []
        for _ in range(n):
            before = last_audit()
            toggles.append(timed_key("q", lambda: last_audit() > before))
        nav = []
        for i in range(n):
            before = event_of(title())
            key = "Down" if i % 2 == 0 else "Up"
            nav.append(timed_key(key, lambda: event_of(title()) != before))
        returns = []
        for _ in range(min(n, 10)):
            before = last_audit()
            at = event_of(title())
            returns.append(timed_key("Return", lambda: event_of(title()) != at))
        print("baseline: xdotool key (ignored key) %s" % percentiles(baseline))
        print("baseline: one title read          %s" % percentiles(reads))
        print("label hotkey -> stored            %s" % percentiles(toggles))
        print("down/up -> title shows the event  %s" % percentiles(nav))
        print("Return -> next event in the title %s" % percentiles(returns))
    finally:
        app.kill()
        wm.kill()
        xvfb.kill()
        subprocess.run(["rm", "-rf", work])


if __name__ == "__main__":
    main()
