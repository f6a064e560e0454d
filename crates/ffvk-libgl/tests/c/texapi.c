/* Texture and buffer calls ported programs use: glGetTexImage into client memory (an RGBA
 * texture read back as LUMINANCE, drawn again as a luminance texture) and into a
 * PIXEL_PACK_BUFFER read through glMapBufferRange, glTexStorage2D levels filled with
 * glTexSubImage2D, and vertex colours written through glMapBufferRange with an explicit
 * flush. 64x64 pbuffer; writes argv[1]. */
#define GL_GLEXT_PROTOTYPES
#include "common.h"
#include <GL/glext.h>

static void textured_quad(float x0, float y0, float s) {
    glBegin(GL_QUADS);
    glTexCoord2f(0, 0); glVertex2f(x0, y0);
    glTexCoord2f(1, 0); glVertex2f(x0 + s, y0);
    glTexCoord2f(1, 1); glVertex2f(x0 + s, y0 + s);
    glTexCoord2f(0, 1); glVertex2f(x0, y0 + s);
    glEnd();
}

static void nearest(void) {
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_NEAREST);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_NEAREST);
}

int main(int argc, char **argv) {
    if (argc < 2) return 1;
    egl_setup(64, 64, 1);
    glClearColor(0.1f, 0.1f, 0.2f, 1);
    glClear(GL_COLOR_BUFFER_BIT);
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    glOrtho(0, 64, 0, 64, -1, 1);
    unsigned char px[8 * 8 * 4];
    for (int i = 0; i < 64; i++) {
        px[4 * i] = (unsigned char)(i * 4); px[4 * i + 1] = (unsigned char)(255 - i * 3);
        px[4 * i + 2] = (unsigned char)(i * 37 % 256); px[4 * i + 3] = 255;
    }
    GLuint t[4];
    glGenTextures(4, t);
    glBindTexture(GL_TEXTURE_2D, t[0]);
    nearest();
    glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA, 8, 8, 0, GL_RGBA, GL_UNSIGNED_BYTE, px);
    unsigned char lum[64];
    glGetTexImage(GL_TEXTURE_2D, 0, GL_LUMINANCE, GL_UNSIGNED_BYTE, lum);
    glBindTexture(GL_TEXTURE_2D, t[1]);
    nearest();
    glTexImage2D(GL_TEXTURE_2D, 0, GL_LUMINANCE, 8, 8, 0, GL_LUMINANCE, GL_UNSIGNED_BYTE, lum);
    /* Through a pack buffer: BGRA, read back with a mapped range. */
    GLuint pb;
    glGenBuffers(1, &pb);
    glBindBuffer(GL_PIXEL_PACK_BUFFER, pb);
    glBufferData(GL_PIXEL_PACK_BUFFER, 16 + sizeof px, NULL, GL_STREAM_READ);
    glBindTexture(GL_TEXTURE_2D, t[0]);
    glGetTexImage(GL_TEXTURE_2D, 0, GL_BGRA, GL_UNSIGNED_BYTE, (void *)16);
    const unsigned char *m = glMapBufferRange(GL_PIXEL_PACK_BUFFER, 16, sizeof px, GL_MAP_READ_BIT);
    unsigned char bgra[sizeof px];
    for (unsigned i = 0; i < sizeof px; i++) bgra[i] = m ? m[i] : 0;
    glUnmapBuffer(GL_PIXEL_PACK_BUFFER);
    glBindBuffer(GL_PIXEL_PACK_BUFFER, 0);
    glDeleteBuffers(1, &pb);
    glBindTexture(GL_TEXTURE_2D, t[2]);
    nearest();
    glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA, 8, 8, 0, GL_RGBA, GL_UNSIGNED_BYTE, bgra);
    /* Immutable storage, level 0 filled by glTexSubImage2D. */
    glBindTexture(GL_TEXTURE_2D, t[3]);
    glTexStorage2D(GL_TEXTURE_2D, 4, GL_RGBA8, 8, 8);
    nearest();
    glTexSubImage2D(GL_TEXTURE_2D, 0, 0, 0, 8, 8, GL_RGBA, GL_UNSIGNED_BYTE, bgra);
    glEnable(GL_TEXTURE_2D);
    glColor3f(1, 1, 1);
    for (int i = 0; i < 4; i++) {
        glBindTexture(GL_TEXTURE_2D, t[i]);
        textured_quad(16 * i, 34, 16); /* 2 pixels per texel: no sampling ties */
    }
    glDisable(GL_TEXTURE_2D);
    glDeleteTextures(4, t);
    /* Vertex colours written through a mapped range with an explicit flush. */
    float pos[8] = {4, 4, 60, 4, 60, 30, 4, 30};
    GLuint vb;
    glGenBuffers(1, &vb);
    glBindBuffer(GL_ARRAY_BUFFER, vb);
    glBufferData(GL_ARRAY_BUFFER, sizeof pos + 16, NULL, GL_DYNAMIC_DRAW);
    glBufferSubData(GL_ARRAY_BUFFER, 0, sizeof pos, pos);
    unsigned char *c = glMapBufferRange(GL_ARRAY_BUFFER, sizeof pos, 16,
                                        GL_MAP_WRITE_BIT | GL_MAP_FLUSH_EXPLICIT_BIT | GL_MAP_INVALIDATE_RANGE_BIT);
    if (c)
        for (int i = 0; i < 16; i++) c[i] = (unsigned char)(i % 4 == 3 ? 255 : 40 + 50 * (i % 4) + 10 * i);
    glFlushMappedBufferRange(GL_ARRAY_BUFFER, 0, 16);
    glUnmapBuffer(GL_ARRAY_BUFFER);
    glEnableClientState(GL_VERTEX_ARRAY);
    glEnableClientState(GL_COLOR_ARRAY);
    glVertexPointer(2, GL_FLOAT, 0, (const void *)0);
    glColorPointer(4, GL_UNSIGNED_BYTE, 0, (const void *)sizeof pos);
    glDrawArrays(GL_QUADS, 0, 4);
    glDisableClientState(GL_VERTEX_ARRAY);
    glDisableClientState(GL_COLOR_ARRAY);
    glBindBuffer(GL_ARRAY_BUFFER, 0);
    glDeleteBuffers(1, &vb);
    check_gl("draw");
    write_ppm(argv[1], 64, 64);
    egl_teardown();
    return 0;
}
