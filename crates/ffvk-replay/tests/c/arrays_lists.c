/*
 * (c) Sphere-map texgen on a vertex-array sphere drawn with glDrawElements
 * (client memory, so apitrace records the arrays as blobs at draw time),
 * plus display lists holding immediate-mode geometry.  Two frames: the
 * second rotates the scene and replays the lists.
 */
#include "common.h"

#define W 128
#define H 128
#define SL 24
#define ST 12

static GLfloat pos[(SL + 1) * (ST + 1) * 3];
static GLfloat nrm[(SL + 1) * (ST + 1) * 3];
static GLfloat col[(SL + 1) * (ST + 1) * 4];
static GLushort idx[SL * ST * 6];

static void build_sphere(float r)
{
    int k = 0;
    for (int i = 0; i <= ST; ++i) {
        float t = (float)M_PI * i / ST;
        for (int j = 0; j <= SL; ++j, ++k) {
            float p = 2.0f * (float)M_PI * j / SL;
            float x = sinf(t) * cosf(p), y = cosf(t), z = sinf(t) * sinf(p);
            nrm[k * 3] = x, nrm[k * 3 + 1] = y, nrm[k * 3 + 2] = z;
            pos[k * 3] = r * x, pos[k * 3 + 1] = r * y, pos[k * 3 + 2] = r * z;
            col[k * 4] = 0.6f + 0.4f * x, col[k * 4 + 1] = 0.8f, col[k * 4 + 2] = 0.6f + 0.4f * z, col[k * 4 + 3] = 1;
        }
    }
    int n = 0;
    for (int i = 0; i < ST; ++i)
        for (int j = 0; j < SL; ++j) {
            GLushort a = i * (SL + 1) + j, b = a + SL + 1;
            idx[n++] = a, idx[n++] = b, idx[n++] = a + 1;
            idx[n++] = a + 1, idx[n++] = b, idx[n++] = b + 1;
        }
}

static GLuint stripes_texture(void)
{
    static unsigned char px[64 * 64 * 3];
    for (int y = 0; y < 64; ++y)
        for (int x = 0; x < 64; ++x) {
            unsigned char *p = px + (y * 64 + x) * 3;
            int band = ((x + y) / 8) & 1;
            p[0] = band ? 230 : 40, p[1] = (unsigned char)(y * 4), p[2] = band ? 60 : 220;
        }
    GLuint t;
    glGenTextures(1, &t);
    glBindTexture(GL_TEXTURE_2D, t);
    glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
    glTexImage2D(GL_TEXTURE_2D, 0, GL_RGB, 64, 64, 0, GL_RGB, GL_UNSIGNED_BYTE, px);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_LINEAR);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_LINEAR);
    return t;
}

int main(void)
{
    setup(W, H);
    build_sphere(1.0f);
    GLuint tex = stripes_texture();

    /* Lists: a floor quad and a lit pyramid, compiled once. */
    GLuint base = glGenLists(2);
    glNewList(base, GL_COMPILE);
    glBegin(GL_QUADS);
    glColor3f(0.3f, 0.3f, 0.3f);
    glVertex3f(-3, -1.2f, -3), glVertex3f(-3, -1.2f, 3), glVertex3f(3, -1.2f, 3), glVertex3f(3, -1.2f, -3);
    glEnd();
    glEndList();
    glNewList(base + 1, GL_COMPILE);
    glBegin(GL_TRIANGLES);
    glColor3f(1, 0.5f, 0);
    glVertex3f(0, 1, 0), glVertex3f(-0.5f, 0, 0.5f), glVertex3f(0.5f, 0, 0.5f);
    glColor3f(0, 0.5f, 1);
    glVertex3f(0, 1, 0), glVertex3f(0.5f, 0, 0.5f), glVertex3f(0.5f, 0, -0.5f);
    glEnd();
    glEndList();
    check("lists");

    for (int frame = 0; frame < 2; ++frame) {
        glClearColor(0.05f, 0.05f, 0.1f, 1);
        glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
        glEnable(GL_DEPTH_TEST);
        glMatrixMode(GL_PROJECTION);
        glLoadIdentity();
        glFrustum(-0.5, 0.5, -0.5, 0.5, 1.0, 20.0);
        glMatrixMode(GL_MODELVIEW);
        glLoadIdentity();
        glTranslatef(0, 0, -5);
        glRotatef(20.0f + 25.0f * frame, 1, 0, 0);
        glRotatef(30.0f * frame, 0, 1, 0);

        glCallList(base);
        glPushMatrix();
        glTranslatef(1.6f, -1.2f, 0.5f);
        glCallList(base + 1);
        glPopMatrix();

        /* The sphere: client arrays, sphere-map texgen modulating vertex colours. */
        glEnableClientState(GL_VERTEX_ARRAY);
        glEnableClientState(GL_NORMAL_ARRAY);
        glEnableClientState(GL_COLOR_ARRAY);
        glVertexPointer(3, GL_FLOAT, 0, pos);
        glNormalPointer(GL_FLOAT, 0, nrm);
        glColorPointer(4, GL_FLOAT, 0, col);
        glBindTexture(GL_TEXTURE_2D, tex);
        glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_MODULATE);
        glTexGeni(GL_S, GL_TEXTURE_GEN_MODE, GL_SPHERE_MAP);
        glTexGeni(GL_T, GL_TEXTURE_GEN_MODE, GL_SPHERE_MAP);
        glEnable(GL_TEXTURE_GEN_S);
        glEnable(GL_TEXTURE_GEN_T);
        glEnable(GL_TEXTURE_2D);
        glDrawElements(GL_TRIANGLES, SL * ST * 6, GL_UNSIGNED_SHORT, idx);
        glDisable(GL_TEXTURE_2D);
        glDisable(GL_TEXTURE_GEN_S);
        glDisable(GL_TEXTURE_GEN_T);
        glDisableClientState(GL_COLOR_ARRAY);
        glDisableClientState(GL_NORMAL_ARRAY);

        /* A fan from the first few sphere vertices with glDrawArrays (an offset start). */
        glPushMatrix();
        glTranslatef(-1.8f, 0.8f, 0);
        glScalef(0.4f, 0.4f, 0.4f);
        glColor3f(1, 1, 0);
        glDrawArrays(GL_TRIANGLE_STRIP, SL + 1, 2 * (SL + 1));
        glPopMatrix();
        glDisableClientState(GL_VERTEX_ARRAY);
        check("frame");
        end_frame();
    }
    return 0;
}
