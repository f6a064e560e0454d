/* A GLX window whose visual has the stencil bits argv[1] asks for (0: no GLX_STENCIL_SIZE
 * in the request, as glxgears asks). Prints what the config and the context report
 * (glXGetConfig, the first glXChooseFBConfig config, GL_STENCIL_BITS, GL_DEPTH_BITS), then
 * draws a scene whose look depends on the stencil buffer: a quad writes 1 into the stencil
 * buffer, a full-window quad drawn where the stencil equals 1 (without a stencil buffer
 * the test passes everywhere, GL 2.1 section 4.1.5), and depth-tested quads. The back
 * buffer goes to argv[2] (glReadPixels). Run under Xvfb. */
#include <GL/gl.h>
#include <GL/glx.h>
#include "xcommon.h"

#define W 64
#define H 64

int main(int argc, char **argv) {
    if (argc < 3) return 2;
    int stencil = atoi(argv[1]);
    Display *dpy = XOpenDisplay(NULL);
    if (!dpy) fail("no X display");
    int attrs[16] = {GLX_RGBA, GLX_DOUBLEBUFFER, GLX_RED_SIZE, 1, GLX_GREEN_SIZE, 1, GLX_BLUE_SIZE, 1,
                     GLX_DEPTH_SIZE, 1, None};
    if (stencil > 0) {
        attrs[10] = GLX_STENCIL_SIZE;
        attrs[11] = stencil;
        attrs[12] = None;
    }
    XVisualInfo *vi = glXChooseVisual(dpy, DefaultScreen(dpy), attrs);
    if (!vi) fail("no visual");
    int cfg_stencil = -1;
    if (glXGetConfig(dpy, vi, GLX_STENCIL_SIZE, &cfg_stencil)) fail("glXGetConfig");
    int fb_attrs[] = {GLX_DRAWABLE_TYPE, GLX_WINDOW_BIT, GLX_RENDER_TYPE, GLX_RGBA_BIT, GLX_DOUBLEBUFFER, True,
                      GLX_DEPTH_SIZE, 1, GLX_STENCIL_SIZE, stencil, None};
    int n = 0, fb_stencil = -1;
    GLXFBConfig *cfgs = glXChooseFBConfig(dpy, DefaultScreen(dpy), fb_attrs, &n);
    if (!cfgs || n < 1) fail("glXChooseFBConfig");
    glXGetFBConfigAttrib(dpy, cfgs[0], GLX_STENCIL_SIZE, &fb_stencil);
    XFree(cfgs);
    XSetWindowAttributes swa = {0};
    swa.colormap = XCreateColormap(dpy, RootWindow(dpy, vi->screen), vi->visual, AllocNone);
    Window win = XCreateWindow(dpy, RootWindow(dpy, vi->screen), 0, 0, W, H, 0, vi->depth, InputOutput,
                               vi->visual, CWColormap, &swa);
    XMapWindow(dpy, win);
    XSync(dpy, False);
    GLXContext ctx = glXCreateContext(dpy, vi, NULL, True);
    if (!ctx || !glXMakeCurrent(dpy, win, ctx)) fail("glXCreateContext/glXMakeCurrent failed");
    GLint bits = -1, depth = -1;
    glGetIntegerv(GL_STENCIL_BITS, &bits);
    glGetIntegerv(GL_DEPTH_BITS, &depth);
    printf("config stencil %d, fbconfig stencil %d, GL_STENCIL_BITS %d, GL_DEPTH_BITS %d\n", cfg_stencil, fb_stencil,
           bits, depth);

    for (int frame = 0; frame < 2; frame++) {
        glViewport(0, 0, W, H);
        glMatrixMode(GL_PROJECTION);
        glLoadIdentity();
        glOrtho(0, W, 0, H, -1, 1);
        glMatrixMode(GL_MODELVIEW);
        glLoadIdentity();
        glClearColor(0.1f, 0.2f, 0.3f, 1);
        glClearStencil(0);
        glClearDepth(1);
        glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT | GL_STENCIL_BUFFER_BIT);
        glEnable(GL_DEPTH_TEST);
        /* Depth: a near green quad, then a far red one over it (hidden where they meet). */
        glColor3f(0, 0.8f, 0);
        glBegin(GL_QUADS);
        glVertex3f(4, 4, 0.5f); glVertex3f(40, 4, 0.5f); glVertex3f(40, 40, 0.5f); glVertex3f(4, 40, 0.5f);
        glEnd();
        glColor3f(0.9f, 0, 0);
        glBegin(GL_QUADS);
        glVertex3f(20, 20, -0.5f); glVertex3f(60, 20, -0.5f); glVertex3f(60, 60, -0.5f); glVertex3f(20, 60, -0.5f);
        glEnd();
        glDisable(GL_DEPTH_TEST);
        /* Stencil: 1 under a small quad (no colour), then blue where the stencil is 1. */
        glEnable(GL_STENCIL_TEST);
        glStencilFunc(GL_ALWAYS, 1, 0xff);
        glStencilOp(GL_KEEP, GL_KEEP, GL_REPLACE);
        glColorMask(GL_FALSE, GL_FALSE, GL_FALSE, GL_FALSE);
        glRectf(8, 44, 24, 60);
        glColorMask(GL_TRUE, GL_TRUE, GL_TRUE, GL_TRUE);
        glStencilFunc(GL_EQUAL, 1, 0xff);
        glStencilOp(GL_KEEP, GL_KEEP, GL_KEEP);
        glColor4f(0.2f, 0.4f, 1, 1);
        glEnable(GL_BLEND);
        glBlendFunc(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA);
        glColor4f(0.2f, 0.4f, 1, 0.5f);
        glRectf(0, 0, W, H);
        glDisable(GL_BLEND);
        glDisable(GL_STENCIL_TEST);
        check_gl("scene");
        if (frame == 0) glXSwapBuffers(dpy, win);
    }
    write_read_pixels(argv[2], W, H);
    glXSwapBuffers(dpy, win);
    glXMakeCurrent(dpy, None, NULL);
    glXDestroyContext(dpy, ctx);
    XDestroyWindow(dpy, win);
    XCloseDisplay(dpy);
    return 0;
}
