/* EGL surface and context queries on X11 (eglQuerySurface, eglQueryContext: EGL 1.5
 * sections 3.5.6, 3.7.4) of a window surface of a stencil-less config and pbuffers of a
 * stencil config (EGL_LARGEST_PBUFFER given) and the stencil-less one; then a share group
 * whose contexts have different configs, each current on its own config's pbuffer (its
 * GL_STENCIL_BITS, the shared texture and list), and reads from another pbuffer than the
 * one drawn (eglMakeCurrent with read != draw). Config ids differ between
 * implementations, so an id is printed as the config it names. One line per answer; the
 * test compares ffvk's lines with Mesa's. Run under Xvfb. */
#include <EGL/egl.h>
#include <EGL/eglext.h>

#include "xcommon.h"

static EGLDisplay dpy;
static EGLint id_s, id_n;

static EGLConfig choose(EGLint stencil) {
    EGLint attribs[] = {EGL_SURFACE_TYPE, EGL_WINDOW_BIT | EGL_PBUFFER_BIT, EGL_RENDERABLE_TYPE, EGL_OPENGL_BIT,
                        EGL_RED_SIZE, 8, EGL_GREEN_SIZE, 8, EGL_BLUE_SIZE, 8, EGL_DEPTH_SIZE, 16,
                        EGL_STENCIL_SIZE, stencil, EGL_NONE};
    EGLConfig cfg;
    EGLint n = 0;
    if (!eglChooseConfig(dpy, attribs, &cfg, 1, &n) || n < 1) fail("eglChooseConfig");
    return cfg;
}

static const char *which(EGLint id) { return id == id_s ? "stencil" : id == id_n ? "nostencil" : "another config"; }

static EGLint surface(EGLSurface s, EGLint attrib) {
    EGLint v = 0x7777;
    if (!eglQuerySurface(dpy, s, attrib, &v)) printf("  eglQuerySurface(0x%x) failed: 0x%x\n", attrib, eglGetError());
    return v;
}

static void print_surface(const char *name, EGLSurface s) {
    printf("%s: CONFIG_ID %s, WIDTH %d, HEIGHT %d, LARGEST_PBUFFER %d\n", name, which(surface(s, EGL_CONFIG_ID)),
           surface(s, EGL_WIDTH), surface(s, EGL_HEIGHT), surface(s, EGL_LARGEST_PBUFFER));
    printf("%s: RENDER_BUFFER 0x%x, TEXTURE_FORMAT 0x%x, TEXTURE_TARGET 0x%x, MIPMAP_TEXTURE %d\n", name,
           surface(s, EGL_RENDER_BUFFER), surface(s, EGL_TEXTURE_FORMAT), surface(s, EGL_TEXTURE_TARGET),
           surface(s, EGL_MIPMAP_TEXTURE));
}

static void print_context(const char *name, EGLContext c) {
    EGLint id = -1, type = -1, rb = -1;
    eglQueryContext(dpy, c, EGL_CONFIG_ID, &id);
    eglQueryContext(dpy, c, EGL_CONTEXT_CLIENT_TYPE, &type);
    eglQueryContext(dpy, c, EGL_RENDER_BUFFER, &rb);
    printf("%s: CONFIG_ID %s, CLIENT_TYPE 0x%x, RENDER_BUFFER 0x%x\n", name, which(id), type, rb);
}

static void print_current(const char *name, EGLSurface s) {
    GLint bits = -1;
    glGetIntegerv(GL_STENCIL_BITS, &bits);
    printf("%s: GL_STENCIL_BITS %d, draw surface %s, read surface %s\n", name, bits,
           eglGetCurrentSurface(EGL_DRAW) == s ? "it" : "another",
           eglGetCurrentSurface(EGL_READ) == s ? "it" : "another");
    check_gl(name);
}

