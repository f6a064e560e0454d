/* GL 1.5 buffer objects the way GL 1.5-2.1 programs feed geometry: an interleaved
 * ARRAY_BUFFER (float xyz + ubyte rgba) drawn through pointer offsets with an
 * ELEMENT_ARRAY_BUFFER, glBufferSubData between draws, a colour buffer filled through
 * glMapBuffer, glInterleavedArrays from client memory, glMultiDrawArrays and glCallLists
 * with glListBase; a texture and a glDrawPixels image from a PIXEL_UNPACK_BUFFER and a
 * glReadPixels into a PIXEL_PACK_BUFFER. 128x128 pbuffer; writes argv[1]. */
#define GL_GLEXT_PROTOTYPES
#include "common.h"
#include <GL/glext.h>

struct vert { float x, y, z; unsigned char c[4]; };

static void quad(struct vert *v, float x0, float y0, float s, unsigned char r, unsigned char g) {
    float xs[4] = {x0, x0 + s, x0 + s, x0}, ys[4] = {y0, y0, y0 + s, y0 + s};
    for (int k = 0; k < 4; k++) {
        v[k].x = xs[k]; v[k].y = ys[k]; v[k].z = 0;
        v[k].c[0] = r; v[k].c[1] = g; v[k].c[2] = (unsigned char)(60 * k); v[k].c[3] = 255;
    }
}

