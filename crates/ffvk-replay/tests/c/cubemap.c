/*
 * (a) The lecture's 7-pass dynamic cube map: six passes render the
 * environment (six coloured cubes) from the centre, each copied into a cube
 * face with glCopyTexImage2D; the 7th draws a mirror sphere with
 * REFLECTION_MAP texgen.  cm_size 64, final image 128x128.  Mirrors
 * `dynamic_cube_scene` in tests/tests/envmap.rs.
 */
#include "common.h"

/* Overridable (-DW=1024 ...) for the benchmark corpus (tools/trace_corpus.sh). For the
 * per-pass cost breakdown (tools/bench/scripts/cubemap_passes.sh): -DNO_FACE_DRAWS leaves
 * the six capture passes' environment out, -DNO_VIEW_ENV the 7th pass's, -DNO_SPHERE the
 * mirror sphere; the clears and copies stay. */
#ifndef W
#define W 128
#endif
#ifndef H
#define H 128
#endif
#ifndef CM
#define CM 64
#endif

/* gluPerspective / gluLookAt without GLU (the trace sees the GL calls GLU makes). */
static void perspective(double fovy, double aspect, double n, double f)
{
    double t = n * tan(fovy * M_PI / 360.0);
    glFrustum(-t * aspect, t * aspect, -t, t, n, f);
}

static void look_at(double ex, double ey, double ez, double cx, double cy, double cz, double ux, double uy, double uz)
{
    double f[3] = {cx - ex, cy - ey, cz - ez};
    double fl = sqrt(f[0] * f[0] + f[1] * f[1] + f[2] * f[2]);
    for (int i = 0; i < 3; ++i)
        f[i] /= fl;
    double s[3] = {f[1] * uz - f[2] * uy, f[2] * ux - f[0] * uz, f[0] * uy - f[1] * ux};
    double sl = sqrt(s[0] * s[0] + s[1] * s[1] + s[2] * s[2]);
    for (int i = 0; i < 3; ++i)
        s[i] /= sl;
    double u[3] = {s[1] * f[2] - s[2] * f[1], s[2] * f[0] - s[0] * f[2], s[0] * f[1] - s[1] * f[0]};
    GLdouble m[16] = {s[0], u[0], -f[0], 0, s[1], u[1], -f[1], 0, s[2], u[2], -f[2], 0, 0, 0, 0, 1};
    glMultMatrixd(m);
    glTranslated(-ex, -ey, -ez);
}

static void environment(void)
{
    static const float cubes[6][2][3] = {
        {{3, 0, 0}, {1, 0.2f, 0.2f}},  {{-3, 0, 0}, {0.2f, 1, 1}}, {{0, 3, 0}, {0.2f, 1, 0.2f}},
        {{0, -3, 0}, {1, 0.2f, 1}},    {{0, 0, 3}, {0.2f, 0.2f, 1}}, {{0, 0, -3}, {1, 1, 0.2f}},
    };
    const float s = 0.7f;
    const float faces[6][4][3] = {
        {{s, -s, -s}, {s, s, -s}, {s, s, s}, {s, -s, s}},     {{-s, -s, s}, {-s, s, s}, {-s, s, -s}, {-s, -s, -s}},
        {{-s, s, -s}, {-s, s, s}, {s, s, s}, {s, s, -s}},     {{-s, -s, -s}, {s, -s, -s}, {s, -s, s}, {-s, -s, s}},
        {{-s, -s, s}, {s, -s, s}, {s, s, s}, {-s, s, s}},     {{s, -s, -s}, {-s, -s, -s}, {-s, s, -s}, {s, s, -s}},
    };
    for (int c = 0; c < 6; ++c) {
        glPushMatrix();
        glTranslatef(cubes[c][0][0], cubes[c][0][1], cubes[c][0][2]);
        glRotatef(30, 1, 1, 0);
        glBegin(GL_QUADS);
        for (int i = 0; i < 6; ++i) {
            float k = 0.6f + 0.08f * i;
            glColor3f(cubes[c][1][0] * k, cubes[c][1][1] * k, cubes[c][1][2] * k);
            for (int v = 0; v < 4; ++v)
                glVertex3fv(faces[i][v]);
        }
        glEnd();
        glPopMatrix();
    }
}

static void sphere(float r, int slices, int stacks)
{
    for (int i = 0; i < stacks; ++i) {
        float t0 = (float)M_PI * i / stacks, t1 = (float)M_PI * (i + 1) / stacks;
        glBegin(GL_QUAD_STRIP);
        for (int j = 0; j <= slices; ++j) {
            float p = 2.0f * (float)M_PI * j / slices;
            float ts[2] = {t0, t1};
            for (int k = 0; k < 2; ++k) {
                float x = sinf(ts[k]) * cosf(p), y = cosf(ts[k]), z = sinf(ts[k]) * sinf(p);
                glNormal3f(x, y, z);
                glVertex3f(r * x, r * y, r * z);
            }
        }
        glEnd();
    }
}

