/* GLX drawable and context queries (GLX 1.4 sections 3.3.6, 3.3.7): glXQueryDrawable of a
 * glXCreateWindow window, a pbuffer (with and without GLX_LARGEST_PBUFFER and
 * GLX_PRESERVED_CONTENTS), a glXCreatePixmap pixmap and a plain X window made current
 * with a context, and glXQueryContext. Config ids differ between implementations, so an
 * id is printed as the config it names ("stencil", "nostencil", "the pbuffer's", ...).
 * Prints one line per answer; the test compares ffvk's lines with Mesa's. Run under Xvfb. */
#include <GL/glx.h>
#include <GL/glxext.h>

#include "xcommon.h"

#define W 48
#define H 40

static Display *dpy;
static int id_s, id_n;

static int config_id(GLXFBConfig c) {
    int id = -1;
    glXGetFBConfigAttrib(dpy, c, GLX_FBCONFIG_ID, &id);
    return id;
}

/* The first TrueColor config of `drawable_type` with at least `stencil` bits. */
static GLXFBConfig choose(int drawable_type, int stencil) {
    int attrs[] = {GLX_DRAWABLE_TYPE, drawable_type, GLX_RENDER_TYPE, GLX_RGBA_BIT, GLX_X_VISUAL_TYPE, GLX_TRUE_COLOR,
                   GLX_RED_SIZE, 8, GLX_GREEN_SIZE, 8, GLX_BLUE_SIZE, 8, GLX_DEPTH_SIZE, 16,
                   GLX_STENCIL_SIZE, stencil, None};
    int n = 0;
    GLXFBConfig *list = glXChooseFBConfig(dpy, DefaultScreen(dpy), attrs, &n);
    if (!list || n < 1) fail("glXChooseFBConfig");
    GLXFBConfig c = list[0];
    XFree(list);
    return c;
}

static const char *which(int id, int own) {
    if (id == own) return "its own config";
    if (id == id_s) return "stencil";
    if (id == id_n) return "nostencil";
    return "another config";
}

static unsigned int query(GLXDrawable d, int attrib) {
    unsigned int v = 0xdeadbeef;
    glXQueryDrawable(dpy, d, attrib, &v);
    return v;
}

static void print_drawable(const char *name, GLXDrawable d, int own) {
    printf("%s: FBCONFIG_ID %s, WIDTH %u, HEIGHT %u\n", name, which((int)query(d, GLX_FBCONFIG_ID), own),
           query(d, GLX_WIDTH), query(d, GLX_HEIGHT));
}

static void print_pbuffer(const char *name, GLXDrawable d, int own) {
    print_drawable(name, d, own);
    printf("%s: PRESERVED_CONTENTS %u, LARGEST_PBUFFER %u\n", name, query(d, GLX_PRESERVED_CONTENTS),
           query(d, GLX_LARGEST_PBUFFER));
}

static Window window(GLXFBConfig c) {
    XVisualInfo *vi = glXGetVisualFromFBConfig(dpy, c);
    if (!vi) fail("glXGetVisualFromFBConfig");
    XSetWindowAttributes swa = {0};
    swa.colormap = XCreateColormap(dpy, RootWindow(dpy, vi->screen), vi->visual, AllocNone);
    Window win = XCreateWindow(dpy, RootWindow(dpy, vi->screen), 0, 0, W, H, 0, vi->depth, InputOutput, vi->visual,
                               CWColormap, &swa);
    XFree(vi);
    XMapWindow(dpy, win);
    XSync(dpy, False);
    return win;
}

static void print_context(const char *name, GLXContext ctx, int own) {
    int id = -1, type = -1, screen = -1;
    int r0 = glXQueryContext(dpy, ctx, GLX_FBCONFIG_ID, &id);
    int r1 = glXQueryContext(dpy, ctx, GLX_RENDER_TYPE, &type);
    int r2 = glXQueryContext(dpy, ctx, GLX_SCREEN, &screen);
    printf("%s: glXQueryContext FBCONFIG_ID %s, RENDER_TYPE 0x%x, SCREEN %d (returns %d %d %d)\n", name,
           which(id, own), type, screen, r0, r1, r2);
}

static void print_current(const char *name, GLXDrawable d) {
    GLint bits = -1;
    glGetIntegerv(GL_STENCIL_BITS, &bits);
    printf("%s: GL_STENCIL_BITS %d, current drawable %s, read drawable %s\n", name, bits,
           glXGetCurrentDrawable() == d ? "it" : "another", glXGetCurrentReadDrawable() == d ? "it" : "another");
    check_gl(name);
}