int main(int argc, char **argv) {
    if (argc < 2) return 1;
    egl_setup(128, 128, 1);
    glClearColor(0.1f, 0.1f, 0.15f, 1);
    glClear(GL_COLOR_BUFFER_BIT);
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    glOrtho(0, 128, 0, 128, -1, 1);
    struct vert v[12];
    for (int i = 0; i < 3; i++) quad(v + 4 * i, 4 + 40 * i, 4, 32, (unsigned char)(250 - 80 * i), (unsigned char)(40 + 90 * i));
    unsigned short idx[12];
    for (int i = 0; i < 12; i++) idx[i] = (unsigned short)i;
    GLuint b[3];
    glGenBuffers(3, b);
    glBindBuffer(GL_ARRAY_BUFFER, b[0]);
    glBufferData(GL_ARRAY_BUFFER, sizeof v, v, GL_STATIC_DRAW);
    glBindBuffer(GL_ELEMENT_ARRAY_BUFFER, b[1]);
    glBufferData(GL_ELEMENT_ARRAY_BUFFER, sizeof idx, idx, GL_STATIC_DRAW);
    glEnableClientState(GL_VERTEX_ARRAY);
    glEnableClientState(GL_COLOR_ARRAY);
    glVertexPointer(3, GL_FLOAT, sizeof(struct vert), (const void *)0);
    glColorPointer(4, GL_UNSIGNED_BYTE, sizeof(struct vert), (const void *)12);
    glDrawElements(GL_TRIANGLE_FAN, 4, GL_UNSIGNED_SHORT, (const void *)0);
    glDrawRangeElements(GL_TRIANGLE_FAN, 4, 7, 4, GL_UNSIGNED_SHORT, (const void *)8);
    /* Move the third quad up and draw it, colours from a mapped second buffer. */
    for (int k = 8; k < 12; k++) v[k].y += 36;
    glBufferSubData(GL_ARRAY_BUFFER, 8 * sizeof(struct vert), 4 * sizeof(struct vert), v + 8);
    glBindBuffer(GL_ARRAY_BUFFER, b[2]);
    glBufferData(GL_ARRAY_BUFFER, 12 * 4, NULL, GL_DYNAMIC_DRAW);
    unsigned char *m = glMapBuffer(GL_ARRAY_BUFFER, GL_WRITE_ONLY);
    if (m)
        for (int i = 0; i < 48; i++) m[i] = (unsigned char)(i % 4 == 3 ? 255 : 30 + 5 * i);
    glUnmapBuffer(GL_ARRAY_BUFFER);
    glColorPointer(4, GL_UNSIGNED_BYTE, 0, (const void *)0);
    glDrawElements(GL_TRIANGLE_FAN, 4, GL_UNSIGNED_SHORT, (const void *)16);
    glBindBuffer(GL_ARRAY_BUFFER, 0);
    glBindBuffer(GL_ELEMENT_ARRAY_BUFFER, 0);
    glDeleteBuffers(3, b);
    /* Client memory again: glInterleavedArrays and glMultiDrawArrays. */
    float block[4 * 6];
    for (int k = 0; k < 4; k++) {
        float *p = block + 6 * k;
        p[0] = 0.2f * k; p[1] = 0.9f - 0.2f * k; p[2] = 0.5f;
        p[3] = 4 + 30.0f * (k == 1 || k == 2); p[4] = 80 + 30.0f * (k >= 2); p[5] = 0;
    }
    glInterleavedArrays(GL_C3F_V3F, 0, block);
    GLint first[2] = {0, 1};
    GLsizei count[2] = {3, 3};
    glMultiDrawArrays(GL_TRIANGLES, first, count, 2);
    glDisableClientState(GL_COLOR_ARRAY);
    glDisableClientState(GL_VERTEX_ARRAY);
    /* Display lists through glCallLists and glListBase. */
    GLuint base = glGenLists(3);
    for (int i = 0; i < 3; i++) {
        glNewList(base + i, GL_COMPILE);
        glColor3f(0.3f * i, 0.8f, 1 - 0.3f * i);
        glRectf(44 + 26.0f * i, 84, 66 + 26.0f * i, 120);
        glEndList();
    }
    glListBase(base);
    unsigned char names[3] = {0, 1, 2};
    glCallLists(3, GL_UNSIGNED_BYTE, names);
    /* Pixel buffers: a 2x2 texture and a 4x4 glDrawPixels image from an unpack buffer. */
    unsigned char px[64];
    for (int i = 0; i < 64; i++) px[i] = (unsigned char)(i % 4 == 3 ? 255 : 40 * (i % 7));
    GLuint pb[2];
    glGenBuffers(2, pb);
    glBindBuffer(GL_PIXEL_UNPACK_BUFFER, pb[0]);
    glBufferData(GL_PIXEL_UNPACK_BUFFER, sizeof px, px, GL_STATIC_DRAW);
    GLuint tex;
    glGenTextures(1, &tex);
    glBindTexture(GL_TEXTURE_2D, tex);
    glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA, 2, 2, 0, GL_RGBA, GL_UNSIGNED_BYTE, (const void *)16);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_NEAREST);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_NEAREST);
    glRasterPos2i(110, 4);
    glDrawPixels(4, 4, GL_RGBA, GL_UNSIGNED_BYTE, (const void *)0);
    glBindBuffer(GL_PIXEL_UNPACK_BUFFER, 0);
    glEnable(GL_TEXTURE_2D);
    glColor3f(1, 1, 1);
    glBegin(GL_QUADS);
    glTexCoord2f(0, 0); glVertex2f(4, 44);
    glTexCoord2f(1, 0); glVertex2f(36, 44);
    glTexCoord2f(1, 1); glVertex2f(36, 76);
    glTexCoord2f(0, 1); glVertex2f(4, 76);
    glEnd();
    glDisable(GL_TEXTURE_2D);
    /* Read a corner back through a pack buffer and draw it again elsewhere. */
    glBindBuffer(GL_PIXEL_PACK_BUFFER, pb[1]);
    glBufferData(GL_PIXEL_PACK_BUFFER, 8 * 8 * 4, NULL, GL_STREAM_READ);
    glReadPixels(4, 4, 8, 8, GL_RGBA, GL_UNSIGNED_BYTE, (void *)0);
    glBindBuffer(GL_PIXEL_PACK_BUFFER, 0);
    glBindBuffer(GL_PIXEL_UNPACK_BUFFER, pb[1]);
    glRasterPos2i(116, 110);
    glDrawPixels(8, 8, GL_RGBA, GL_UNSIGNED_BYTE, (const void *)0);
    glBindBuffer(GL_PIXEL_UNPACK_BUFFER, 0);
    check_gl("pack buffer");
    /* The same read 4 bytes further in no longer fits: INVALID_OPERATION. */
    glBindBuffer(GL_PIXEL_PACK_BUFFER, pb[1]);
    glReadPixels(4, 4, 8, 8, GL_RGBA, GL_UNSIGNED_BYTE, (void *)4);
    if (glGetError() != GL_INVALID_OPERATION) {
        fprintf(stderr, "vbo: glReadPixels past the pack buffer's end is not GL_INVALID_OPERATION\n");
        return 1;
    }
    glBindBuffer(GL_PIXEL_PACK_BUFFER, 0);
    glDeleteBuffers(2, pb);
    check_gl("draw");
    write_ppm(argv[1], 128, 128);
    egl_teardown();
    return 0;
}
