#!/usr/bin/env bash
# Trace corpus for the replay benchmarks (docs/PERFORMANCE.md, "Traces").
#
# Traces, with `apitrace trace` on Mesa llvmpipe under Xvfb:
#  - the two benchmark scenes as C programs: the lecture's dynamic cube map
#    (crates/ffvk-replay/tests/c/cubemap.c at 1024x768, cm_size 512) and
#    10,000 immediate-mode quads (tools/corpus/quads.c); they draw a given number of frames;
#  - legacy fixed-function programs from Debian's packages (mesa-utils' glxgears,
#    xscreensaver-gl hacks), each run for a bounded time and stopped with SIGINT
#    (apitrace flushes on it), then cut with `apitrace trim --frames` to prefixes.
#
# Each program NAME gives NAME.1.trace (one frame: time to first frame), NAME.short.trace
# and NAME.long.trace (SHORT and LONG frames: the difference gives the steady-state
# per-frame cost). OUT/corpus.tsv lists name, API, frames of short/long, what it exercises.
#
# Usage: tools/trace_corpus.sh [OUT=target/corpus]
# Env: SECONDS_PER_PROGRAM (12), SHORT (20), LONG (120), BENCH_SHORT (10), BENCH_LONG (60),
#      PROGRAMS (space-separated subset of the names below).
# Installs missing Debian packages with apt-get when run as root.
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
out=${1:-$root/target/corpus}
secs=${SECONDS_PER_PROGRAM:-12}
short=${SHORT:-20}
long=${LONG:-120}
bshort=${BENCH_SHORT:-10}
blong=${BENCH_LONG:-60}
mkdir -p "$out"
out=$(cd "$out" && pwd)

# name | api (apitrace --api: gl = GLX, egl) | command (xscreensaver hacks: -window, no inter-frame delay) | what it exercises
hacks=/usr/libexec/xscreensaver
real_programs() {
  cat <<EOF
glxgears|gl|glxgears|display lists of gears, lighting, one swap per frame (GLX)
gears|egl|$hacks/gears -window -delay 0|xscreensaver gears: lit display lists + immediate mode
moebius|egl|$hacks/moebius -window -delay 0|immediate mode heavy: ants on a Moebius strip, many glBegin/glEnd, materials
pipes|egl|$hacks/pipes -window -delay 0|display lists, many small lit primitives, state changes
superquadrics|egl|$hacks/superquadrics -window -delay 0|immediate-mode quad strips, lighting
morph3d|egl|$hacks/morph3d -window -delay 0|immediate mode polyhedra, materials per face
glknots|egl|$hacks/glknots -window -delay 0|tube geometry in immediate mode, lighting
sierpinski3d|egl|$hacks/sierpinski3d -window -delay 0|display list of many tetrahedra
cubestorm|egl|$hacks/cubestorm -window -delay 0|many small lit cubes, state changes per cube
glmatrix|egl|$hacks/glmatrix -window -delay 0|many small textured quads, blending, fog
flyingtoasters|egl|$hacks/flyingtoasters -window -delay 0|textured models (display lists), texgen
lavalite|egl|$hacks/lavalite -window -delay 0|vertex arrays, texgen sphere map, blending
EOF
}

need_pkg() {
  # $1: command to look for, $2: Debian package providing it.
  if ! command -v "$1" >/dev/null 2>&1 && [ ! -e "$1" ]; then
    if [ "$(id -u)" = 0 ]; then
      echo "installing $2" >&2
      # Package lists may be absent on a fresh machine.
      [ -n "${apt_updated:-}" ] || { apt-get update -qq >/dev/null && apt_updated=1; }
      DEBIAN_FRONTEND=noninteractive apt-get install -y -qq --no-install-recommends "$2" >/dev/null
    else
      echo "missing $1 (package $2); run as root to install" >&2
      return 1
    fi
  fi
}
need_pkg cc gcc
need_pkg apitrace apitrace
need_pkg Xvfb xvfb
need_pkg glxgears mesa-utils
need_pkg "$hacks/gears" xscreensaver-gl
[ -e /usr/include/EGL/egl.h ] || need_pkg /usr/include/EGL/egl.h libegl-dev
[ -e /usr/include/GL/gl.h ] || need_pkg /usr/include/GL/gl.h libgl-dev