int main(void) {
    dpy = XOpenDisplay(NULL);
    if (!dpy) fail("no X display");
    GLXFBConfig cs = choose(GLX_WINDOW_BIT, 8), cn = choose(GLX_WINDOW_BIT, 0);
    id_s = config_id(cs);
    id_n = config_id(cn);
    int ss = -1, sn = -1;
    glXGetFBConfigAttrib(dpy, cs, GLX_STENCIL_SIZE, &ss);
    glXGetFBConfigAttrib(dpy, cn, GLX_STENCIL_SIZE, &sn);
    printf("window configs: stencil %d and %d, ids %s\n", ss, sn, id_s == id_n ? "equal" : "differ");

    /* glXCreateWindow on the stencil-less config. */
    Window xw = window(cn);
    GLXWindow gw = glXCreateWindow(dpy, cn, xw, NULL);
    print_drawable("glXCreateWindow", gw, id_n);

    /* Pbuffers: GLX_LARGEST_PBUFFER and GLX_PRESERVED_CONTENTS given, and the defaults. */
    GLXFBConfig cp = choose(GLX_PBUFFER_BIT, 8);
    int pa[] = {GLX_PBUFFER_WIDTH, W, GLX_PBUFFER_HEIGHT, H, GLX_LARGEST_PBUFFER, True,
                GLX_PRESERVED_CONTENTS, False, None};
    GLXPbuffer pb = glXCreatePbuffer(dpy, cp, pa);
    int pd[] = {GLX_PBUFFER_WIDTH, 20, GLX_PBUFFER_HEIGHT, 10, None};
    GLXPbuffer pb2 = glXCreatePbuffer(dpy, cn, pd);
    if (!pb || !pb2) fail("glXCreatePbuffer");
    print_pbuffer("pbuffer (largest, not preserved)", pb, config_id(cp));
    print_pbuffer("pbuffer (defaults, nostencil)", pb2, id_n);

    /* A GLX pixmap of a pixmap config. */
    GLXFBConfig cx = choose(GLX_PIXMAP_BIT, 0);
    Pixmap xp = XCreatePixmap(dpy, RootWindow(dpy, DefaultScreen(dpy)), 30, 20, DefaultDepth(dpy, DefaultScreen(dpy)));
    GLXPixmap gp = glXCreatePixmap(dpy, cx, xp, NULL);
    print_drawable("glXCreatePixmap", gp, config_id(cx));

    /* Contexts: glXQueryContext, then each drawable current (stencil bits, current and
     * read drawables). */
    GLXContext ctx_n = glXCreateNewContext(dpy, cn, GLX_RGBA_TYPE, NULL, True);
    GLXContext ctx_s = glXCreateNewContext(dpy, cs, GLX_RGBA_TYPE, NULL, True);
    GLXContext ctx_p = glXCreateNewContext(dpy, cp, GLX_RGBA_TYPE, NULL, True);
    if (!ctx_n || !ctx_s || !ctx_p) fail("glXCreateNewContext");
    print_context("context nostencil", ctx_n, id_n);
    print_context("context stencil", ctx_s, id_s);
    print_context("context pbuffer", ctx_p, config_id(cp));

    if (!glXMakeContextCurrent(dpy, gw, gw, ctx_n)) fail("glXMakeContextCurrent(window)");
    print_current("glXCreateWindow current", gw);
    glXSwapBuffers(dpy, gw);

    /* A plain X window (no glXCreateWindow) of the stencil config, made current. */
    Window plain = window(cs);
    if (!glXMakeCurrent(dpy, plain, ctx_s)) fail("glXMakeCurrent(plain window)");
    print_current("plain window current", plain);
    print_drawable("plain window", plain, id_s);
    printf("plain window: MAX_SWAP_INTERVAL_EXT %u\n", query(plain, GLX_MAX_SWAP_INTERVAL_EXT));
    glXSwapBuffers(dpy, plain);

    if (!glXMakeContextCurrent(dpy, pb, pb, ctx_p)) fail("glXMakeContextCurrent(pbuffer)");
    print_current("pbuffer current", pb);
    glXMakeCurrent(dpy, None, NULL);
    printf("released: current drawable %lu, read drawable %lu\n", (unsigned long)glXGetCurrentDrawable(),
           (unsigned long)glXGetCurrentReadDrawable());

    glXDestroyContext(dpy, ctx_n);
    glXDestroyContext(dpy, ctx_s);
    glXDestroyContext(dpy, ctx_p);
    glXDestroyPixmap(dpy, gp);
    glXDestroyPbuffer(dpy, pb);
    glXDestroyPbuffer(dpy, pb2);
    glXDestroyWindow(dpy, gw);
    XFreePixmap(dpy, xp);
    XDestroyWindow(dpy, xw);
    XDestroyWindow(dpy, plain);
    XCloseDisplay(dpy);
    return 0;
}
