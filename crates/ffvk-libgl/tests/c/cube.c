/* A textured, lit, spinning cube with a mipmapped checker texture, drawn from client
 * arrays with glDrawElements. The colour array is rewritten in place every frame without
 * calling glColorPointer again: C GL reads arrays at draw time, so the final frame must
 * show the final colours. 30 frames on a 256x256 pbuffer; writes argv[1]. */
#include "common.h"

#define W 256
#define H 256
#define TEX 128

static GLfloat pos[24 * 3], nrm[24 * 3], uv[24 * 2];
static GLubyte col[24 * 4];
static GLushort idx[36];

static void build_cube(void) {
    static const float n[6][3] = {{1, 0, 0}, {-1, 0, 0}, {0, 1, 0}, {0, -1, 0}, {0, 0, 1}, {0, 0, -1}};
    for (int f = 0; f < 6; f++) {
        float nx = n[f][0], ny = n[f][1], nz = n[f][2];
        /* Two axes spanning the face, chosen so the corners run counter-clockwise. */
        float u[3] = {ny + nz, 0, nx}, v[3];
        if (ny != 0) { u[0] = 1; u[1] = 0; u[2] = 0; }
        v[0] = ny * u[2] - nz * u[1];
        v[1] = nz * u[0] - nx * u[2];
        v[2] = nx * u[1] - ny * u[0];
        static const float c[4][2] = {{-1, -1}, {1, -1}, {1, 1}, {-1, 1}};
        for (int k = 0; k < 4; k++) {
            int i = f * 4 + k;
            for (int a = 0; a < 3; a++) {
                pos[i * 3 + a] = n[f][a] + c[k][0] * u[a] + c[k][1] * v[a];
                nrm[i * 3 + a] = n[f][a];
            }
            uv[i * 2] = (c[k][0] + 1) * 1.5f;
            uv[i * 2 + 1] = (c[k][1] + 1) * 1.5f;
        }
        GLushort q[6] = {0, 1, 2, 0, 2, 3};
        for (int k = 0; k < 6; k++) idx[f * 6 + k] = (GLushort)(f * 4 + q[k]);
    }
}

static void build_texture(void) {
    static GLubyte img[TEX * TEX * 4], next[TEX * TEX * 4];
    for (int y = 0; y < TEX; y++)
        for (int x = 0; x < TEX; x++) {
            int on = ((x / 16) + (y / 16)) & 1;
            GLubyte *p = img + (y * TEX + x) * 4;
            p[0] = on ? 250 : 40;
            p[1] = on ? 220 : 90;
            p[2] = on ? 120 : 200;
            p[3] = 255;
        }
    /* The mip chain by 2x2 box filtering, uploaded level by level (GL 1.0 style). */
    int size = TEX;
    for (int level = 0; size >= 1; level++, size /= 2) {
        glTexImage2D(GL_TEXTURE_2D, level, GL_RGBA, size, size, 0, GL_RGBA, GL_UNSIGNED_BYTE, img);
        int half = size / 2;
        for (int y = 0; y < half; y++)
            for (int x = 0; x < half; x++)
                for (int c = 0; c < 4; c++) {
                    int s = img[((2 * y) * size + 2 * x) * 4 + c] + img[((2 * y) * size + 2 * x + 1) * 4 + c] +
                            img[((2 * y + 1) * size + 2 * x) * 4 + c] + img[((2 * y + 1) * size + 2 * x + 1) * 4 + c];
                    next[(y * half + x) * 4 + c] = (GLubyte)((s + 2) / 4);
                }
        memcpy(img, next, sizeof next);
    }
}

int main(int argc, char **argv) {
    if (argc < 2) return 1;
    egl_setup(W, H, 1);
    build_cube();
    GLuint tex;
    glGenTextures(1, &tex);
    glBindTexture(GL_TEXTURE_2D, tex);
    glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
    build_texture();
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_LINEAR_MIPMAP_LINEAR);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_LINEAR);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_S, GL_REPEAT);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_T, GL_REPEAT);
    glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_MODULATE);
    check_gl("texture");

    glViewport(0, 0, W, H);
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    perspective(45.0, 1.0, 1.0, 20.0);
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
    const GLfloat light_pos[] = {2.0f, 3.0f, 4.0f, 0.0f};
    const GLfloat white[] = {1, 1, 1, 1}, dim[] = {0.2f, 0.2f, 0.2f, 1};
    glLightfv(GL_LIGHT0, GL_POSITION, light_pos);
    glLightfv(GL_LIGHT0, GL_DIFFUSE, white);
    glLightModelfv(GL_LIGHT_MODEL_AMBIENT, dim);
    glEnable(GL_LIGHTING);
    glEnable(GL_LIGHT0);
    glEnable(GL_COLOR_MATERIAL);
    glColorMaterial(GL_FRONT_AND_BACK, GL_AMBIENT_AND_DIFFUSE);
    glEnable(GL_DEPTH_TEST);
    glEnable(GL_CULL_FACE);
    glEnable(GL_TEXTURE_2D);
    glShadeModel(GL_SMOOTH);
    glClearColor(0.1f, 0.1f, 0.15f, 1.0f);

    glEnableClientState(GL_VERTEX_ARRAY);
    glEnableClientState(GL_NORMAL_ARRAY);
    glEnableClientState(GL_COLOR_ARRAY);
    glEnableClientState(GL_TEXTURE_COORD_ARRAY);
    glVertexPointer(3, GL_FLOAT, 0, pos);
    glNormalPointer(GL_FLOAT, 0, nrm);
    glColorPointer(4, GL_UNSIGNED_BYTE, 0, col);
    glTexCoordPointer(2, GL_FLOAT, 0, uv);
    check_gl("arrays");

    for (int frame = 0; frame < 30; frame++) {
        for (int i = 0; i < 24; i++) {
            col[i * 4 + 0] = (GLubyte)(128 + 127 * sin(0.3 * frame + i));
            col[i * 4 + 1] = (GLubyte)(128 + 127 * sin(0.2 * frame + 2 * i));
            col[i * 4 + 2] = (GLubyte)(128 + 127 * cos(0.1 * frame + i));
            col[i * 4 + 3] = 255;
        }
        glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
        glPushMatrix();
        glTranslatef(0.0f, 0.0f, -6.0f);
        glRotatef(7.0f * frame + 20.0f, 1.0f, 0.0f, 0.0f);
        glRotatef(11.0f * frame + 30.0f, 0.0f, 1.0f, 0.0f);
        glDrawElements(GL_TRIANGLES, 36, GL_UNSIGNED_SHORT, idx);
        glPopMatrix();
        check_gl("frame");
        eglSwapBuffers(dpy, surf);
    }
    write_ppm(argv[1], W, H);
    glDeleteTextures(1, &tex);
    egl_teardown();
    return 0;
}
