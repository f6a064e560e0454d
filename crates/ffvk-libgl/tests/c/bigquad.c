/* One smooth-shaded GL_QUADS quad with four unrelated corner colours that crosses the
 * view volume (corners at +-3 under glOrtho(-2, 2, ...)): llvmpipe clips it and its
 * interpolation then follows the q1-q3 diagonal, where an unclipped quad follows q0-q2.
 * 128x128 pbuffer; writes argv[1]. */
#include "common.h"

int main(int argc, char **argv) {
    if (argc < 2) return 1;
    egl_setup(128, 128, 1);
    glClearColor(0, 0, 0, 1);
    glClear(GL_COLOR_BUFFER_BIT);
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    glOrtho(-2, 2, -2, 2, -1, 1);
    static const float c[4][3] = {{1, 0, 0}, {0, 1, 0}, {0, 0, 1}, {1, 1, 1}};
    static const float p[4][2] = {{-3, -3}, {3, -3}, {3, 3}, {-3, 3}};
    glBegin(GL_QUADS);
    for (int k = 0; k < 4; k++) {
        glColor3fv(c[k]);
        glVertex2fv(p[k]);
    }
    glEnd();
    check_gl("draw");
    write_ppm(argv[1], 128, 128);
    egl_teardown();
    return 0;
}
