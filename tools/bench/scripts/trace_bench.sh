#!/usr/bin/env bash
# Trace benchmark: cm_demo's 7-pass dynamic cube map (cm_size 512,
# 1024x768) as a C program, traced with apitrace, replayed with `ffvk-replay -b` on
# lavapipe and with `eglretrace -b` on llvmpipe and on zink, interleaved, REPS times.
# Prints glretrace's "Rendered N frames in T secs" lines and the median fps per replayer.
# Needs: cc, apitrace (eglretrace), Xvfb. Usage: tools/bench/scripts/trace_bench.sh [REPS] [LOOPS]
set -euo pipefail
reps=${1:-3}
loops=${2:-20}
root=$(cd "$(dirname "$0")/../../.." && pwd)
work=$(mktemp -d)
trap 'kill ${xvfb_pid:-0} 2>/dev/null || true; rm -rf "$work"' EXIT
export XDG_RUNTIME_DIR="$work/xdg"
mkdir -p "$XDG_RUNTIME_DIR"
src="$root/crates/ffvk-replay/tests/c"
# Full-size variant of the replay test's cube-map program.
sed -e 's/^#define W 128/#define W 1024/' -e 's/^#define H 128/#define H 768/' -e 's/^#define CM 64/#define CM 512/' \
    "$src/cubemap.c" > "$work/cubemap.c"
cp "$src/common.h" "$work/"
cc -O2 -o "$work/cubemap" "$work/cubemap.c" -lEGL -lGL -lm
(cd "$work" && apitrace trace --api egl -o "$work/cube.trace" ./cubemap >/dev/null 2>&1)
cargo build --release -q -p ffvk-replay --manifest-path "$root/Cargo.toml"
replay="${CARGO_TARGET_DIR:-$root/target}/release/ffvk-replay"
display=":$((200 + $$ % 500))"
Xvfb "$display" -screen 0 1280x1024x24 -nolisten tcp >/dev/null 2>&1 &
xvfb_pid=$!
sleep 1.5
declare -A fps
for ((r = 0; r < reps; r++)); do
  line=$("$replay" -b --loop "$loops" "$work/cube.trace" 2>/dev/null | grep Rendered)
  echo "rep $r ffvk-replay (lavapipe): $line"; fps[ffvk]+="$(echo "$line" | sed -E 's/.*average of ([0-9.]+) fps.*/\1/') "
  line=$(DISPLAY=$display eglretrace -b --loop="$loops" "$work/cube.trace" 2>/dev/null | grep Rendered)
  echo "rep $r eglretrace llvmpipe: $line"; fps[llvmpipe]+="$(echo "$line" | sed -E 's/.*average of ([0-9.]+) fps.*/\1/') "
  line=$(DISPLAY=$display LIBGL_ALWAYS_SOFTWARE=1 GALLIUM_DRIVER=zink eglretrace -b --loop="$loops" "$work/cube.trace" 2>/dev/null | grep Rendered)
  echo "rep $r eglretrace zink: $line"; fps[zink]+="$(echo "$line" | sed -E 's/.*average of ([0-9.]+) fps.*/\1/') "
done
median() { tr ' ' '\n' | grep -v '^$' | sort -g | awk '{a[NR]=$1} END {print a[int((NR+1)/2)]}'; }
f=$(echo "${fps[ffvk]}" | median); l=$(echo "${fps[llvmpipe]}" | median); z=$(echo "${fps[zink]}" | median)
echo "median fps: ffvk-replay $f, eglretrace llvmpipe $l, eglretrace zink $z"
awk -v f="$f" -v l="$l" -v z="$z" 'BEGIN { printf "time ratio ffvk/zink %.2fx, ffvk/llvmpipe %.2fx\n", z / f, l / f }'