int main(int argc, char **argv)
{
    /* Frames to draw (the tests trace one; the benchmark corpus many). */
    int frames = argc > 1 ? atoi(argv[1]) : 1;
    setup(W, H);
    static const struct {
        double dir[3], up[3];
        GLenum face;
    } dirs[6] = {
        {{1, 0, 0}, {0, -1, 0}, GL_TEXTURE_CUBE_MAP_POSITIVE_X}, {{-1, 0, 0}, {0, -1, 0}, GL_TEXTURE_CUBE_MAP_NEGATIVE_X},
        {{0, 0, -1}, {0, -1, 0}, GL_TEXTURE_CUBE_MAP_NEGATIVE_Z}, {{0, 0, 1}, {0, -1, 0}, GL_TEXTURE_CUBE_MAP_POSITIVE_Z},
        {{0, 1, 0}, {0, 0, 1}, GL_TEXTURE_CUBE_MAP_POSITIVE_Y},  {{0, -1, 0}, {0, 0, -1}, GL_TEXTURE_CUBE_MAP_NEGATIVE_Y},
    };
    GLuint tex;
    glGenTextures(1, &tex);
    glBindTexture(GL_TEXTURE_CUBE_MAP, tex);
    glEnable(GL_DEPTH_TEST);
    for (int frame = 0; frame < frames; ++frame) {
        for (int i = 0; i < 6; ++i) {
            glClearColor(0.3f, 0.3f, 0.35f, 1);
            glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
            glViewport(0, 0, CM, CM);
            glMatrixMode(GL_PROJECTION);
            glLoadIdentity();
            perspective(90, 1, 0.1, 20);
            glMatrixMode(GL_MODELVIEW);
            glLoadIdentity();
            look_at(0, 0, 0, dirs[i].dir[0], dirs[i].dir[1], dirs[i].dir[2], dirs[i].up[0], dirs[i].up[1],
                    dirs[i].up[2]);
#ifndef NO_FACE_DRAWS
            environment();
#endif
            glCopyTexImage2D(dirs[i].face, 0, GL_RGB, 0, 0, CM, CM, 0);
        }
        check("faces");
        /* 7th pass: the mirror sphere from the viewpoint. */
        glClearColor(0, 0, 0, 1);
        glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
        glViewport(0, 0, W, H);
        glMatrixMode(GL_PROJECTION);
        glLoadIdentity();
        perspective(50, 1, 0.5, 30);
        glMatrixMode(GL_MODELVIEW);
        glLoadIdentity();
        look_at(0, 1, 7, 0, 0, 0, 0, 1, 0);
#ifndef NO_VIEW_ENV
        environment();
#endif
        glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_MODULATE);
        glTexParameteri(GL_TEXTURE_CUBE_MAP, GL_TEXTURE_WRAP_S, GL_CLAMP);
        glTexParameteri(GL_TEXTURE_CUBE_MAP, GL_TEXTURE_WRAP_T, GL_CLAMP);
        glTexParameteri(GL_TEXTURE_CUBE_MAP, GL_TEXTURE_MAG_FILTER, GL_LINEAR);
        glTexParameteri(GL_TEXTURE_CUBE_MAP, GL_TEXTURE_MIN_FILTER, GL_NEAREST);
        glTexGeni(GL_S, GL_TEXTURE_GEN_MODE, GL_REFLECTION_MAP);
        glTexGeni(GL_T, GL_TEXTURE_GEN_MODE, GL_REFLECTION_MAP);
        glTexGeni(GL_R, GL_TEXTURE_GEN_MODE, GL_REFLECTION_MAP);
        glEnable(GL_TEXTURE_GEN_S);
        glEnable(GL_TEXTURE_GEN_T);
        glEnable(GL_TEXTURE_GEN_R);
        glEnable(GL_TEXTURE_CUBE_MAP);
        glColor3f(1, 1, 1);
#ifndef NO_SPHERE
        sphere(1.8f, 48, 24);
#endif
        glDisable(GL_TEXTURE_GEN_S);
        glDisable(GL_TEXTURE_GEN_T);
        glDisable(GL_TEXTURE_GEN_R);
        glDisable(GL_TEXTURE_CUBE_MAP);
        check("sphere");
        end_frame();
    }
    return 0;
}
