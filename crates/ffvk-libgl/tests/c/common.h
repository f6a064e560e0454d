/* Shared set-up for the ffvk-libgl test programs: a desktop-GL context through EGL
 * (surfaceless platform; a pbuffer of w x h, or no surface at all) and a PPM writer.
 * Nothing here knows which libGL/libEGL it runs on. */
#include <EGL/egl.h>
#include <EGL/eglext.h>
#include <GL/gl.h>
#include <GL/glext.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

static EGLDisplay dpy;
static EGLContext ctx;
static EGLSurface surf = EGL_NO_SURFACE;

static void die(const char *what) {
    fprintf(stderr, "%s failed (EGL error 0x%x)\n", what, eglGetError());
    exit(2);
}

static void check_gl(const char *where) {
    GLenum e = glGetError();
    if (e != GL_NO_ERROR) {
        fprintf(stderr, "GL error 0x%x at %s\n", e, where);
        exit(3);
    }
}

/* pbuffer != 0: a w x h pbuffer surface; else surfaceless (the program renders to an FBO). */
static void egl_setup(int w, int h, int pbuffer) {
    PFNEGLGETPLATFORMDISPLAYEXTPROC get_display =
        (PFNEGLGETPLATFORMDISPLAYEXTPROC)eglGetProcAddress("eglGetPlatformDisplayEXT");
    dpy = get_display ? get_display(EGL_PLATFORM_SURFACELESS_MESA, EGL_DEFAULT_DISPLAY, NULL)
                      : eglGetDisplay(EGL_DEFAULT_DISPLAY);
    if (dpy == EGL_NO_DISPLAY) die("eglGetPlatformDisplayEXT");
    if (!eglInitialize(dpy, NULL, NULL)) die("eglInitialize");
    if (!eglBindAPI(EGL_OPENGL_API)) die("eglBindAPI");
    const EGLint cfg_attribs[] = {EGL_RED_SIZE, 8, EGL_GREEN_SIZE, 8, EGL_BLUE_SIZE, 8,
                                  EGL_ALPHA_SIZE, 8, EGL_DEPTH_SIZE, 24,
                                  EGL_SURFACE_TYPE, EGL_PBUFFER_BIT,
                                  EGL_RENDERABLE_TYPE, EGL_OPENGL_BIT, EGL_NONE};
    EGLConfig cfg;
    EGLint n = 0;
    if (!eglChooseConfig(dpy, cfg_attribs, &cfg, 1, &n) || n < 1) die("eglChooseConfig");
    EGLint depth = 0;
    if (!eglGetConfigAttrib(dpy, cfg, EGL_DEPTH_SIZE, &depth) || depth < 24) die("eglGetConfigAttrib");
    ctx = eglCreateContext(dpy, cfg, EGL_NO_CONTEXT, NULL);
    if (ctx == EGL_NO_CONTEXT) die("eglCreateContext");
    if (pbuffer) {
        const EGLint pb_attribs[] = {EGL_WIDTH, w, EGL_HEIGHT, h, EGL_NONE};
        surf = eglCreatePbufferSurface(dpy, cfg, pb_attribs);
        if (surf == EGL_NO_SURFACE) die("eglCreatePbufferSurface");
    }
    if (!eglMakeCurrent(dpy, surf, surf, ctx)) die("eglMakeCurrent");
    fprintf(stderr, "GL_RENDERER: %s | GL_VERSION: %s\n", (const char *)glGetString(GL_RENDERER),
            (const char *)glGetString(GL_VERSION));
}

static void egl_teardown(void) {
    eglMakeCurrent(dpy, EGL_NO_SURFACE, EGL_NO_SURFACE, EGL_NO_CONTEXT);
    if (surf != EGL_NO_SURFACE) eglDestroySurface(dpy, surf);
    eglDestroyContext(dpy, ctx);
    eglTerminate(dpy);
}

/* Reads the bound framebuffer's w x h colour and writes it upright as binary PPM. */
__attribute__((unused)) static void write_ppm(const char *path, int w, int h) {
    unsigned char *rgba = malloc((size_t)w * h * 4);
    glPixelStorei(GL_PACK_ALIGNMENT, 4);
    glReadPixels(0, 0, w, h, GL_RGBA, GL_UNSIGNED_BYTE, rgba);
    check_gl("glReadPixels");
    FILE *f = fopen(path, "wb");
    if (!f) {
        perror(path);
        exit(4);
    }
    fprintf(f, "P6\n%d %d\n255\n", w, h);
    for (int y = h - 1; y >= 0; y--)
        for (int x = 0; x < w; x++) fwrite(rgba + ((size_t)y * w + x) * 4, 1, 3, f);
    fclose(f);
    free(rgba);
}

__attribute__((unused)) static void perspective(double fovy_deg, double aspect, double n, double f) {
    double t = n * tan(fovy_deg * M_PI / 360.0);
    glFrustum(-t * aspect, t * aspect, -t, t, n, f);
}

/* A unit sphere of stacks x slices quad strips with normals (immediate mode). */
__attribute__((unused)) static void sphere(float r, int stacks, int slices) {
    for (int i = 0; i < stacks; i++) {
        double a0 = M_PI * i / stacks - M_PI / 2, a1 = M_PI * (i + 1) / stacks - M_PI / 2;
        glBegin(GL_QUAD_STRIP);
        for (int j = 0; j <= slices; j++) {
            double b = 2 * M_PI * j / slices;
            double x0 = cos(a0) * cos(b), y0 = sin(a0), z0 = cos(a0) * sin(b);
            double x1 = cos(a1) * cos(b), y1 = sin(a1), z1 = cos(a1) * sin(b);
            glNormal3d(x1, y1, z1);
            glVertex3d(r * x1, r * y1, r * z1);
            glNormal3d(x0, y0, z0);
            glVertex3d(r * x0, r * y0, r * z0);
        }
        glEnd();
    }
}
