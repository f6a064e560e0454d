/* GL_QUADS with four unrelated corner colours (smooth shading), the case where the
 * triangulation of a quad shows: a square, a trapezoid, and a quad strip of two quads;
 * plus the same colours on one quad through GL_POLYGON. 128x128 pbuffer; writes argv[1]. */
#include "common.h"

static void corner(int k) {
    static const float c[4][3] = {{1, 0, 0}, {0, 1, 0}, {0, 0, 1}, {1, 1, 1}};
    glColor3fv(c[k]);
}

int main(int argc, char **argv) {
    if (argc < 2) return 1;
    egl_setup(128, 128, 1);
    glClearColor(0, 0, 0, 1);
    glClear(GL_COLOR_BUFFER_BIT);
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    glOrtho(0, 128, 0, 128, -1, 1);
    glBegin(GL_QUADS);
    corner(0); glVertex2f(4, 4);
    corner(1); glVertex2f(60, 4);
    corner(2); glVertex2f(60, 60);
    corner(3); glVertex2f(4, 60);
    corner(0); glVertex2f(68, 4);
    corner(1); glVertex2f(124, 4);
    corner(2); glVertex2f(110, 60);
    corner(3); glVertex2f(82, 60);
    glEnd();
    glBegin(GL_QUAD_STRIP);
    for (int i = 0; i < 3; i++) {
        corner(i % 4); glVertex2f(4 + 28 * i, 68);
        corner((i + 2) % 4); glVertex2f(4 + 28 * i, 124);
    }
    glEnd();
    glBegin(GL_POLYGON);
    corner(0); glVertex2f(68, 68);
    corner(1); glVertex2f(124, 68);
    corner(2); glVertex2f(124, 124);
    corner(3); glVertex2f(68, 124);
    glEnd();
    check_gl("draw");
    write_ppm(argv[1], 128, 128);
    egl_teardown();
    return 0;
}
