/*
 * Benchmark scene (b) of tools/bench as a C program, for the trace corpus
 * (tools/trace_corpus.sh): 10,000 textured (64x64 LINEAR, MODULATE), lit
 * (LIGHT0) quads of 8x8 pixels on a 1024x768 target, each its own
 * glBegin/glEnd.  Draws argv[1] frames (default 1).  Built against the
 * replay tests' common.h (EGL surfaceless, FBO render target, a swap per frame).
 */
#include "common.h"

#define W 1024
#define H 768
#define QUADS 10000
#define COLS 125

int main(int argc, char **argv)
{
    int frames = argc > 1 ? atoi(argv[1]) : 1;
    setup(W, H);
    /* The bench's checkerboard with a gradient, 64x64, cells of 8. */
    static unsigned char pix[64 * 64 * 4];
    for (int y = 0; y < 64; ++y)
        for (int x = 0; x < 64; ++x) {
            unsigned char *p = pix + (y * 64 + x) * 4;
            int on = ((x / 8) + (y / 8)) % 2 == 0;
            unsigned char r = (unsigned char)(x * 255 / 64);
            p[0] = on ? r : 30;
            p[1] = on ? 220 : r;
            p[2] = on ? 40 : 220;
            p[3] = 255;
        }
    GLuint tex;
    glGenTextures(1, &tex);
    glBindTexture(GL_TEXTURE_2D, tex);
    glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA, 64, 64, 0, GL_RGBA, GL_UNSIGNED_BYTE, pix);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_LINEAR);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_LINEAR);
    glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_MODULATE);
    glEnable(GL_TEXTURE_2D);
    glEnable(GL_LIGHTING);
    glEnable(GL_LIGHT0);
    static const float pos[4] = {0.3f, 0.5f, 1.0f, 0.0f}, dif[4] = {0.9f, 0.9f, 0.8f, 1.0f},
                       mat[4] = {0.8f, 0.8f, 0.8f, 1.0f};
    glLightfv(GL_LIGHT0, GL_POSITION, pos);
    glLightfv(GL_LIGHT0, GL_DIFFUSE, dif);
    glMaterialfv(GL_FRONT_AND_BACK, GL_AMBIENT_AND_DIFFUSE, mat);
    glViewport(0, 0, W, H);
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    glOrtho(0, W, 0, H, -1, 1);
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
    const float dx = (float)W / COLS, dy = (float)H / (QUADS / COLS);
    for (int frame = 0; frame < frames; ++frame) {
        glClearColor(0.1f, 0.1f, 0.15f, 1);
        glClear(GL_COLOR_BUFFER_BIT);
        for (int i = 0; i < QUADS; ++i) {
            float x = (float)(i % COLS) * dx, y = (float)(i / COLS) * dy;
            float nz = 0.5f + 0.5f * ((float)(i % 7) / 7.0f);
            glBegin(GL_QUADS);
            glNormal3f(0.3f, 0.2f, nz);
            glTexCoord2f(0, 0);
            glVertex2f(x, y);
            glTexCoord2f(1, 0);
            glVertex2f(x + dx - 1, y);
            glTexCoord2f(1, 1);
            glVertex2f(x + dx - 1, y + dy - 1);
            glTexCoord2f(0, 1);
            glVertex2f(x, y + dy - 1);
            glEnd();
        }
        check("quads");
        end_frame();
    }
    return 0;
}
