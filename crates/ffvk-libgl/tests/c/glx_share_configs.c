/* A share group whose contexts have different configs: context A (a visual with stencil 8)
 * on window 1, context B (a stencil-less visual, glXCreateContext with A as its share
 * context) on window 2. A makes a texture and a display list; each context draws a scene
 * with both whose look depends on the stencil buffer (a textured quad, then a blue veil
 * where the stencil is 1: without a stencil buffer the test passes everywhere, GL 2.1
 * section 4.1.5). Each frame is read back before its swap: A on window 1 (argv[1]), B on
 * window 2 (argv[2]), A again after B (argv[3]). Prints each context's GL_STENCIL_BITS and
 * whether B sees A's objects. Run under Xvfb. */
#include <GL/gl.h>
#include <GL/glx.h>

#include "xcommon.h"

#define W 64
#define H 48

static Display *dpy;

static XVisualInfo *visual(int stencil) {
    int attrs[] = {GLX_RGBA, GLX_DOUBLEBUFFER, GLX_RED_SIZE, 8, GLX_GREEN_SIZE, 8, GLX_BLUE_SIZE, 8,
                   GLX_DEPTH_SIZE, 16, GLX_STENCIL_SIZE, stencil, None};
    XVisualInfo *vi = glXChooseVisual(dpy, DefaultScreen(dpy), attrs);
    if (!vi) fail("glXChooseVisual");
    return vi;
}

static Window window(XVisualInfo *vi, int x) {
    XSetWindowAttributes swa = {0};
    swa.colormap = XCreateColormap(dpy, RootWindow(dpy, vi->screen), vi->visual, AllocNone);
    Window win = XCreateWindow(dpy, RootWindow(dpy, vi->screen), x, 0, W, H, 0, vi->depth, InputOutput, vi->visual,
                               CWColormap, &swa);
    XMapWindow(dpy, win);
    XSync(dpy, False);
    return win;
}

/* The scene: clear, the shared list (a textured quad with the shared texture), a stencil
 * mark, the veil where the stencil is 1. */
static void scene(GLuint list, float shade) {
    glViewport(0, 0, W, H);
    glClearColor(shade, 0.2f, 0.3f, 1);
    glClearStencil(0);
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT | GL_STENCIL_BUFFER_BIT);
    glCallList(list);
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    glOrtho(0, W, 0, H, -1, 1);
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
    glEnable(GL_STENCIL_TEST);
    glStencilFunc(GL_ALWAYS, 1, 0xff);
    glStencilOp(GL_KEEP, GL_KEEP, GL_REPLACE);
    glColorMask(GL_FALSE, GL_FALSE, GL_FALSE, GL_FALSE);
    glRectf(6, 6, 26, 22);
    glColorMask(GL_TRUE, GL_TRUE, GL_TRUE, GL_TRUE);
    glStencilFunc(GL_EQUAL, 1, 0xff);
    glStencilOp(GL_KEEP, GL_KEEP, GL_KEEP);
    glEnable(GL_BLEND);
    glBlendFunc(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA);
    glColor4f(0.2f, 0.4f, 1, 0.5f);
    glRectf(0, 0, W, H);
    glDisable(GL_BLEND);
    glDisable(GL_STENCIL_TEST);
    glColor4f(1, 1, 1, 1);
    check_gl("scene");
}

static void print_bits(const char *name) {
    GLint bits = -1;
    glGetIntegerv(GL_STENCIL_BITS, &bits);
    printf("%s: GL_STENCIL_BITS %d\n", name, bits);
}

int main(int argc, char **argv) {
    if (argc < 4) return 2;
    dpy = XOpenDisplay(NULL);
    if (!dpy) fail("no X display");
    XVisualInfo *vs = visual(8), *vn = visual(0);
    Window w1 = window(vs, 0), w2 = window(vn, 80);
    GLXContext a = glXCreateContext(dpy, vs, NULL, True);
    GLXContext b = glXCreateContext(dpy, vn, a, True);
    if (!a || !b) fail("glXCreateContext");

    if (!glXMakeCurrent(dpy, w1, a)) fail("glXMakeCurrent(A)");
    print_bits("A on window 1");
    GLuint tex;
    glGenTextures(1, &tex);
    glBindTexture(GL_TEXTURE_2D, tex);
    checker_texture();
    GLuint list = glGenLists(1);
    glNewList(list, GL_COMPILE);
    glEnable(GL_TEXTURE_2D);
    glBindTexture(GL_TEXTURE_2D, tex);
    small_scene();
    glDisable(GL_TEXTURE_2D);
    glEndList();
    scene(list, 0.1f);
    write_read_pixels(argv[1], W, H);
    glXSwapBuffers(dpy, w1);

    if (!glXMakeCurrent(dpy, w2, b)) fail("glXMakeCurrent(B)");
    print_bits("B on window 2");
    printf("B sees A's texture %d and list %d\n", glIsTexture(tex), glIsList(list));
    scene(list, 0.5f);
    write_read_pixels(argv[2], W, H);
    glXSwapBuffers(dpy, w2);

    if (!glXMakeCurrent(dpy, w1, a)) fail("glXMakeCurrent(A again)");
    print_bits("A on window 1 again");
    scene(list, 0.8f);
    write_read_pixels(argv[3], W, H);
    glXSwapBuffers(dpy, w1);

    glXMakeCurrent(dpy, None, NULL);
    glXDestroyContext(dpy, b);
    glXDestroyContext(dpy, a);
    XDestroyWindow(dpy, w1);
    XDestroyWindow(dpy, w2);
    XFree(vs);
    XFree(vn);
    XCloseDisplay(dpy);
    return 0;
}
