#!/bin/sh
# Every GL hack of Debian's xscreensaver-gl on ffvk's libGL under one Xvfb (docs/LIBGL.md,
# "Debian programs"). Usage:
#   tools/bench/scripts/xscreensaver_sweep.sh [SECONDS=8] [LIBDIR=target/debug/ffvk-libgl] [HACK ...]
# Each hack runs `-window` for SECONDS, then gets SIGINT. One line per hack:
#   NAME  runs|report|exit(RC)  first ffvk-libgl line (or the hack's own last stderr line)
# "runs": still running at the end, nothing reported; "report": still running, ffvk-libgl
# printed something; "exit": ended by itself before SECONDS. Validation is off (speed);
# FFVK_GL_ERRORS=1 is not set (a GL error the hack provokes still shows as its own failure).
set -u
SECS=${1:-8}
LIB=${2:-target/debug/ffvk-libgl}
if [ $# -ge 2 ]; then shift 2; else shift $#; fi
DIR=/usr/libexec/xscreensaver
[ -e "$LIB/libGL.so.1" ] || { echo "no $LIB/libGL.so.1 (cargo build -p ffvk-libgl, then docs/LIBGL.md's symlinks)"; exit 1; }
case $LIB in /*) ;; *) LIB=$PWD/$LIB ;; esac
HACKS=${*:-$(for f in "$DIR"/*; do ldd "$f" 2>/dev/null | grep -q 'libGL\.so\|libEGL\.so' && basename "$f"; done)}
DPY=:$((120 + $$ % 100))
Xvfb "$DPY" -screen 0 640x480x24 >/dev/null 2>&1 &
XPID=$!
trap 'kill $XPID 2>/dev/null' EXIT INT TERM
sleep 1
export DISPLAY=$DPY XDG_RUNTIME_DIR=${XDG_RUNTIME_DIR:-/tmp/xdg-$(id -u)}
mkdir -p "$XDG_RUNTIME_DIR"
ERR=$(mktemp)
for h in $HACKS; do
    LD_LIBRARY_PATH=$LIB FFVK_VALIDATION=0 timeout -s INT "$SECS" "$DIR/$h" -window >/dev/null 2>"$ERR"
    rc=$?
    first=$(grep -m1 '^ffvk-libgl:' "$ERR")
    if [ $rc -eq 124 ]; then
        if [ -n "$first" ]; then what=report; else what=runs; fi
    else
        what="exit($rc)"
        [ -n "$first" ] || first=$(tail -n1 "$ERR")
    fi
    printf '%s\t%s\t%s\n' "$h" "$what" "$first"
done
rm -f "$ERR"
