#!/usr/bin/env bash
# Per-pass CPU cost of bench-cubemap (docs/PERFORMANCE.md, "bench-cubemap: the clears and
# the passes"): the benchmark corpus's cube-map program (1024x768, cm_size 512) built four
# ways — whole, without the mirror sphere, without the capture passes' draws, and with only
# the clears and copies (no draws at all) — each traced with apitrace at SHORT and LONG
# frames and replayed by `ffvk-replay -b --no-validation` and by `eglretrace -b` on zink
# (the same lavapipe), alternating, REPS times. Prints the steady-state CPU (user + sys of
# all threads) per frame, (LONG - SHORT) / (LONG - SHORT frames), medians of the reps, and
# the passes' costs as differences.
# Needs: cc, apitrace (eglretrace), Xvfb, /usr/bin/time.
# Usage: tools/bench/scripts/cubemap_passes.sh [REPS=3] [FFVK_REPLAY=target/release/ffvk-replay]
# Env: SHORT (20), LONG (120).
set -euo pipefail
reps=${1:-3}
root=$(cd "$(dirname "$0")/../../.." && pwd)
replay=${2:-${CARGO_TARGET_DIR:-$root/target}/release/ffvk-replay}
short=${SHORT:-20}
long=${LONG:-120}
work=$(mktemp -d)
trap 'kill ${xvfb_pid:-0} 2>/dev/null || true; rm -rf "$work"' EXIT
src="$root/crates/ffvk-replay/tests/c"
cp "$src/common.h" "$work/"
declare -A flags=([whole]="" [no_sphere]="-DNO_SPHERE" [no_face_draws]="-DNO_FACE_DRAWS"
  [clears_copies]="-DNO_SPHERE -DNO_FACE_DRAWS -DNO_VIEW_ENV")
variants=(whole no_sphere no_face_draws clears_copies)
for v in "${variants[@]}"; do
  # shellcheck disable=SC2086 # flags are words
  cc -O2 -DW=1024 -DH=768 -DCM=512 ${flags[$v]} -o "$work/$v" "$src/cubemap.c" -lEGL -lGL -lm
  for n in $short $long; do
    (cd "$work" && apitrace trace --api egl -o "$work/$v.$n.trace" "./$v" "$n" >/dev/null 2>&1)
  done
done
display=":$((200 + $$ % 500))"
Xvfb "$display" -screen 0 1280x1024x24 -nolisten tcp >/dev/null 2>&1 &
xvfb_pid=$!
sleep 1.5
cpu() { # who trace -> CPU seconds
  local t="$work/time"
  if [ "$1" = zink ]; then
    DISPLAY=$display LIBGL_ALWAYS_SOFTWARE=1 GALLIUM_DRIVER=zink /usr/bin/time -f "%U %S" -o "$t" \
      eglretrace -b "$2" >/dev/null 2>&1
  else
    /usr/bin/time -f "%U %S" -o "$t" "$replay" -b --no-validation "$2" >/dev/null 2>&1
  fi
  awk '{print $1 + $2}' "$t"
}
for ((r = 0; r < reps; r++)); do
  for v in "${variants[@]}"; do
    for who in ffvk zink; do
      a=$(cpu $who "$work/$v.$short.trace")
      b=$(cpu $who "$work/$v.$long.trace")
      echo "$v $who $(awk -v a="$a" -v b="$b" -v n=$((long - short)) 'BEGIN { printf "%.2f", (b - a) * 1000 / n }')"
    done
  done
done | tee "$work/results" >&2
python3 - "$work/results" <<'EOF'
import statistics, sys
from collections import defaultdict
runs = defaultdict(list)
for line in open(sys.argv[1]):
    v, who, ms = line.split()
    runs[(v, who)].append(float(ms))
med = {k: statistics.median(x) for k, x in runs.items()}
print(f"{'CPU ms/frame (median)':<38}  ffvk    zink   ffvk/zink")
rows = [(v, med[(v, "ffvk")], med[(v, "zink")]) for v in ("whole", "no_sphere", "no_face_draws", "clears_copies")]
for v, f, z in rows:
    print(f"{v:<38} {f:7.2f} {z:7.2f}   {f / z:.2f}")
d = lambda a, b, w: med[(a, w)] - med[(b, w)]
for name, a, b in (("sphere", "whole", "no_sphere"), ("capture draws", "whole", "no_face_draws"),
                   ("environment, all passes", "no_sphere", "clears_copies")):
    print(f"{name + ' (difference)':<38} {d(a, b, 'ffvk'):7.2f} {d(a, b, 'zink'):7.2f}")
w = med[("whole", "zink")]
print(f"whole without clears and copies: ffvk {med[('whole', 'ffvk')] - med[('clears_copies', 'ffvk')]:.2f} "
      f"= {(med[('whole', 'ffvk')] - med[('clears_copies', 'ffvk')]) / w:.2f}x zink's whole")
EOF
