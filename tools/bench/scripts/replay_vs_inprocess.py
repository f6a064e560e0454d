#!/usr/bin/env python3
"""Replay path against in-process, per frame, for the two benchmark scenes (issue #20 item 2).

For each scene, alternately and REPS times, runs whole processes and takes their CPU time
(user + sys of all threads, from wait4) and, with --instructions, user-space instructions
(`perf stat -e instructions:u`):
  in-process  ffvk-bench --child ffvk --scene X --frames SHORT / LONG
  replay      ffvk-replay -b --no-validation bench-NAME.short.trace / .long.trace
The per-frame cost is the difference method: (long - short) / (LONG - SHORT), which drops
start-up, warm-up and the first frame's pipeline compiles from both sides. The short and long
frame counts are those of tools/trace_corpus.sh (scene a 20 / 200, scene b 10 / 60), so both
paths draw the same frames.

Usage: replay_vs_inprocess.py [--reps 3] [--corpus target/corpus] [--bin target/release]
                              [--replay-bin PATH]... [--instructions]
Each --replay-bin adds another ffvk-replay build (e.g. the tree before a change), measured in
the same alternation.
"""
import argparse
import os
import re
import statistics
import subprocess
import sys
import tempfile
import time

SCENES = [("a", "bench-cubemap", 20, 200), ("b", "bench-quads", 10, 60)]


def run(cmd, env, instructions):
    """CPU seconds (user + sys of the process tree) and user instructions (or None)."""
    if instructions:
        fd, out = tempfile.mkstemp(suffix=".perf")
        os.close(fd)
        cmd = ["perf", "stat", "-x,", "-e", "instructions:u", "-o", out, "--"] + cmd
    t0 = time.monotonic()
    p = subprocess.Popen(cmd, env=env, stdout=subprocess.DEVNULL, stderr=subprocess.PIPE)
    _, status, ru = os.wait4(p.pid, 0)
    err = p.stderr.read().decode(errors="replace")
    p.stderr.close()
    if os.waitstatus_to_exitcode(status) != 0:
        sys.exit(f"{' '.join(cmd)} failed: {err[-2000:]}")
    wall = time.monotonic() - t0
    ins = None
    if instructions:
        with open(out) as f:
            for line in f:
                fields = line.split(",")
                if len(fields) > 2 and fields[2].startswith("instructions"):
                    ins = float(fields[0])
        os.unlink(out)
    return ru.ru_utime + ru.ru_stime, ins, wall


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--reps", type=int, default=3)
    ap.add_argument("--corpus", default="target/corpus")
    ap.add_argument("--bin", default="target/release")
    ap.add_argument("--replay-bin", action="append", default=[], help="another ffvk-replay to compare")
    ap.add_argument("--instructions", action="store_true")
    ap.add_argument("--scenes", default="a,b")
    args = ap.parse_args()
    env = dict(os.environ, FFVK_CACHE_DIR=tempfile.mkdtemp(prefix="ffvk-cache-"))
    bench = os.path.join(args.bin, "ffvk-bench")
    replays = [("replay", os.path.join(args.bin, "ffvk-replay"))] + [
        (f"replay{i + 2}", p) for i, p in enumerate(args.replay_bin)
    ]
    wanted = args.scenes.split(",")
    # (scene, path) -> list of (cpu ms/frame, Minstr/frame)
    res = {}
    for rep in range(args.reps):
        for scene, trace, short, long_ in SCENES:
            if scene not in wanted:
                continue
            paths = [("in-process", lambda n, s=scene: [bench, "--child", "ffvk", "--scene", s, "--frames", str(n)])]
            for name, exe in replays:
                paths.append(
                    (name, lambda n, e=exe, t=trace, s=short: [
                        e, "-b", "--no-validation",
                        os.path.join(args.corpus, f"{t}.{'short' if n == s else 'long'}.trace")]))
            for name, cmd in paths:
                a_cpu, a_ins, _ = run(cmd(short), env, args.instructions)
                b_cpu, b_ins, _ = run(cmd(long_), env, args.instructions)
                n = long_ - short
                cpu = (b_cpu - a_cpu) / n * 1000.0
                ins = (b_ins - a_ins) / n / 1e6 if args.instructions else float("nan")
                res.setdefault((scene, name), []).append((cpu, ins))
                print(f"rep {rep} scene {scene} {name:10s} CPU {cpu:7.2f} ms/frame  {ins:8.1f} Minstr/frame",
                      flush=True)
    print()
    print("| scene | path | CPU ms/frame per rep (median) | Minstr/frame (median) | CPU / in-process (median of reps) |")
    print("|---|---|---|---|---|")
    for scene, *_ in SCENES:
        if scene not in wanted:
            continue
        base = res[(scene, "in-process")]
        for name in ["in-process"] + [n for n, _ in replays]:
            xs = res[(scene, name)]
            cpu = ", ".join(f"{c:.1f}" for c, _ in xs)
            med = statistics.median(c for c, _ in xs)
            ins = statistics.median(i for _, i in xs)
            ratio = statistics.median(c / b[0] for (c, _), b in zip(xs, base))
            print(f"| {scene} | {name} | {cpu} (**{med:.1f}**) | {ins:.1f} | {ratio:.2f}× |")


if __name__ == "__main__":
    main()
