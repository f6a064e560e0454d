/* A context moving between drawables: made current on window A (128x96), two frames; then
 * glXMakeCurrent on window B (160x120): the default framebuffer follows B's size (the
 * viewport does not: GLX sets it only the first time a context is made current, so the
 * program sets it); a frame there; then back to A, and finally to a 64x48 pbuffer.
 * Writes B's frame read back before its swap (argv[1]) and what B shows after glXWaitGL
 * (argv[2]), the same for A's last frame (argv[3], argv[4]), and the pbuffer's read-back
 * (argv[5]). Run under Xvfb. */
#include <GL/gl.h>
#include <GL/glx.h>
#include "xcommon.h"

static Window window(Display *dpy, XVisualInfo *vi, int x, int w, int h) {
    XSetWindowAttributes swa = {0};
    swa.colormap = XCreateColormap(dpy, RootWindow(dpy, vi->screen), vi->visual, AllocNone);
    Window win = XCreateWindow(dpy, RootWindow(dpy, vi->screen), x, 0, w, h, 0, vi->depth, InputOutput,
                               vi->visual, CWColormap, &swa);
    XMapWindow(dpy, win);
    return win;
}

static void frame(int n, int w, int h) {
    glViewport(0, 0, w, h);
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    glOrtho(-1, 1, -1, 1, -1, 1);
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
    glClearColor(0.1f + 0.2f * n, 0.3f, 0.6f - 0.1f * n, 1);
    glClear(GL_COLOR_BUFFER_BIT);
    glRotatef(30.0f * n, 0, 0, 1);
    glBegin(GL_TRIANGLES);
    glColor3f(1, 0, 0); glVertex2f(0.0f, 0.8f);
    glColor3f(0, 1, 0); glVertex2f(-0.7f, -0.5f);
    glColor3f(0, 0, 1); glVertex2f(0.7f, -0.5f);
    glEnd();
    glColor3f(1, 1, 1);
    glRectf(-0.9f, -0.9f, -0.6f, -0.7f);
}

int main(int argc, char **argv) {
    if (argc < 6) return 2;
    Display *dpy = XOpenDisplay(NULL);
    if (!dpy) fail("no X display");
    int attrs[] = {GLX_RGBA, GLX_DOUBLEBUFFER, GLX_RED_SIZE, 8, GLX_GREEN_SIZE, 8, GLX_BLUE_SIZE, 8, None};
    XVisualInfo *vi = glXChooseVisual(dpy, DefaultScreen(dpy), attrs);
    if (!vi) fail("no visual");
    /* Side by side: XGetImage of an obscured part of a window is undefined. */
    Window a = window(dpy, vi, 0, 128, 96), b = window(dpy, vi, 200, 160, 120);
    XSync(dpy, False);
    GLXContext ctx = glXCreateContext(dpy, vi, NULL, True);
    if (!ctx || !glXMakeCurrent(dpy, a, ctx)) fail("no context on A");
    for (int n = 0; n < 2; n++) {
        frame(n, 128, 96);
        glXSwapBuffers(dpy, a);
    }
    if (!glXMakeCurrent(dpy, b, ctx)) fail("glXMakeCurrent(B)");
    GLint vp[4];
    glGetIntegerv(GL_VIEWPORT, vp);
    if (vp[2] != 128 || vp[3] != 96) fail("the viewport changed when the context moved to B");
    if (glXGetCurrentDrawable() != b) fail("glXGetCurrentDrawable is not B");
    frame(2, 160, 120);
    check_gl("frame on B");
    write_read_pixels(argv[1], 160, 120);
    glXSwapBuffers(dpy, b);
    glXWaitGL();
    write_x_drawable(dpy, b, 160, 120, argv[2]);
    if (!glXMakeCurrent(dpy, a, ctx)) fail("glXMakeCurrent(A)");
    frame(3, 128, 96);
    check_gl("frame on A");
    write_read_pixels(argv[3], 128, 96);
    glXSwapBuffers(dpy, a);
    glXWaitGL();
    write_x_drawable(dpy, a, 128, 96, argv[4]);
    /* A pbuffer of the context's own config (the visual's, with pbuffer support): GLX
     * requires the drawable to be compatible with the context. */
    int n_configs = 0, pick = -1;
    GLXFBConfig *cfg = glXGetFBConfigs(dpy, DefaultScreen(dpy), &n_configs);
    for (int i = 0; cfg && i < n_configs && pick < 0; i++) {
        int id = 0, types = 0, dbl = 0, depth = 0;
        glXGetFBConfigAttrib(dpy, cfg[i], GLX_VISUAL_ID, &id);
        glXGetFBConfigAttrib(dpy, cfg[i], GLX_DRAWABLE_TYPE, &types);
        glXGetFBConfigAttrib(dpy, cfg[i], GLX_DOUBLEBUFFER, &dbl);
        glXGetFBConfigAttrib(dpy, cfg[i], GLX_DEPTH_SIZE, &depth);
        if ((VisualID)id == vi->visualid && (types & GLX_PBUFFER_BIT)) pick = i;
    }
    if (pick < 0) fail("no pbuffer config of the visual");
    int pb_attrs[] = {GLX_PBUFFER_WIDTH, 64, GLX_PBUFFER_HEIGHT, 48, None};
    GLXPbuffer pb = glXCreatePbuffer(dpy, cfg[pick], pb_attrs);
    if (!glXMakeContextCurrent(dpy, pb, pb, ctx)) fail("glXMakeContextCurrent(pbuffer)");
    frame(4, 64, 48);
    check_gl("frame on the pbuffer");
    write_read_pixels(argv[5], 64, 48);
    glXMakeCurrent(dpy, None, NULL);
    glXDestroyPbuffer(dpy, pb);
    XFree(cfg);
    glXDestroyContext(dpy, ctx);
    XDestroyWindow(dpy, a);
    XDestroyWindow(dpy, b);
    XFree(vi);
    XCloseDisplay(dpy);
    return 0;
}
