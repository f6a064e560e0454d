/* Each window's own accumulation buffer (GLX: ancillary buffers belong to the drawable):
 * one context (a visual with an accumulation buffer) moves between windows 1 and 2. On 1
 * it loads a red scene into the accumulation buffer, on 2 a blue one, then back on 1 it
 * adds half a green scene and returns: 1 shows red + green/2 (its own buffer), not blue.
 * Back on 2 it returns: blue. Each frame is read back (argv[1]: window 1, argv[2]: window
 * 2) and the centre pixel printed. Run under Xvfb. */
#include <GL/gl.h>
#include <GL/glx.h>

#include "xcommon.h"

#define W 64
#define H 48

static Display *dpy;

static Window window(XVisualInfo *vi, int x) {
    XSetWindowAttributes swa = {0};
    swa.colormap = XCreateColormap(dpy, RootWindow(dpy, vi->screen), vi->visual, AllocNone);
    Window win = XCreateWindow(dpy, RootWindow(dpy, vi->screen), x, 0, W, H, 0, vi->depth, InputOutput, vi->visual,
                               CWColormap, &swa);
    XMapWindow(dpy, win);
    XSync(dpy, False);
    return win;
}

/* A flat scene of colour (r, g, b): a clear of a darker shade and a rectangle. */
static void scene(float r, float g, float b) {
    glViewport(0, 0, W, H);
    glClearColor(r * 0.25f, g * 0.25f, b * 0.25f, 1);
    glClear(GL_COLOR_BUFFER_BIT);
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    glOrtho(0, W, 0, H, -1, 1);
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
    glColor3f(r, g, b);
    glRectf(8, 8, 48, 40);
}

static void centre(const char *what) {
    unsigned char p[4];
    glReadPixels(W / 2, H / 2, 1, 1, GL_RGBA, GL_UNSIGNED_BYTE, p);
    check_gl(what);
    /* Quantised to 1/16: both implementations round the 16-bit accumulation the same way
     * to within that. */
    printf("%s: %d %d %d\n", what, (p[0] + 8) / 16, (p[1] + 8) / 16, (p[2] + 8) / 16);
}

int main(int argc, char **argv) {
    if (argc < 3) fail("usage: glx_accum_windows win1.ppm win2.ppm");
    dpy = XOpenDisplay(NULL);
    if (!dpy) fail("XOpenDisplay");
    int attrs[] = {GLX_RGBA, GLX_DOUBLEBUFFER, GLX_RED_SIZE, 8, GLX_GREEN_SIZE, 8, GLX_BLUE_SIZE, 8,
                   GLX_ACCUM_RED_SIZE, 16, GLX_ACCUM_GREEN_SIZE, 16, GLX_ACCUM_BLUE_SIZE, 16, None};
    XVisualInfo *vi = glXChooseVisual(dpy, DefaultScreen(dpy), attrs);
    if (!vi) fail("glXChooseVisual: no visual with an accumulation buffer");
    Window w1 = window(vi, 0), w2 = window(vi, 80);
    GLXContext ctx = glXCreateContext(dpy, vi, NULL, True);
    if (!ctx) fail("glXCreateContext");

    if (!glXMakeCurrent(dpy, w1, ctx)) fail("glXMakeCurrent 1");
    GLint bits = 0;
    glGetIntegerv(GL_ACCUM_RED_BITS, &bits);
    printf("GL_ACCUM_RED_BITS %s\n", bits >= 16 ? ">= 16" : "< 16");
    scene(1, 0, 0);
    glAccum(GL_LOAD, 1.0f);
    check_gl("load on 1");

    if (!glXMakeCurrent(dpy, w2, ctx)) fail("glXMakeCurrent 2");
    scene(0, 0, 1);
    glAccum(GL_LOAD, 1.0f);
    check_gl("load on 2");

    if (!glXMakeCurrent(dpy, w1, ctx)) fail("glXMakeCurrent 1 again");
    scene(0, 1, 0);
    glAccum(GL_ACCUM, 0.5f);
    glAccum(GL_RETURN, 1.0f);
    centre("window 1 returns");
    write_read_pixels(argv[1], W, H);
    glXSwapBuffers(dpy, w1);

    if (!glXMakeCurrent(dpy, w2, ctx)) fail("glXMakeCurrent 2 again");
    glAccum(GL_RETURN, 1.0f);
    centre("window 2 returns");
    write_read_pixels(argv[2], W, H);
    glXSwapBuffers(dpy, w2);

    glXMakeCurrent(dpy, None, NULL);
    glXDestroyContext(dpy, ctx);
    XDestroyWindow(dpy, w1);
    XDestroyWindow(dpy, w2);
    XCloseDisplay(dpy);
    return 0;
}
