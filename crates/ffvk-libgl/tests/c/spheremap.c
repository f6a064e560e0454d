/* A sphere-mapped quad on a surfaceless context: a bulged 24x24 grid drawn from one
 * interleaved client array (position + normal, stride 24 bytes) with glDrawArrays into
 * a framebuffer object (colour texture + depth renderbuffer), texgen GL_SPHERE_MAP on S
 * and T over a procedural environment texture. 128x128; writes argv[1]. */
#include "common.h"

#define W 128
#define H 128
#define N 24
#define ENV 64

/* GL 3.0 / ARB_framebuffer_object entry points, through eglGetProcAddress as portable
 * programs load them. */
static PFNGLGENFRAMEBUFFERSPROC GenFramebuffers;
static PFNGLBINDFRAMEBUFFERPROC BindFramebuffer;
static PFNGLFRAMEBUFFERTEXTURE2DPROC FramebufferTexture2D;
static PFNGLFRAMEBUFFERRENDERBUFFERPROC FramebufferRenderbuffer;
static PFNGLCHECKFRAMEBUFFERSTATUSPROC CheckFramebufferStatus;
static PFNGLDELETEFRAMEBUFFERSPROC DeleteFramebuffers;
static PFNGLGENRENDERBUFFERSPROC GenRenderbuffers;
static PFNGLBINDRENDERBUFFERPROC BindRenderbuffer;
static PFNGLRENDERBUFFERSTORAGEPROC RenderbufferStorage;
static PFNGLDELETERENDERBUFFERSPROC DeleteRenderbuffers;

static void *proc(const char *name) {
    void *p = (void *)eglGetProcAddress(name);
    if (!p) {
        fprintf(stderr, "eglGetProcAddress(%s) = NULL\n", name);
        exit(6);
    }
    return p;
}

static void load_fbo_procs(void) {
    GenFramebuffers = (PFNGLGENFRAMEBUFFERSPROC)proc("glGenFramebuffers");
    BindFramebuffer = (PFNGLBINDFRAMEBUFFERPROC)proc("glBindFramebuffer");
    FramebufferTexture2D = (PFNGLFRAMEBUFFERTEXTURE2DPROC)proc("glFramebufferTexture2D");
    FramebufferRenderbuffer = (PFNGLFRAMEBUFFERRENDERBUFFERPROC)proc("glFramebufferRenderbuffer");
    CheckFramebufferStatus = (PFNGLCHECKFRAMEBUFFERSTATUSPROC)proc("glCheckFramebufferStatus");
    DeleteFramebuffers = (PFNGLDELETEFRAMEBUFFERSPROC)proc("glDeleteFramebuffers");
    GenRenderbuffers = (PFNGLGENRENDERBUFFERSPROC)proc("glGenRenderbuffers");
    BindRenderbuffer = (PFNGLBINDRENDERBUFFERPROC)proc("glBindRenderbuffer");
    RenderbufferStorage = (PFNGLRENDERBUFFERSTORAGEPROC)proc("glRenderbufferStorage");
    DeleteRenderbuffers = (PFNGLDELETERENDERBUFFERSPROC)proc("glDeleteRenderbuffers");
}

struct vert {
    GLfloat p[3], n[3];
};
static struct vert strip[N][(N + 1) * 2];

