#!/usr/bin/python3
"""Writes tools/piglit/tests.txt: the candidate fixed-function piglit tests.

Candidates are piglit's `!opengl 1.0` ... `!opengl 2.1` groups and the fixed-function
extension groups below, taken from Debian's piglit test list (opengl.xml.gz), minus
multisample variants, window-system tests (front buffer, swaps, overlapping windows) and
the few that only stress limits for minutes. Whether a candidate uses GLSL or ARB programs
is decided from its trace (piglit_corpus.sh marks those `glsl` and leaves them out of the
counts), not by name.

Usage: select.py [opengl.xml.gz] > tools/piglit/tests.txt   (lines: NAME<TAB>COMMAND ARGS)
"""
import gzip
import sys
import xml.etree.ElementTree as ET

LIST = sys.argv[1] if len(sys.argv) > 1 else "/usr/lib/x86_64-linux-gnu/piglit/tests/opengl.xml.gz"
GL_GROUPS = [f"!opengl {v}" for v in ("1.0", "1.1", "1.2", "1.3", "1.4", "1.5", "2.0", "2.1")]
EXT_GROUPS = [
    "arb_point_sprite", "arb_point_parameters", "ext_fog_coord", "nv_fog_distance",
    "ext_texture_env_combine", "arb_texture_env_crossbar", "nv_texture_env_combine4",
    "ext_texture_lod_bias", "arb_texture_rectangle", "arb_depth_texture",
    "arb_vertex_buffer_object", "arb_texture_cube_map", "arb_occlusion_query", "ext_packed_depth_stencil",
]
# Substrings of names left out (see the docstring).
SKIP = [
    "samples=", "depthstencil-default_fb", "read-front", "front-invalidate-back",
    "swapbuffers-behavior", "windowoverlap", "max-texture-size", "streaming-texture-leak",
    "ppgtt_memory_alignment", "tex3d-maxsize", "fpexceptions", "texwrap formats",
    "depthstencil-render-miplevels", "teximage-colors", "drawarrays-vertex-count",
    "fbo-generatemipmap-formats", "read-cache-stress-test", "vertex-program-two-side",
    "tex-miplevel-selection gl2", "fbo-maxsize",
    # one variant (clear) of each depth/stencil FBO format test
    "readpixels-float", "readpixels-24_8", "readpixels-32f", "drawpixels-float", "drawpixels-24_8",
    "drawpixels-32f", "-blit", "-tex1d", "gl_stencil_index1-", "gl_stencil_index4-",
    "gl_stencil_index16-", "gl_depth_component32-",
]


def main():
    root = ET.parse(gzip.open(LIST)).getroot()
    for e in root:
        name = e.get("name")
        parts = name.split("@")
        if len(parts) < 3 or parts[0] != "spec" or parts[1] not in GL_GROUPS + EXT_GROUPS:
            continue
        if any(s in name for s in SKIP):
            continue
        opts = {o.get("name"): o.get("value") for o in e.findall("option")}
        cmd = eval(opts["command"])  # a Python list literal in piglit's XML
        print(f"{parts[1]}@{parts[2]}\t{' '.join(a for a in cmd if a)}")


main()
