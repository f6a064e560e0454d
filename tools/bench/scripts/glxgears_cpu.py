#!/usr/bin/python3
# Steady-state CPU (user+sys, all threads) per frame of glxgears: CPU read from /proc at
# each of glxgears' 5-s reports; the first report (start-up) is dropped.
# Usage (under an X server, DISPLAY set): glxgears_cpu.py REPS SECONDS FFVK_LIBDIR [NAME=LIBDIR[:VAR=VALUE,...] ...]
# (e.g. copy=target/release/ffvk-libgl:FFVK_HOST_IMPORT=0: the same library, another setting)
# (SECONDS is unused: each run ends after its third report, about 15 s.)
import os, subprocess, sys, time, statistics
reps, secs, lib = int(sys.argv[1]), float(sys.argv[2]), sys.argv[3]
tick = os.sysconf('SC_CLK_TCK')
cfgs = [('zink', {'LIBGL_ALWAYS_SOFTWARE': '1', 'GALLIUM_DRIVER': 'zink'}),
        ('ffvk', {'LD_LIBRARY_PATH': lib, 'FFVK_VALIDATION': '0'}),
        *[(a.split('=', 1)[0], {'LD_LIBRARY_PATH': a.split('=', 1)[1].split(':')[0], 'FFVK_VALIDATION': '0',
           **dict(kv.split('=', 1) for kv in (a.split(':', 1)[1].split(',') if ':' in a else []))})
          for a in sys.argv[4:]],
        ('llvmpipe', {'LIBGL_ALWAYS_SOFTWARE': '1', 'GALLIUM_DRIVER': 'llvmpipe'})]
res = {n: [] for n, _ in cfgs}
def cpu(pid):
    f = open(f'/proc/{pid}/stat').read().rsplit(')', 1)[1].split()
    return (int(f[11]) + int(f[12])) / tick
for r in range(reps):
    for name, env in cfgs:
        e = dict(os.environ); e.pop('LD_LIBRARY_PATH', None); e.update(env)
        p = subprocess.Popen(['glxgears'], env=e, stdout=subprocess.PIPE, stderr=subprocess.DEVNULL, text=True)
        t0 = time.time(); marks = []
        for line in p.stdout:
            if 'frames in' in line:
                marks.append((int(line.split()[0]), cpu(p.pid)))
                if len(marks) >= 3: break
        p.terminate(); p.wait()
        if len(marks) >= 3:
            frames = sum(m[0] for m in marks[1:]); c = marks[-1][1] - marks[0][1]
            res[name].append(1000 * c / frames)
            print(f'{name}: {frames} frames, {c:.2f} s CPU, {1000*c/frames:.3f} ms/frame', flush=True)
for n, v in res.items():
    if v: print(f'{n:9s} median {statistics.median(v):.3f} ms/frame  ({" ".join(f"{x:.3f}" for x in v)})')
