#!/usr/bin/python3
"""Side-by-side replay benchmark of a trace corpus (built by tools/trace_corpus.sh).

For each program of the corpus that tools/trace_corpus.sh made (NAME.1, NAME.short and
NAME.long traces, listed in corpus.tsv), replays the three traces with every replayer, the
replayers alternating inside each repetition:

  ffvk      ffvk-replay -b (release build; lavapipe)
  zink      eglretrace/glretrace -b with LIBGL_ALWAYS_SOFTWARE=1 GALLIUM_DRIVER=zink (on lavapipe)
  llvmpipe  eglretrace/glretrace -b with LIBGL_ALWAYS_SOFTWARE=1 GALLIUM_DRIVER=llvmpipe

and reports, as medians over the repetitions:
  steady ms/frame  (wall(long) - wall(short)) / (frames(long) - frames(short)), whole processes
  first frame s    whole-process wall time of the one-frame trace, twice per replayer: with
                   empty caches (cold) and right after (warm). Every replayer has its own
                   Mesa shader cache (MESA_SHADER_CACHE_DIR: llvmpipe keeps its JIT code
                   there, for lavapipe under ffvk and zink too, and zink and llvmpipe their
                   GLSL; a shared one would be warm for everybody), ffvk replayers also their
                   own FFVK_CACHE_DIR; both are emptied before the cold run. With
                   --system-mesa-cache the Mesa cache is the user's (warm from earlier runs),
                   as this script measured before.
  peak RSS MB      /usr/bin/time's maximum resident set size of the long replay
and the ratios ffvk/zink and ffvk/llvmpipe as medians of the per-repetition ratios.

Usage: tools/trace_bench.py CORPUS [--reps 3] [--only a,b] [--ffvk PATH] [--extra NAME=PATH]
                                   [--markdown FILE] [--first-only] [--system-mesa-cache]
                                   [--instructions]
--extra adds another ffvk-replay binary as a further replayer (before/after comparisons).
--first-only replays only the one-frame traces (cold and warm for each replayer) and
reports time to first frame as wall and CPU (user + sys) seconds, medians and ratios to zink
(cold to zink's cold, warm to zink's warm).
Needs Xvfb (GLX traces and eglretrace's X11 platform), apitrace's retracers, /usr/bin/time.
"""

import argparse
import os
import re
import shutil
import statistics
import subprocess
import sys
import tempfile
import time

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))


# --instructions: the CPU column counts user-space instructions of all threads (perf stat), in
# units of 1e9, instead of seconds: a machine shared with other builds does not change them.
INSTRUCTIONS = False


def run_timed(cmd, env):
    """Runs cmd; returns (wall seconds, peak RSS in MB, frames rendered, CPU seconds of all
    threads: user + sys, less sensitive to a loaded machine than the wall clock; or with
    --instructions, user-space instructions in billions)."""
    with tempfile.NamedTemporaryFile("r", suffix=".time") as tf, \
            tempfile.NamedTemporaryFile("r", suffix=".perf") as pf:
        perf = ["perf", "stat", "-x,", "-e", "instructions:u", "-o", pf.name] if INSTRUCTIONS else []
        t0 = time.perf_counter()
        p = subprocess.run(["/usr/bin/time", "-f", "%M %U %S", "-o", tf.name] + perf + cmd, env=env,
                           stdout=subprocess.PIPE, stderr=subprocess.DEVNULL, text=True)
        wall = time.perf_counter() - t0
        fields = ((tf.read().strip().splitlines() or ["0 0 0"])[-1] or "0 0 0").split()
        rss_kb, cpu = int(fields[0]), float(fields[1]) + float(fields[2])
        if INSTRUCTIONS:
            counts = [l.split(",")[0] for l in pf.read().splitlines() if "instructions" in l]
            cpu = int(counts[0]) / 1e9 if counts and counts[0].isdigit() else float("nan")
    m = re.search(r"Rendered (\d+) frames", p.stdout)
    if p.returncode != 0 or not m:
        raise RuntimeError(f"{' '.join(cmd)}: exit {p.returncode}, output {p.stdout[-300:]!r}")
    return wall, rss_kb / 1024.0, int(m.group(1)), cpu


