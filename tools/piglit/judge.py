#!/usr/bin/python3
"""Judges one traced piglit test on the pixels it probes, or summarises a corpus run.

  judge.py test DIR       DIR holds trace.trace (and piglit.txt, the traced run's output);
                          writes DIR/result.json
  judge.py summary OUT    reads OUT/tests/*/result.json; prints the Markdown table and
                          writes OUT/results.tsv

A probe is a glReadPixels of colour in the trace. Consecutive probes with nothing but
queries between them see the same framebuffer, so each group is snapshotted once, at its
last glReadPixels, by three replays: glretrace on llvmpipe (the reference: the driver the
trace was made on), glretrace on zink (LIBGL_ALWAYS_SOFTWARE=1 GALLIUM_DRIVER=zink) and
ffvk-replay. Both replayers snapshot the bound draw framebuffer; a probe that reads another
framebuffer than the one drawn to (READ_FRAMEBUFFER binding) is counted as not judged, as
are depth and stencil reads (the snapshots are colour). Each probed rectangle is compared
with the project tolerance: at least 99.5 % of its pixels within 8/255 on every channel of
R, G, B and a mean difference of at most 1.0 (of 255). Snapshots are RGB: alpha is not
judged.

A replay passes when it finished (no crash, no time-out), every judged probe matched and,
for ffvk, no glGetError of the trace came out different. A test with no judged probe is
judged on the replay finishing and, for ffvk, on no unsupported call and no error mismatch
(glretrace does not compare errors, so zink is flattered there).
"""
import glob
import json
import os
import re
import subprocess
import sys

from PIL import Image, ImageChops

TIMEOUT = int(os.environ.get("PIGLIT_REPLAY_TIMEOUT", "120"))
MAX_SNAPSHOTS = int(os.environ.get("PIGLIT_MAX_SNAPSHOTS", "400"))
ROOT = os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__))))
FFVK = os.environ.get("FFVK_REPLAY", os.path.join(ROOT, "target/debug/ffvk-replay"))

CALL = re.compile(r"^(\d+) (\w+)\((.*)\)")
# Calls that read state or set pack state: the framebuffer stays as it was.
HARMLESS = re.compile(r"^gl(Get|Is|PixelStore|ReadPixels|CheckFramebufferStatus|Finish|Flush|"
                      r"MapBuffer|UnmapBuffer|BindBuffer|GetError)")
PROGRAMS = re.compile(r"^gl(CreateShader|ShaderSource|CompileShader|CreateProgram|UseProgram|"
                      r"ProgramString|BindProgram|GenPrograms|LinkProgram)")


def arg(args, name):
    m = re.search(r"\b" + name + r" = ([^,]+)", args)
    return m.group(1).strip() if m else None


def probes_of(trace):
    """Parses the trace: (probes, uses_programs). A probe: dict with call, rect, kind, group."""
    dump = subprocess.run(["apitrace", "dump", "--color=never", trace], capture_output=True,
                          text=True, errors="replace", timeout=TIMEOUT).stdout
    probes, programs = [], False
    draw_fb = read_fb = 0
    group = 0
    last_was_read = False
    for line in dump.splitlines():
        m = CALL.match(line)
        if not m:
            continue
        no, name, args = int(m.group(1)), m.group(2), m.group(3)
        if PROGRAMS.match(name):
            programs = True
        if name in ("glBindFramebuffer", "glBindFramebufferEXT"):
            target, fb = arg(args, "target"), int(arg(args, "framebuffer") or 0)
            if target in ("GL_FRAMEBUFFER", "GL_DRAW_FRAMEBUFFER"):
                draw_fb = fb
            if target in ("GL_FRAMEBUFFER", "GL_READ_FRAMEBUFFER"):
                read_fb = fb
        if name == "glReadPixels":
            if not last_was_read:
                group += 1
            fmt = arg(args, "format") or ""
            rect = [int(arg(args, k) or 0) for k in ("x", "y", "width", "height")]
            kind = "colour"
            if "DEPTH" in fmt or "STENCIL" in fmt:
                kind = "depth/stencil"
            elif read_fb != draw_fb:
                kind = "other framebuffer"
            probes.append({"call": no, "rect": rect, "kind": kind, "group": group})
            last_was_read = True
        elif not HARMLESS.match(name):
            last_was_read = False
    # Snapshot call of each group: its last glReadPixels.
    last = {}
    for p in probes:
        last[p["group"]] = p["call"]
    for p in probes:
        p["snap"] = last[p["group"]]
    return probes, programs