work=$(mktemp -d)
trap 'kill ${xvfb_pid:-0} 2>/dev/null || true; rm -rf "$work"' EXIT
export XDG_RUNTIME_DIR="$work/xdg"
mkdir -p "$XDG_RUNTIME_DIR"
display=":$((300 + $$ % 400))"
Xvfb "$display" -screen 0 1280x1024x24 -nolisten tcp >/dev/null 2>&1 &
xvfb_pid=$!
sleep 1.5
export DISPLAY=$display
# Trace on Mesa's GL rasteriser (what the traces are replayed against as the reference).
export LIBGL_ALWAYS_SOFTWARE=1 GALLIUM_DRIVER=llvmpipe

frames_of() { { apitrace info "$1" 2>/dev/null || true; } | sed -nE 's/.*"FramesCount": ([0-9]+).*/\1/p'; }
trim_to() { # raw, frames, dest
  apitrace trim --frames="0-$(($2 - 1))" -o "$3" "$1" >/dev/null 2>&1
}

# One line per program; a rerun with PROGRAMS replaces only the lines of the programs it traced.
[ -s "$out/corpus.tsv" ] || echo -e "name\tapi\tshort\tlong\twhat" > "$out/corpus.tsv"
tsv_put() { # name, rest of the line
  grep -v -P "^\Q$1\E\t" "$out/corpus.tsv" > "$work/tsv" || true
  echo -e "$1\t$2" >> "$work/tsv"
  cp "$work/tsv" "$out/corpus.tsv"
}
want() { [ -z "${PROGRAMS:-}" ] || [[ " $PROGRAMS " == *" $1 "* ]]; }

# --- the two benchmark scenes (deterministic frame counts, no trimming) ---
src="$root/crates/ffvk-replay/tests/c"
cp "$src/common.h" "$work/"
cc -O2 -DW=1024 -DH=768 -DCM=512 -o "$work/cubemap" "$src/cubemap.c" -lEGL -lGL -lm
cc -O2 -I"$src" -o "$work/quads" "$root/tools/corpus/quads.c" -lEGL -lGL -lm
for prog in cubemap quads; do
  want "bench-$prog" || continue
  if [ $prog = quads ]; then s=$bshort l=$blong; else s=$short l=$((long > 200 ? long : 200)); fi
  for n in 1:1 short:$s long:$l; do
    tag=${n%%:*} count=${n#*:}
    (cd "$work" && apitrace trace --api egl -o "$out/bench-$prog.$tag.trace" "./$prog" "$count" >/dev/null 2>&1)
  done
  what=$([ $prog = quads ] && echo "scene (b): 10,000 textured lit immediate-mode quads" ||
    echo "scene (a): dynamic cube map, 6 x glCopyTexImage2D 512 + reflection pass")
  tsv_put "bench-$prog" "egl\t$s\t$l\t$what"
  echo "bench-$prog: 1/$s/$l frames"
done

# --- real programs ---
while IFS='|' read -r name api cmd what; do
  want "$name" || continue
  bin=${cmd%% *}
  if ! command -v "$bin" >/dev/null 2>&1; then echo "$name: $bin missing, skipped"; continue; fi
  raw="$work/$name.raw.trace"
  # shellcheck disable=SC2086 # cmd is a command line
  (cd "$work" && timeout -s INT -k 5 "$secs" apitrace trace --api "$api" -o "$raw" $cmd >/dev/null 2>&1) || true
  n=$(frames_of "$raw")
  if [ -z "$n" ] || [ "$n" -le "$short" ]; then echo "$name: only ${n:-0} frames in ${secs}s, skipped"; continue; fi
  l=$((n - 1 < long ? n - 1 : long)) # the last frame may be cut by the signal
  trim_to "$raw" 1 "$out/$name.1.trace"
  trim_to "$raw" "$short" "$out/$name.short.trace"
  trim_to "$raw" "$l" "$out/$name.long.trace"
  rm -f "$raw"
  tsv_put "$name" "$api\t$short\t$l\t$what"
  echo "$name: $n frames traced, kept 1/$short/$l"
done < <(real_programs)
ls -la "$out"
