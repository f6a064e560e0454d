/* GL_TEXTURE_3D through the C ABI: a 4x4x3 RGB image read from client memory sized
 * exactly as GL reads it under UNPACK_IMAGE_HEIGHT 5, SKIP_IMAGES 1 and alignment 4
 * (rows of 12 bytes), a glTexSubImage3D slice and a glCopyTexSubImage3D, then quads whose
 * r coordinate walks through the slices (NEAREST and LINEAR). 96x64 pbuffer; writes argv[1]. */
#include "common.h"

static void quad(float x, float y, float r0, float r1) {
    glBegin(GL_QUADS);
    glTexCoord3f(0, 0, r0); glVertex2f(x, y);
    glTexCoord3f(1, 0, r1); glVertex2f(x + 48, y);
    glTexCoord3f(1, 1, r1); glVertex2f(x + 48, y + 32);
    glTexCoord3f(0, 1, r0); glVertex2f(x, y + 32);
    glEnd();
}

int main(int argc, char **argv) {
    if (argc < 2) return 1;
    egl_setup(96, 64, 1);
    glClearColor(0.1f, 0.2f, 0.3f, 1);
    glClear(GL_COLOR_BUFFER_BIT);
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    glOrtho(0, 96, 0, 64, -1, 1);
    /* (SKIP_IMAGES + depth - 1) images of 5 rows, then the last image's 4 rows: the last
     * row unpadded (4 texels x 3 bytes). */
    enum { ROW = 12, IMAGE = 5 * ROW, SIZE = (1 + 3 - 1) * IMAGE + 3 * ROW + 12 };
    unsigned char *px = malloc(SIZE);
    for (int i = 0; i < SIZE; i++) px[i] = (unsigned char)(i * 29 % 253);
    glPixelStorei(GL_UNPACK_IMAGE_HEIGHT, 5);
    glPixelStorei(GL_UNPACK_SKIP_IMAGES, 1);
    GLuint t;
    glGenTextures(1, &t);
    glBindTexture(GL_TEXTURE_3D, t);
    glTexImage3D(GL_TEXTURE_3D, 0, GL_RGB, 4, 4, 3, 0, GL_RGB, GL_UNSIGNED_BYTE, px);
    free(px);
    glPixelStorei(GL_UNPACK_IMAGE_HEIGHT, 0);
    glPixelStorei(GL_UNPACK_SKIP_IMAGES, 0);
    const unsigned char slice[2 * 2 * 4] = {255, 0, 0, 255, 0, 255, 0, 255, 0, 0, 255, 255, 255, 255, 0, 255};
    glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
    glTexSubImage3D(GL_TEXTURE_3D, 0, 1, 1, 2, 2, 2, 1, GL_RGBA, GL_UNSIGNED_BYTE, slice);
    glTexParameteri(GL_TEXTURE_3D, GL_TEXTURE_MIN_FILTER, GL_NEAREST);
    glTexParameteri(GL_TEXTURE_3D, GL_TEXTURE_MAG_FILTER, GL_NEAREST);
    glTexParameteri(GL_TEXTURE_3D, GL_TEXTURE_WRAP_R, GL_CLAMP_TO_EDGE);
    glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_REPLACE);
    glEnable(GL_TEXTURE_3D);
    quad(0, 0, 0, 1);
    glTexParameteri(GL_TEXTURE_3D, GL_TEXTURE_MAG_FILTER, GL_LINEAR);
    quad(48, 0, 0, 1);
    /* Pixels of the first quad into slice 0, drawn again above. */
    glCopyTexSubImage3D(GL_TEXTURE_3D, 0, 0, 0, 0, 10, 10, 4, 4);
    glTexParameteri(GL_TEXTURE_3D, GL_TEXTURE_MAG_FILTER, GL_NEAREST);
    quad(0, 32, 0, 0.4f);
    quad(48, 32, 0.6f, -0.2f);
    check_gl("draw");
    write_ppm(argv[1], 96, 64);
    egl_teardown();
    return 0;
}