def run(cmd, env, log):
    try:
        r = subprocess.run(cmd, env=env, capture_output=True, text=True, errors="replace",
                           timeout=TIMEOUT)
        with open(log, "w") as f:
            f.write(r.stdout[-20000:] + r.stderr[-20000:])
        return r.returncode, r.stderr
    except subprocess.TimeoutExpired:
        return "timeout", ""


def compare(ref, img, rect):
    """None when the rectangle matches within the project tolerance, else a short reason."""
    x, y, w, h = rect
    W, H = ref.size
    if img.size != ref.size:
        return f"snapshot size {img.size[0]}x{img.size[1]} vs {W}x{H}"
    x0, x1 = max(x, 0), min(x + w, W)
    top, bottom = max(H - (y + h), 0), min(H - y, H)  # GL rows, bottom-up, as image rows
    if x1 <= x0 or bottom <= top:
        return None
    box = (x0, top, x1, bottom)
    ca, cb = ref.crop(box), img.crop(box)
    diff = ImageChops.difference(ca, cb)
    r, g, b = diff.split()
    worst = ImageChops.lighter(ImageChops.lighter(r, g), b)  # per pixel: max over channels
    n = (x1 - x0) * (bottom - top)
    hist = worst.histogram()
    off = n - sum(hist[:9])
    h3 = diff.histogram()  # 3 x 256 bins
    mean = sum(v * h3[c * 256 + v] for c in range(3) for v in range(256)) / (3 * n)
    within = 1 - off / n
    if within >= 0.995 and mean <= 1.0:
        return None
    # One pixel off by more than 8, for the reason's text.
    mask = worst.point(lambda v: 255 if v > 8 else 0)
    bx = mask.getbbox() or (0, 0, 1, 1)
    row = [mask.getpixel((i, bx[1])) for i in range(bx[0], bx[2])]
    at = (bx[0] + next((i for i, v in enumerate(row) if v), 0), bx[1])
    px, py = x0 + at[0], H - 1 - (top + at[1])
    return (f"{off / n * 100:.1f}% off, mean {mean:.2f}; e.g. at ({px},{py}) llvmpipe "
            f"{ca.getpixel(at)} got {cb.getpixel(at)}")


def load(path):
    try:
        return Image.open(path).convert("RGB")
    except (OSError, ValueError):
        return None