int main(void) {
    Display *x = XOpenDisplay(NULL);
    if (!x) fail("no X display");
    dpy = eglGetPlatformDisplay(EGL_PLATFORM_X11_KHR, x, NULL);
    if (dpy == EGL_NO_DISPLAY || !eglInitialize(dpy, NULL, NULL)) fail("eglInitialize");
    if (!eglBindAPI(EGL_OPENGL_API)) fail("eglBindAPI");
    EGLConfig cs = choose(8), cn = choose(0);
    EGLint ss = -1, sn = -1;
    eglGetConfigAttrib(dpy, cs, EGL_CONFIG_ID, &id_s);
    eglGetConfigAttrib(dpy, cn, EGL_CONFIG_ID, &id_n);
    eglGetConfigAttrib(dpy, cs, EGL_STENCIL_SIZE, &ss);
    eglGetConfigAttrib(dpy, cn, EGL_STENCIL_SIZE, &sn);
    printf("configs: stencil %d and %d, ids %s\n", ss, sn, id_s == id_n ? "equal" : "differ");

    /* A window surface of the stencil-less config. */
    EGLint vid = 0;
    eglGetConfigAttrib(dpy, cn, EGL_NATIVE_VISUAL_ID, &vid);
    XVisualInfo tmpl;
    tmpl.visualid = (VisualID)vid;
    int nv = 0;
    XVisualInfo *vi = XGetVisualInfo(x, VisualIDMask, &tmpl, &nv);
    if (!vi) fail("no X visual for the config");
    Window root = RootWindow(x, DefaultScreen(x));
    XSetWindowAttributes swa;
    memset(&swa, 0, sizeof swa);
    swa.colormap = XCreateColormap(x, root, vi->visual, AllocNone);
    Window win = XCreateWindow(x, root, 0, 0, 56, 44, 0, vi->depth, InputOutput, vi->visual, CWColormap, &swa);
    XFree(vi);
    XMapWindow(x, win);
    XSync(x, False);
    EGLSurface ws = eglCreateWindowSurface(dpy, cn, (EGLNativeWindowType)win, NULL);
    EGLint pa[] = {EGL_WIDTH, 40, EGL_HEIGHT, 30, EGL_LARGEST_PBUFFER, EGL_TRUE, EGL_NONE};
    EGLSurface ps = eglCreatePbufferSurface(dpy, cs, pa);
    EGLint pd[] = {EGL_WIDTH, 24, EGL_HEIGHT, 16, EGL_NONE};
    EGLSurface pn = eglCreatePbufferSurface(dpy, cn, pd);
    if (ws == EGL_NO_SURFACE || ps == EGL_NO_SURFACE || pn == EGL_NO_SURFACE) fail("eglCreate*Surface");
    print_surface("window", ws);
    print_surface("pbuffer (stencil, largest)", ps);
    print_surface("pbuffer (nostencil)", pn);

    /* A share group: A of the stencil config, B of the stencil-less one. */
    EGLContext a = eglCreateContext(dpy, cs, EGL_NO_CONTEXT, NULL);
    EGLContext b = eglCreateContext(dpy, cn, a, NULL);
    if (a == EGL_NO_CONTEXT || b == EGL_NO_CONTEXT) fail("eglCreateContext");
    print_context("context A (before current)", a);
    print_context("context B (before current)", b);
    if (!eglMakeCurrent(dpy, ps, ps, a)) fail("eglMakeCurrent(A)");
    print_current("A on the stencil pbuffer", ps);
    print_context("context A (current)", a);
    GLuint tex;
    glGenTextures(1, &tex);
    glBindTexture(GL_TEXTURE_2D, tex);
    checker_texture();
    GLuint list = glGenLists(1);
    glNewList(list, GL_COMPILE);
    small_scene();
    glEndList();
    check_gl("A's objects");
    if (!eglMakeCurrent(dpy, pn, pn, b)) fail("eglMakeCurrent(B)");
    print_current("B on the nostencil pbuffer", pn);
    printf("B sees A's texture %d and list %d\n", glIsTexture(tex), glIsList(list));
    if (!eglMakeCurrent(dpy, ws, ws, b)) fail("eglMakeCurrent(B, window)");
    print_current("B on the window", ws);
    print_context("context B (current)", b);
    eglSwapBuffers(dpy, ws);
    if (!eglMakeCurrent(dpy, ps, ps, a)) fail("eglMakeCurrent(A again)");
    print_current("A on the stencil pbuffer again", ps);

    /* Read != draw (EGL 1.5 section 3.7.3): draw a second pbuffer, read the first. */
    glClearColor(1, 0.5f, 0, 1);
    glClear(GL_COLOR_BUFFER_BIT);
    EGLSurface ps2 = eglCreatePbufferSurface(dpy, cs, pa);
    if (!eglMakeCurrent(dpy, ps2, ps2, a)) fail("eglMakeCurrent(A, second pbuffer)");
    glClearColor(0, 0, 1, 1);
    glClear(GL_COLOR_BUFFER_BIT);
    if (!eglMakeCurrent(dpy, ps2, ps, a)) fail("eglMakeCurrent(draw second, read first)");
    GLubyte px[4] = {0};
    glReadPixels(3, 3, 1, 1, GL_RGBA, GL_UNSIGNED_BYTE, px);
    printf("draw the second pbuffer, read the first: read surface %s, pixel %d %d %d\n",
           eglGetCurrentSurface(EGL_READ) == ps ? "the first" : "another", px[0], px[1], px[2]);
    if (!eglMakeCurrent(dpy, ps2, ps2, a)) fail("eglMakeCurrent(A, second pbuffer again)");
    glReadPixels(3, 3, 1, 1, GL_RGBA, GL_UNSIGNED_BYTE, px);
    printf("the second pbuffer: pixel %d %d %d\n", px[0], px[1], px[2]);
    check_gl("read != draw");

    /* A smaller read surface (24x16, of A's config): a read across its corner is clipped
     * to it (GL leaves the pixels outside undefined: Mesa keeps the buffer's bytes, ffvk
     * writes zeros; not printed). */
    EGLSurface small = eglCreatePbufferSurface(dpy, cs, pd);
    if (!eglMakeCurrent(dpy, small, small, a)) fail("eglMakeCurrent(A, small pbuffer)");
    glClearColor(0, 1, 0, 1);
    glClear(GL_COLOR_BUFFER_BIT);
    if (!eglMakeCurrent(dpy, ps2, small, a)) fail("eglMakeCurrent(draw 40x30, read 24x16)");
    GLubyte block[4 * 4 * 4];
    memset(block, 7, sizeof block);
    glReadPixels(22, 14, 4, 4, GL_RGBA, GL_UNSIGNED_BYTE, block);
    printf("read across the smaller read surface's corner: inside %d %d %d, at its corner %d %d %d\n", block[0],
           block[1], block[2], block[4 * 4 + 4], block[4 * 4 + 5], block[4 * 4 + 6]);
    check_gl("smaller read surface");
    eglMakeCurrent(dpy, EGL_NO_SURFACE, EGL_NO_SURFACE, EGL_NO_CONTEXT);
    eglDestroySurface(dpy, ps2);
    eglDestroySurface(dpy, small);
    eglMakeCurrent(dpy, EGL_NO_SURFACE, EGL_NO_SURFACE, EGL_NO_CONTEXT);
    eglDestroyContext(dpy, b);
    eglDestroyContext(dpy, a);
    eglDestroySurface(dpy, ws);
    eglDestroySurface(dpy, ps);
    eglDestroySurface(dpy, pn);
    eglTerminate(dpy);
    XDestroyWindow(x, win);
    XCloseDisplay(x);
    return 0;
}
