#!/bin/sh
# glxgears frame rate on ffvk's libGL vs Mesa's zink and llvmpipe, side by side under one
# Xvfb (the libGL frame-rate comparison of docs/PERFORMANCE.md). Usage:
#   tools/bench/scripts/glxgears_bench.sh [REPS=3] [SECONDS=11] [LIBDIR=target/release/ffvk-libgl] [NAME=DIR ...]
# Each repetition runs every libGL in turn for SECONDS (glxgears prints FPS every 5 s; the
# first report includes start-up and is dropped); prints one line per run and the medians.
# Extra NAME=DIR arguments add other ffvk-libgl builds (before/after comparisons);
# NAME=DIR,VAR=VALUE[,VAR=VALUE] runs that build with extra environment (e.g.
# swapchain=target/release/ffvk-libgl,FFVK_PRESENT=swapchain: the earlier present path).
set -eu
REPS=${1:-3}
SECS=${2:-11}
LIB=${3:-target/release/ffvk-libgl}
if [ $# -ge 3 ]; then shift 3; else shift $#; fi
dir_of() { r=${1#*=}; echo "${r%%,*}"; }
env_of() { r=${1#*=}; case $r in *,*) echo "${r#*,}" | tr ',' ' ' ;; esac; }
for d in "$LIB" $(for e in "$@"; do dir_of "$e"; done); do
    [ -e "$d/libGL.so.1" ] || { echo "no $d/libGL.so.1"; exit 1; }
done
[ -e "$LIB/libGL.so.1" ] || { echo "no $LIB/libGL.so.1 (cargo build --release -p ffvk-libgl, then the symlinks of docs/LIBGL.md)"; exit 1; }
DPY=:$((90 + $$ % 100))
Xvfb "$DPY" -screen 0 640x480x24 >/dev/null 2>&1 &
XPID=$!
trap 'kill $XPID 2>/dev/null' EXIT INT TERM
sleep 1
export DISPLAY=$DPY XDG_RUNTIME_DIR=${XDG_RUNTIME_DIR:-/tmp/xdg-$(id -u)}
mkdir -p "$XDG_RUNTIME_DIR"
OUT=$(mktemp -d)
run() { # name, then env assignments
    name=$1; shift
    env "$@" timeout -s INT "$SECS" glxgears 2>/dev/null | grep -o '[0-9.]* FPS' | sed -n '2,$p' | cut -d' ' -f1 >>"$OUT/$name" || true
}
abs() { case $1 in /*) echo "$1" ;; *) echo "$PWD/$1" ;; esac; }
r=0
while [ $r -lt "$REPS" ]; do
    run zink LIBGL_ALWAYS_SOFTWARE=1 GALLIUM_DRIVER=zink
    run ffvk LD_LIBRARY_PATH="$(abs "$LIB")" FFVK_VALIDATION=0
    for extra in "$@"; do
        # shellcheck disable=SC2046
        run "${extra%%=*}" LD_LIBRARY_PATH="$(abs "$(dir_of "$extra")")" FFVK_VALIDATION=0 $(env_of "$extra")
    done
    run llvmpipe LIBGL_ALWAYS_SOFTWARE=1 GALLIUM_DRIVER=llvmpipe
    r=$((r + 1))
done
for f in "$OUT"/*; do
    printf '%-10s median %8.1f FPS  (%s)\n' "$(basename "$f")" \
        "$(sort -n "$f" | awk '{a[NR]=$1} END {print (NR%2 ? a[(NR+1)/2] : (a[NR/2]+a[NR/2+1])/2)}')" \
        "$(tr '\n' ' ' <"$f")"
done
rm -rf "$OUT"