def judge_test(d):
    trace = os.path.join(d, "trace.trace")
    res = {"name": open(os.path.join(d, "name.txt")).read().strip()}
    piglit = open(os.path.join(d, "piglit.txt"), errors="replace").read() if os.path.exists(
        os.path.join(d, "piglit.txt")) else ""
    m = re.search(r'"result": "(\w+)"', piglit)
    res["llvmpipe_piglit"] = m.group(1) if m else "none"
    # A trace of a few bytes holds no call: apitrace wrote the container's magic and then
    # crashed in its own wrapper (e.g. on NULL arrays in gl-1.4-multidrawarrays-errors and
    # shadersource-errors); nothing can be judged on either driver.
    if not os.path.exists(trace) or os.path.getsize(trace) < 16:
        res["status"] = "untraced"
        return res
    probes, programs = probes_of(trace)
    if programs:
        res["status"] = "glsl"
        return res
    res["status"] = "judged"
    snaps = sorted({p["snap"] for p in probes if p["kind"] == "colour"})
    res["snapshots_dropped"] = max(0, len(snaps) - MAX_SNAPSHOTS)
    snaps = snaps[:MAX_SNAPSHOTS]
    judged = [p for p in probes if p["kind"] == "colour" and p["snap"] in set(snaps)]
    res["probes"] = len(probes)
    res["judged_probes"] = len(judged)
    res["not_judged"] = {k: sum(1 for p in probes if p["kind"] == k)
                         for k in ("depth/stencil", "other framebuffer") if any(p["kind"] == k for p in probes)}
    callset = ",".join(map(str, snaps)) if snaps else "0"
    for f in glob.glob(os.path.join(d, "*_0*.png")):
        os.remove(f)
    base = dict(os.environ)
    base.pop("GALLIUM_DRIVER", None)
    rc = {}
    for tag, drv in (("llvmpipe", "llvmpipe"), ("zink", "zink")):
        env = dict(base, LIBGL_ALWAYS_SOFTWARE="1", GALLIUM_DRIVER=drv)
        rc[tag], _ = run(["glretrace", "-S", callset, "-s", os.path.join(d, tag + "_"), trace], env,
                         os.path.join(d, tag + ".log"))
    report = os.path.join(d, "ffvk.json")
    if os.path.exists(report):
        os.remove(report)
    ffvk_args = [FFVK, trace, "-S", callset, "-s", os.path.join(d, "ffvk_"), "--report", report]
    if os.environ.get("PIGLIT_VALIDATION", "0") == "1":
        ffvk_args.append("--validation")
    else:
        ffvk_args.append("--no-validation")
    rc["ffvk"], _ = run(ffvk_args, base, os.path.join(d, "ffvk.log"))
    rep = {}
    if os.path.exists(report):
        try:
            rep = json.load(open(report))
        except ValueError:
            rep = {}
    res["rc"] = rc
    res["unsupported"] = {u["call"]: u["count"] for u in rep.get("unsupported", [])}
    res["error_mismatches"] = rep.get("error_mismatches", [])[:5]
    res["n_error_mismatches"] = len(rep.get("error_mismatches", []))
    res["validation"] = rep.get("validation_messages", [])[:3]
    ref = {s: load(os.path.join(d, f"llvmpipe_{s:010}.png")) for s in snaps}
    for tag in ("zink", "ffvk"):
        bad = []
        imgs = {s: load(os.path.join(d, f"{tag}_{s:010}.png")) for s in snaps}
        for p in judged:
            r = ref[p["snap"]]
            if r is None:
                continue  # the reference has no snapshot there: not judged
            img = imgs[p["snap"]]
            why = "no snapshot" if img is None else compare(r, img, p["rect"])
            if why:
                bad.append({"call": p["call"], "rect": p["rect"], "why": why})
        finished = rc[tag] in (0, 3) if tag == "ffvk" else rc[tag] == 0
        reasons = []
        if not finished:
            reasons.append(f"replay exit {rc[tag]}")
        if bad:
            reasons.append(f"wrong pixels at {len(bad)} of {len(judged)} probes (first: call "
                           f"{bad[0]['call']} rect {bad[0]['rect']}: {bad[0]['why']})")
        if tag == "ffvk":
            if res["n_error_mismatches"]:
                mm = res["error_mismatches"][0]
                reasons.append(f"{res['n_error_mismatches']} glGetError mismatches (first: call "
                               f"{mm.get('call')} traced {mm.get('traced')} ffvk {mm.get('ffvk')})")
            if res["unsupported"] and (not judged or reasons):
                reasons.append("unsupported: " + ", ".join(sorted(res["unsupported"])))
            if res["validation"]:
                reasons.append("validation: " + res["validation"][0][:120])
        res[tag] = {"pass": not reasons, "reasons": reasons, "bad_probes": bad[:5]}
    # Keep the directory small: snapshots are rewritten on every run.
    for f in glob.glob(os.path.join(d, "*_0*.png")):
        os.remove(f)
    return res


# Unsupported calls by the feature they belong to (for the summary's cause column).
FEATURES = [
    (r"glBitmap", "glBitmap"), (r"glCopyPixels", "glCopyPixels"),
    (r"glPixel(Map|Transfer|Zoom)", "pixel maps/transfer"), (r"(Tex|TexSub|CopyTexSub)Image3D", "3D textures"),
    (r"glRenderMode|glSelectBuffer|Name|glFeedbackBuffer", "selection/feedback"),
    (r"Accum", "accumulation"), (r"Quer", "occlusion queries"), (r"glEval|glMap[12]|glMapGrid", "evaluators"),
    (r"SecondaryColor", "secondary colour"), (r"FogCoord", "fog coordinates"), (r"EdgeFlag", "edge flags"),
    (r"glIndex|glClearIndex", "colour index"), (r"WindowPos|RasterPos", "raster/window pos"),
    (r"glPolygonStipple", "polygon stipple (replay)"), (r"memcpy", "mapped-buffer writes (replay)"),
]