int main(int argc, char **argv) {
    if (argc < 2) return 1;
    egl_setup(W, H, 0);
    load_fbo_procs();
    GLuint fb, colour, depth, env;
    glGenTextures(1, &colour);
    glBindTexture(GL_TEXTURE_2D, colour);
    glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA, W, H, 0, GL_RGBA, GL_UNSIGNED_BYTE, NULL);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_NEAREST);
    GenRenderbuffers(1, &depth);
    BindRenderbuffer(GL_RENDERBUFFER, depth);
    RenderbufferStorage(GL_RENDERBUFFER, GL_DEPTH_COMPONENT24, W, H);
    GenFramebuffers(1, &fb);
    BindFramebuffer(GL_FRAMEBUFFER, fb);
    FramebufferTexture2D(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_TEXTURE_2D, colour, 0);
    FramebufferRenderbuffer(GL_FRAMEBUFFER, GL_DEPTH_ATTACHMENT, GL_RENDERBUFFER, depth);
    if (CheckFramebufferStatus(GL_FRAMEBUFFER) != GL_FRAMEBUFFER_COMPLETE) {
        fprintf(stderr, "framebuffer incomplete\n");
        return 5;
    }
    check_gl("fbo");

    /* The environment: a sky-to-ground gradient with a bright sun disc. */
    static GLubyte img[ENV * ENV * 3];
    for (int y = 0; y < ENV; y++)
        for (int x = 0; x < ENV; x++) {
            GLubyte *p = img + (y * ENV + x) * 3;
            float t = (float)y / (ENV - 1);
            float dx = x - 44.0f, dy = y - 40.0f;
            int sun = dx * dx + dy * dy < 49.0f;
            p[0] = sun ? 255 : (GLubyte)(60 + 120 * t);
            p[1] = sun ? 240 : (GLubyte)(90 + 100 * t);
            p[2] = sun ? 200 : (GLubyte)(40 + 200 * t);
        }
    glGenTextures(1, &env);
    glBindTexture(GL_TEXTURE_2D, env);
    glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
    glTexImage2D(GL_TEXTURE_2D, 0, GL_RGB, ENV, ENV, 0, GL_RGB, GL_UNSIGNED_BYTE, img);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_LINEAR);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_LINEAR);
    glTexGeni(GL_S, GL_TEXTURE_GEN_MODE, GL_SPHERE_MAP);
    glTexGeni(GL_T, GL_TEXTURE_GEN_MODE, GL_SPHERE_MAP);
    glEnable(GL_TEXTURE_GEN_S);
    glEnable(GL_TEXTURE_GEN_T);
    glEnable(GL_TEXTURE_2D);
    glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_REPLACE);
    check_gl("texture");

    /* The quad, bulged: normals tilt towards the edges like a lens. */
    for (int j = 0; j < N; j++)
        for (int i = 0; i <= N; i++)
            for (int k = 0; k < 2; k++) {
                struct vert *v = &strip[j][i * 2 + k];
                float x = -1.0f + 2.0f * i / N, y = -1.0f + 2.0f * (j + 1 - k) / N;
                float z = 0.5f * (1.0f - 0.5f * (x * x + y * y));
                float nx = 0.5f * x, ny = 0.5f * y, nz = 1.0f;
                float l = sqrtf(nx * nx + ny * ny + nz * nz);
                v->p[0] = x;
                v->p[1] = y;
                v->p[2] = z;
                v->n[0] = nx / l;
                v->n[1] = ny / l;
                v->n[2] = nz / l;
            }

    glViewport(0, 0, W, H);
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    perspective(50.0, 1.0, 1.0, 10.0);
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
    glTranslatef(0, 0, -3.2f);
    glRotatef(-25.0f, 1, 0, 0);
    glRotatef(20.0f, 0, 1, 0);
    glEnable(GL_DEPTH_TEST);
    glClearColor(0.05f, 0.05f, 0.05f, 1);
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    glEnableClientState(GL_VERTEX_ARRAY);
    glEnableClientState(GL_NORMAL_ARRAY);
    for (int j = 0; j < N; j++) {
        glVertexPointer(3, GL_FLOAT, sizeof(struct vert), strip[j][0].p);
        glNormalPointer(GL_FLOAT, sizeof(struct vert), strip[j][0].n);
        glDrawArrays(GL_TRIANGLE_STRIP, 0, (N + 1) * 2);
    }
    check_gl("draw");
    write_ppm(argv[1], W, H);
    BindFramebuffer(GL_FRAMEBUFFER, 0);
    DeleteFramebuffers(1, &fb);
    DeleteRenderbuffers(1, &depth);
    GLuint texs[2] = {colour, env};
    glDeleteTextures(2, texs);
    egl_teardown();
    return 0;
}
