#!/usr/bin/env bash
# piglit's fixed-function tests traced on llvmpipe and judged on ffvk and zink (docs/PIGLIT.md).
#
# For each test of tools/piglit/tests.txt (written by tools/piglit/select.py): run it once
# under apitrace on Mesa llvmpipe (`-auto -fbo`, waffle's GLX platform under Xvfb: the
# surfaceless and x11_egl platforms load GL behind apitrace's back), then
# tools/piglit/judge.py replays the trace on llvmpipe, zink and ffvk and compares the
# pixels each glReadPixels probes. Results: OUT/tests/NAME/result.json, OUT/results.tsv and
# the Markdown table OUT/summary.md.
#
# Usage: tools/piglit/corpus.sh [OUT=target/piglit]
# Env: JOBS (2) tests at once; TESTS (extended regex on test names, default all) or
#      TESTS_FILE (a file of exact test names, one a line);
#      RETRACE=1 traces again even where OUT holds a trace, REJUDGE=1 judges again tests
#      that have a result.json; TRACE_TIMEOUT (60 s per test);
#      PIGLIT_REPLAY_TIMEOUT (120 s per replay); FFVK_REPLAY (target/debug/ffvk-replay:
#      built with cargo if missing); PIGLIT_VALIDATION=1 replays ffvk under validation.
# Installs piglit, apitrace and xvfb with apt-get when run as root and they are missing.
set -euo pipefail
root=$(cd "$(dirname "$0")/../.." && pwd)
out=${1:-$root/target/piglit}
mkdir -p "$out/tests"
out=$(cd "$out" && pwd)
jobs=${JOBS:-2}
export TRACE_TIMEOUT=${TRACE_TIMEOUT:-60}
bin=/usr/lib/x86_64-linux-gnu/piglit/bin

need_pkg() { # command or file, Debian package
  if ! command -v "$1" >/dev/null 2>&1 && [ ! -e "$1" ]; then
    [ "$(id -u)" = 0 ] || { echo "missing $1 (package $2); run as root to install" >&2; exit 1; }
    [ -n "${apt_updated:-}" ] || { apt-get update -qq >/dev/null && apt_updated=1; }
    DEBIAN_FRONTEND=noninteractive apt-get install -y -qq "$2" >/dev/null
  fi
}
need_pkg "$bin/depthfunc" piglit
need_pkg apitrace apitrace
need_pkg glretrace apitrace
need_pkg Xvfb xvfb

export FFVK_REPLAY=${FFVK_REPLAY:-$root/target/debug/ffvk-replay}
if [ ! -x "$FFVK_REPLAY" ]; then
  (cd "$root" && CARGO_INCREMENTAL=0 cargo build -q -p ffvk-replay)
fi

work=$(mktemp -d)
trap 'kill ${xvfb_pid:-0} 2>/dev/null || true; rm -rf "$work"' EXIT
export XDG_RUNTIME_DIR="$work/xdg"
mkdir -p "$XDG_RUNTIME_DIR"
# Xvfb picks a free display itself: a fixed number can be another session's server, which
# may go away in the middle of the run.
Xvfb -displayfd 3 -screen 0 1280x1024x24 -nolisten tcp 3>"$work/display" >/dev/null 2>&1 &
xvfb_pid=$!
for _ in $(seq 100); do [ -s "$work/display" ] && break; sleep 0.1; done
display=":$(head -1 "$work/display")"
export DISPLAY=$display PIGLIT_PLATFORM=glx bin root out

one() { # NAME<TAB>COMMAND ARGS
  local name=${1%%$'\t'*} cmd=${1#*$'\t'}
  local d="$out/tests/$(printf '%s' "$name" | tr -c 'A-Za-z0-9_.=-' '_')"
  mkdir -p "$d"
  printf '%s\n' "$name" > "$d/name.txt"
  if [ -n "${RETRACE:-}" ] || [ ! -e "$d/trace.trace" ]; then
    rm -f "$d/trace.trace"
    # shellcheck disable=SC2086 # cmd is the test's command line
    (cd "$d" && LIBGL_ALWAYS_SOFTWARE=1 GALLIUM_DRIVER=llvmpipe timeout -k 5 "$TRACE_TIMEOUT" \
      apitrace trace --api gl -o "$d/trace.trace" "$bin/"$cmd -auto -fbo > "$d/piglit.txt" 2>&1) || true
  fi
  # A test judged before is judged again only with REJUDGE=1 (or a new trace).
  if [ -n "${REJUDGE:-}${RETRACE:-}" ] || [ ! -e "$d/result.json" ]; then
    /usr/bin/python3 "$root/tools/piglit/judge.py" test "$d" || echo "$name: judge failed"
  fi
}
export -f one

start=$(date +%s)
select_tests() {
  if [ -n "${TESTS_FILE:-}" ]; then
    awk -F'\t' 'NR == FNR { want[$0]; next } ($1 in want)' "$TESTS_FILE" "$root/tools/piglit/tests.txt"
  else
    grep -E "^(${TESTS:-.*})"$'\t' "$root/tools/piglit/tests.txt"
  fi
}
select_tests | tr '\n' '\0' | xargs -0 -P "$jobs" -I{} bash -c 'one "$1"' _ {}
echo "corpus run: $(( $(date +%s) - start )) s with $jobs jobs" | tee "$out/time.txt"
/usr/bin/python3 "$root/tools/piglit/judge.py" summary "$out" > "$out/summary.md"
head -8 "$out/summary.md"
