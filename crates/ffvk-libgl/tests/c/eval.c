/* Evaluators through the C ABI, the way the classic demos use them: a lit Bezier patch
 * (glMap2f with the control points in a float[4][4][3], AUTO_NORMAL, glMapGrid2f,
 * glEvalMesh2 FILL), a curve from glMap1d doubles drawn with glEvalCoord1fv inside
 * glBegin/glEnd, its control points as glEvalPoint1 points, and a display list holding
 * a glMap2f and a LINE mesh. glGetMapiv checks the order. 128x128 pbuffer; writes argv[1]. */
#include "common.h"

static GLfloat patch[4][4][3];
static const GLdouble curve[4][3] = {{-0.9, -0.9, 0}, {-0.3, 0.2, 0}, {0.3, -0.6, 0}, {0.9, -0.2, 0}};

int main(int argc, char **argv) {
    if (argc < 2) return 1;
    egl_setup(128, 128, 1);
    for (int i = 0; i < 4; i++)
        for (int j = 0; j < 4; j++) {
            patch[i][j][0] = -0.8f + 0.5f * (float)j;
            patch[i][j][1] = -0.2f + 0.35f * (float)i;
            patch[i][j][2] = ((i == 1 || i == 2) && (j == 1 || j == 2)) ? 0.8f : 0.0f;
        }
    glClearColor(0.1f, 0.1f, 0.15f, 1);
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    glEnable(GL_DEPTH_TEST);
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    glOrtho(-1, 1, -1, 1, -3, 3);
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
    glPushMatrix();
    glRotatef(-30, 1, 0, 0);
    GLfloat pos[4] = {0.5f, 0.8f, 1.0f, 0.0f}, diff[4] = {0.9f, 0.6f, 0.3f, 1};
    glEnable(GL_LIGHTING);
    glEnable(GL_LIGHT0);
    glLightfv(GL_LIGHT0, GL_POSITION, pos);
    glMaterialfv(GL_FRONT_AND_BACK, GL_AMBIENT_AND_DIFFUSE, diff);
    glMap2f(GL_MAP2_VERTEX_3, 0, 1, 3, 4, 0, 1, 12, 4, &patch[0][0][0]);
    glEnable(GL_MAP2_VERTEX_3);
    glEnable(GL_AUTO_NORMAL);
    glMapGrid2f(12, 0, 1, 12, 0, 1);
    glEvalMesh2(GL_FILL, 0, 12, 0, 12);
    glPopMatrix();
    glDisable(GL_LIGHTING);
    GLint order[2] = {0, 0};
    glGetMapiv(GL_MAP2_VERTEX_3, GL_ORDER, order);
    if (order[0] != 4 || order[1] != 4) die("glGetMapiv(ORDER)");

    glMap1d(GL_MAP1_VERTEX_3, 0.0, 1.0, 3, 4, &curve[0][0]);
    glEnable(GL_MAP1_VERTEX_3);
    glColor3f(1, 1, 0.3f);
    glLineWidth(2);
    glBegin(GL_LINE_STRIP);
    for (int i = 0; i <= 30; i++) {
        GLfloat u = (GLfloat)i / 30.0f;
        glEvalCoord1fv(&u);
    }
    glEnd();
    glPointSize(5);
    glColor3f(0.3f, 1, 1);
    glMapGrid1d(3, 0.0, 1.0);
    glBegin(GL_POINTS);
    for (int i = 0; i <= 3; i++) glEvalPoint1(i);
    glEnd();

    GLuint l = glGenLists(1);
    glNewList(l, GL_COMPILE);
    glMap2f(GL_MAP2_VERTEX_3, 0, 1, 3, 4, 0, 1, 12, 4, &patch[0][0][0]);
    glEvalMesh2(GL_LINE, 0, 12, 0, 12);
    glEndList();
    patch[0][0][2] = 5.0f; /* compiled already: no effect */
    glDisable(GL_DEPTH_TEST);
    glColor3f(1, 0.4f, 0.4f);
    glTranslatef(0.0f, -0.75f, 0.0f);
    glScalef(0.5f, 0.5f, 0.5f);
    glCallList(l);
    check_gl("draw");
    write_ppm(argv[1], 128, 128);
    egl_teardown();
    return 0;
}