def cause(r):
    """Short cause of an ffvk failure: the missing features, else what went wrong."""
    un = sorted(r.get("unsupported", {}))
    feats = []
    for call in un:
        f = next((name for pat, name in FEATURES if re.search(pat, call)), call)
        if f not in feats:
            feats.append(f)
    if feats:
        return "missing: " + ", ".join(feats)
    f = r["ffvk"]
    if any(x.startswith("replay exit") for x in f["reasons"]):
        return "replay " + f["reasons"][0][7:]
    kinds = [k for k, t in (("pixels", "wrong pixels"), ("errors", "glGetError")) if any(t in x for x in f["reasons"])]
    return "all calls supported: " + " + ".join(kinds)


def summary(out):
    rows = []
    for f in sorted(glob.glob(os.path.join(out, "tests", "*", "result.json"))):
        rows.append(json.load(open(f)))
    judged = [r for r in rows if r.get("status") == "judged"]
    glsl = [r for r in rows if r.get("status") == "glsl"]
    untraced = [r for r in rows if r.get("status") == "untraced"]
    zp = sum(r["zink"]["pass"] for r in judged)
    fp = sum(r["ffvk"]["pass"] for r in judged)
    print(f"Candidates: {len(rows)}; using GLSL/ARB programs (left out): {len(glsl)}; "
          f"not traced: {len(untraced)}; judged: {len(judged)}.\n")
    print(f"| replay | pass | fail |\n|---|---|---|\n| zink | {zp} | {len(judged) - zp} |\n"
          f"| ffvk | {fp} | {len(judged) - fp} |\n")
    causes = {}
    for r in judged:
        if not r["ffvk"]["pass"]:
            c = cause(r)
            key = c if c.startswith(("all", "replay")) else "missing feature(s)"
            causes[key] = causes.get(key, 0) + 1
    print("ffvk failures by cause: " + "; ".join(f"{k}: {v}" for k, v in sorted(causes.items())) + "\n")
    print("| test | probes judged | zink | ffvk | cause | details |\n|---|---|---|---|---|---|")
    with open(os.path.join(out, "results.tsv"), "w") as tsv:
        tsv.write("name\tstatus\tprobes\tzink\tffvk\tffvk_reasons\tzink_reasons\n")
        for r in rows:
            if r.get("status") != "judged":
                tsv.write(f"{r['name']}\t{r.get('status')}\t\t\t\t\t\n")
                continue
            z, f = r["zink"], r["ffvk"]
            tsv.write(f"{r['name']}\tjudged\t{r['judged_probes']}\t{int(z['pass'])}\t{int(f['pass'])}\t"
                      f"{'; '.join(f['reasons'])}\t{'; '.join(z['reasons'])}\n")
            if not f["pass"] or not z["pass"]:
                why = "; ".join(f["reasons"]).replace("|", "/") or "—"
                c = "—" if f["pass"] else cause(r)
                print(f"| {r['name']} | {r['judged_probes']} | {'pass' if z['pass'] else 'FAIL'} | "
                      f"{'pass' if f['pass'] else 'FAIL'} | {c} | {why[:200]} |")
    if untraced:
        print("\nNot traced (timed out or crashed on llvmpipe or in apitrace): " + ", ".join(r["name"] for r in untraced))
    if glsl:
        print("\nLeft out, use GLSL or ARB programs: " + ", ".join(r["name"] for r in glsl))


def main():
    if len(sys.argv) != 3 or sys.argv[1] not in ("test", "summary"):
        sys.exit(__doc__)
    if sys.argv[1] == "test":
        res = judge_test(sys.argv[2])
        with open(os.path.join(sys.argv[2], "result.json"), "w") as f:
            json.dump(res, f, indent=1)
        short = res.get("status")
        if short == "judged":
            short = f"zink {'pass' if res['zink']['pass'] else 'FAIL'}, ffvk {'pass' if res['ffvk']['pass'] else 'FAIL'}"
        print(f"{res['name']}: {short}", flush=True)
    else:
        summary(sys.argv[2])


main()