def replayers(args, display):
    """name -> function(trace path, api) -> (argv, env)."""
    base = dict(os.environ)
    base.setdefault("XDG_RUNTIME_DIR", tempfile.mkdtemp(prefix="xdg-"))

    def mesa_cache(env):
        if not args.system_mesa_cache:
            env["MESA_SHADER_CACHE_DIR"] = tempfile.mkdtemp(prefix="mesa-cache-")
            env.pop("MESA_SHADER_CACHE_DISABLE", None)
        return env

    def ffvk(path):
        env = mesa_cache(dict(base, FFVK_CACHE_DIR=tempfile.mkdtemp(prefix="ffvk-cache-")))
        return lambda trace, api: ([path, "-b", "--no-validation", trace], env)

    def mesa(driver):
        env = mesa_cache(dict(base, DISPLAY=display, LIBGL_ALWAYS_SOFTWARE="1", GALLIUM_DRIVER=driver))
        return lambda trace, api: (["eglretrace" if api == "egl" else "glretrace", "-b", trace], env)

    out = {"ffvk": ffvk(args.ffvk)}
    for extra in args.extra:
        name, path = extra.split("=", 1)
        out[name] = ffvk(path)
    out["zink"] = mesa("zink")
    out["llvmpipe"] = mesa("llvmpipe")
    return out


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("corpus")
    ap.add_argument("--reps", type=int, default=3)
    ap.add_argument("--only", default="")
    ap.add_argument("--ffvk", default=os.path.join(os.environ.get("CARGO_TARGET_DIR", os.path.join(ROOT, "target")),
                                                   "release", "ffvk-replay"))
    ap.add_argument("--extra", action="append", default=[])
    ap.add_argument("--markdown")
    ap.add_argument("--first-only", action="store_true")
    ap.add_argument("--instructions", action="store_true",
                    help="CPU columns in billions of user-space instructions (perf stat)")
    ap.add_argument("--system-mesa-cache", action="store_true",
                    help="leave Mesa's shader cache as the user has it (not emptied, shared)")
    args = ap.parse_args()
    global INSTRUCTIONS
    INSTRUCTIONS = args.instructions

    with open(os.path.join(args.corpus, "corpus.tsv")) as f:
        rows = [line.rstrip("\n").split("\t") for line in f][1:]
    only = [s for s in args.only.split(",") if s]
    rows = [r for r in rows if not only or r[0] in only]

    display = f":{600 + os.getpid() % 300}"
    xvfb = subprocess.Popen(["Xvfb", display, "-screen", "0", "1280x1024x24", "-nolisten", "tcp"],
                            stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)
    time.sleep(1.5)
    try:
        reps = replayers(args, display)
        results = {}  # (program, replayer) -> list of (steady ms, first s, rss MB, wall long s)
        for name, api, *_ in rows:
            kinds = ("1",) if args.first_only else ("1", "short", "long")
            traces = {k: os.path.join(args.corpus, f"{name}.{k}.trace") for k in kinds}
            for rep in range(args.reps):
                for rname, make in reps.items():
                    argv, env = make(traces["1"], api)
                    try:
                        for var in ("FFVK_CACHE_DIR", "MESA_SHADER_CACHE_DIR"):
                            if env.get(var):
                                shutil.rmtree(env[var], ignore_errors=True)
                                os.makedirs(env[var])
                        cold_run = run_timed(argv, env)
                        cold = cold_run[0]
                        m = {k: run_timed(*make(t, api)) for k, t in traces.items()}
                    except RuntimeError as e:
                        print(f"{name} {rname}: {e}", file=sys.stderr)
                        continue
                    if args.first_only:
                        # (wall warm, CPU warm, wall cold, CPU cold).
                        sample = (m["1"][0], m["1"][3], cold, cold_run[3])
                        results.setdefault((name, rname), []).append(sample)
                        print(f"{name} rep {rep} {rname}: first frame {m['1'][0]:.3f} s, CPU {m['1'][3]:.3f} s "
                              f"(cold {cold:.3f} s, CPU {cold_run[3]:.3f} s)", flush=True)
                        continue
                    frames = m["long"][2] - m["short"][2]
                    steady = (m["long"][0] - m["short"][0]) / max(frames, 1) * 1000.0
                    # first: warm (the cold run just filled the caches).
                    steady_cpu = (m["long"][3] - m["short"][3]) / max(frames, 1) * 1000.0
                    sample = (steady, m["1"][0], m["long"][1], m["long"][0], cold, steady_cpu)
                    results.setdefault((name, rname), []).append(sample)
                    print(f"{name} rep {rep} {rname}: steady {steady:.2f} ms/frame, first frame {m['1'][0]:.3f} s "
                          f"(cold {cold:.3f} s), "
                          f"peak RSS {m['long'][1]:.0f} MB, long {m['long'][0]:.2f} s, "
                          f"steady CPU {steady_cpu:.2f} ms/frame", flush=True)
    finally:
        xvfb.terminate()

    lines = (first_table if args.first_only else table)(rows, list(reps), results)
    print("\n".join(lines))
    if args.markdown:
        with open(args.markdown, "w") as f:
            f.write("\n".join(lines) + "\n")


