/* Pipelined presentation: a 160x120 GLX window, 12 frames whose content changes every
 * frame (clear colour, a rotating smooth triangle, a moving quad), each presented with
 * glXSwapBuffers without any wait in between. The last frame's back buffer is read with
 * glReadPixels before its swap (argv[1]); after glXWaitGL what the window shows is read
 * with XGetImage (argv[2]): it must be that last frame, not an earlier one still on its
 * way. Run under Xvfb. */
#include <GL/gl.h>
#include <GL/glx.h>
#include "xcommon.h"

static void frame(int n) {
    glViewport(0, 0, 160, 120);
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    glOrtho(-1, 1, -1, 1, -1, 1);
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
    glClearColor(0.05f * n, 0.2f, 0.5f - 0.03f * n, 1);
    glClear(GL_COLOR_BUFFER_BIT);
    glColor3f(1, 1, 0.2f * (n % 5));
    float x = -0.9f + 0.12f * n;
    glRectf(x, -0.9f, x + 0.3f, -0.5f);
    glRotatef(25.0f * n, 0, 0, 1);
    glBegin(GL_TRIANGLES);
    glColor3f(1, 0, 0); glVertex2f(0.0f, 0.7f);
    glColor3f(0, 1, 0); glVertex2f(-0.6f, -0.4f);
    glColor3f(0, 0, 1); glVertex2f(0.6f, -0.4f);
    glEnd();
}

int main(int argc, char **argv) {
    if (argc < 3) return 2;
    Display *dpy = XOpenDisplay(NULL);
    if (!dpy) fail("no X display");
    int attrs[] = {GLX_RGBA, GLX_DOUBLEBUFFER, GLX_RED_SIZE, 8, GLX_GREEN_SIZE, 8, GLX_BLUE_SIZE, 8, None};
    XVisualInfo *vi = glXChooseVisual(dpy, DefaultScreen(dpy), attrs);
    if (!vi) fail("no visual");
    XSetWindowAttributes swa = {0};
    swa.colormap = XCreateColormap(dpy, RootWindow(dpy, vi->screen), vi->visual, AllocNone);
    Window win = XCreateWindow(dpy, RootWindow(dpy, vi->screen), 0, 0, 160, 120, 0, vi->depth, InputOutput,
                               vi->visual, CWColormap, &swa);
    XMapWindow(dpy, win);
    XSync(dpy, False);
    GLXContext ctx = glXCreateContext(dpy, vi, NULL, True);
    if (!ctx || !glXMakeCurrent(dpy, win, ctx)) fail("no context");
    for (int n = 0; n < 12; n++) {
        frame(n);
        check_gl("frame");
        if (n == 11) write_read_pixels(argv[1], 160, 120);
        glXSwapBuffers(dpy, win);
    }
    glXWaitGL();
    write_x_drawable(dpy, win, 160, 120, argv[2]);
    glXMakeCurrent(dpy, None, NULL);
    glXDestroyContext(dpy, ctx);
    XDestroyWindow(dpy, win);
    XFree(vi);
    XCloseDisplay(dpy);
    return 0;
}
