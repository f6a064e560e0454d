/* The lecture's 7-pass dynamic cube map: six passes render the environment from the
 * centre with a 90-degree frustum into the pbuffer and glCopyTexImage2D each into a cube
 * map face; the seventh draws the environment and a sphere reflecting it (texgen
 * GL_REFLECTION_MAP). 3 frames, the environment moving; 256x256 pbuffer; writes argv[1]. */
#include "common.h"

#define W 256
#define H 256
#define FACE 128

/* Column-major look-at rotation from the centre (eye at the origin). */
static void look(float fx, float fy, float fz, float ux, float uy, float uz) {
    float s[3] = {fy * uz - fz * uy, fz * ux - fx * uz, fx * uy - fy * ux};
    float u[3] = {s[1] * fz - s[2] * fy, s[2] * fx - s[0] * fz, s[0] * fy - s[1] * fx};
    GLfloat m[16] = {s[0], u[0], -fx, 0, s[1], u[1], -fy, 0, s[2], u[2], -fz, 0, 0, 0, 0, 1};
    glMultMatrixf(m);
}

static void box(float r, float g, float b) {
    glColor3f(r, g, b);
    glBegin(GL_QUADS);
    for (int f = 0; f < 6; f++) {
        int a = f / 2;
        float s = (f & 1) ? -1.0f : 1.0f;
        float c[4][2] = {{-1, -1}, {1, -1}, {1, 1}, {-1, 1}};
        float shade = 0.6f + 0.4f * (float)a / 2.0f;
        glColor3f(r * shade, g * shade, b * shade);
        for (int k = 0; k < 4; k++) {
            float p[3];
            p[a] = s;
            p[(a + 1) % 3] = c[k][0];
            p[(a + 2) % 3] = c[k][1] * s;
            glVertex3fv(p);
        }
    }
    glEnd();
}

/* The room (six differently coloured walls) and three orbiting boxes. */
static void environment(int frame) {
    static const float wall[6][3] = {{0.9f, 0.2f, 0.2f}, {0.2f, 0.8f, 0.3f}, {0.2f, 0.3f, 0.9f},
                                     {0.9f, 0.8f, 0.2f}, {0.8f, 0.3f, 0.8f}, {0.3f, 0.8f, 0.8f}};
    glBegin(GL_QUADS);
    for (int f = 0; f < 6; f++) {
        int a = f / 2;
        float s = (f & 1) ? -8.0f : 8.0f;
        for (int k = 0; k < 4; k++) {
            float c[4][2] = {{-8, -8}, {8, -8}, {8, 8}, {-8, 8}};
            float p[3];
            p[a] = s;
            p[(a + 1) % 3] = c[k][0];
            p[(a + 2) % 3] = c[k][1];
            /* A gradient across each wall so reflections show orientation; linear in
             * the position, so every triangulation of the quad interpolates it alike. */
#ifdef NONLINEAR_WALLS
            /* Not linear in the position: shows how the clipped quads are triangulated. */
            float t = 0.5f + 0.5f * (float)k / 3.0f;
#else
            float t = 0.5f + 0.5f * (c[k][0] + 8.0f) / 16.0f;
#endif
            glColor3f(wall[f][0] * t, wall[f][1] * t, wall[f][2] * t);
            glVertex3fv(p);
        }
    }
    glEnd();
    for (int i = 0; i < 3; i++) {
        glPushMatrix();
        glRotatef(40.0f * frame + 120.0f * i, 0, 1, 0);
        glTranslatef(3.5f, (float)(i - 1) * 1.5f, 0);
        glRotatef(25.0f * frame, 1, 1, 0);
        glScalef(0.6f, 0.6f, 0.6f);
        box(i == 0 ? 1.0f : 0.3f, i == 1 ? 1.0f : 0.3f, i == 2 ? 1.0f : 0.3f);
        glPopMatrix();
    }
}

int main(int argc, char **argv) {
    if (argc < 2) return 1;
    egl_setup(W, H, 1);
    GLuint cube;
    glGenTextures(1, &cube);
    glBindTexture(GL_TEXTURE_CUBE_MAP, cube);
    glTexParameteri(GL_TEXTURE_CUBE_MAP, GL_TEXTURE_MIN_FILTER, GL_LINEAR);
    glTexParameteri(GL_TEXTURE_CUBE_MAP, GL_TEXTURE_MAG_FILTER, GL_LINEAR);
    glTexParameteri(GL_TEXTURE_CUBE_MAP, GL_TEXTURE_WRAP_S, GL_CLAMP_TO_EDGE);
    glTexParameteri(GL_TEXTURE_CUBE_MAP, GL_TEXTURE_WRAP_T, GL_CLAMP_TO_EDGE);
    glEnable(GL_DEPTH_TEST);
    glClearColor(0, 0, 0, 1);
    check_gl("setup");
    /* Face order and up vectors of the cube map convention. */
    static const float dir[6][6] = {{1, 0, 0, 0, -1, 0}, {-1, 0, 0, 0, -1, 0}, {0, 1, 0, 0, 0, 1},
                                    {0, -1, 0, 0, 0, -1}, {0, 0, 1, 0, -1, 0}, {0, 0, -1, 0, -1, 0}};
    for (int frame = 0; frame < 3; frame++) {
        /* Passes 1-6: the environment seen from the sphere's centre. */
        glDisable(GL_TEXTURE_CUBE_MAP);
        glViewport(0, 0, FACE, FACE);
        glMatrixMode(GL_PROJECTION);
        glLoadIdentity();
        glFrustum(-0.5, 0.5, -0.5, 0.5, 0.5, 40.0);
        glMatrixMode(GL_MODELVIEW);
        for (int f = 0; f < 6; f++) {
            glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
            glLoadIdentity();
            look(dir[f][0], dir[f][1], dir[f][2], dir[f][3], dir[f][4], dir[f][5]);
            environment(frame);
            glCopyTexImage2D(GL_TEXTURE_CUBE_MAP_POSITIVE_X + f, 0, GL_RGB, 0, 0, FACE, FACE, 0);
            check_gl("face");
        }
        /* Pass 7: the scene from the camera, with the reflecting sphere. */
        glViewport(0, 0, W, H);
        glMatrixMode(GL_PROJECTION);
        glLoadIdentity();
        perspective(60.0, 1.0, 0.5, 40.0);
        glMatrixMode(GL_MODELVIEW);
        glLoadIdentity();
        glTranslatef(0, 0, -5);
        glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
        environment(frame);
        /* The camera only translates, so eye-space reflection vectors are world vectors. */
        glTexGeni(GL_S, GL_TEXTURE_GEN_MODE, GL_REFLECTION_MAP);
        glTexGeni(GL_T, GL_TEXTURE_GEN_MODE, GL_REFLECTION_MAP);
        glTexGeni(GL_R, GL_TEXTURE_GEN_MODE, GL_REFLECTION_MAP);
        glEnable(GL_TEXTURE_GEN_S);
        glEnable(GL_TEXTURE_GEN_T);
        glEnable(GL_TEXTURE_GEN_R);
        glEnable(GL_TEXTURE_CUBE_MAP);
        glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_REPLACE);
        sphere(1.5f, 32, 48);
        glDisable(GL_TEXTURE_GEN_S);
        glDisable(GL_TEXTURE_GEN_T);
        glDisable(GL_TEXTURE_GEN_R);
        check_gl("frame");
        eglSwapBuffers(dpy, surf);
    }
    write_ppm(argv[1], W, H);
    glDeleteTextures(1, &cube);
    egl_teardown();
    return 0;
}