def table(rows, names, results):
    def med(xs):
        return statistics.median(xs) if xs else float("nan")

    def ratio(prog, a, b, i):
        pa, pb = results.get((prog, a), []), results.get((prog, b), [])
        return med([x[i] / y[i] for x, y in zip(pa, pb) if y[i] > 0])

    head = ["trace"] + [f"{n} ms/frame" for n in names] + ["ffvk/zink", "ffvk/llvmpipe"]
    head += [f"{n} first s" for n in names] + ["ffvk first cold s", "first ffvk/zink warm", "cold/zink cold"]
    head += [f"{n} RSS MB" for n in names]
    head += [f"{n} CPU ms/frame" for n in names]
    lines = ["| " + " | ".join(head) + " |", "|" + "---|" * len(head)]
    for name, *_ in rows:
        cells = [name]
        cells += [f"{med([s[0] for s in results.get((name, n), [])]):.2f}" for n in names]
        cells += [f"{ratio(name, 'ffvk', 'zink', 0):.2f}×", f"{ratio(name, 'ffvk', 'llvmpipe', 0):.2f}×"]
        cells += [f"{med([s[1] for s in results.get((name, n), [])]):.2f}" for n in names]
        cells += [f"{med([s[4] for s in results.get((name, 'ffvk'), [])]):.2f}"]
        cold = med([x[4] / y[4] for x, y in zip(results.get((name, "ffvk"), []), results.get((name, "zink"), []))])
        cells += [f"{ratio(name, 'ffvk', 'zink', 1):.2f}×", f"{cold:.2f}×"]
        cells += [f"{med([s[2] for s in results.get((name, n), [])]):.0f}" for n in names]
        cells += [f"{med([s[5] for s in results.get((name, n), [])]):.2f}" for n in names]
        lines.append("| " + " | ".join(cells) + " |")
    return lines


def first_table(rows, names, results):
    """--first-only: per trace, each replayer's median wall and CPU s, cold and warm, and
    each ffvk replayer's per-repetition ratios to zink's run of the same repetition (cold to
    cold, warm to warm), medians."""
    def med(xs):
        return statistics.median(xs) if xs else float("nan")

    ffvks = [n for n in names if n not in ("zink", "llvmpipe")]
    head = ["trace"]
    for n in names:
        head += [f"{n} cold s (CPU)", f"{n} warm s (CPU)"]
    for n in ffvks:
        head += [f"{n} cold/zink cold (CPU)", f"{n} warm/zink warm (CPU)"]
    lines = ["| " + " | ".join(head) + " |", "|" + "---|" * len(head)]
    for name, *_ in rows:
        res = {n: results.get((name, n), []) for n in names}
        cell = lambda xs, i, j: f"{med([s[i] for s in xs]):.2f} ({med([s[j] for s in xs]):.2f})"
        cells = [name]
        for n in names:
            cells += [cell(res[n], 2, 3), cell(res[n], 0, 1)]
        for n in ffvks:
            pairs = list(zip(res[n], res["zink"]))
            r = lambda i: med([x[i] / y[i] for x, y in pairs if y[i] > 0])
            cells += [f"{r(2):.2f}× ({r(3):.2f}×)", f"{r(0):.2f}× ({r(1):.2f}×)"]
        lines.append("| " + " | ".join(cells) + " |")
    return lines


if __name__ == "__main__":
    main()
