/* The front and back buffers of a double-buffered GLX window (GL 2.1 4.2.1): different
 * scenes drawn into each, read back with glReadBuffer(GL_BACK / GL_FRONT); the window after
 * glFlush while drawing into the front (Mesa's GLX shows the front then); glCopyPixels from
 * the front into the back; a FRONT_AND_BACK clear and depth-tested, blended draws; glAccum
 * loading the front; then a swap: the window, the front and the back afterwards. Outputs
 * (PPM, argv[1..9]): back, front, flushed window, back after the copies, front after
 * FRONT_AND_BACK, back after FRONT_AND_BACK, front after the swap, back after the swap,
 * window after the swap. Run under Xvfb. */
#include <GL/gl.h>
#include <GL/glx.h>
#include "xcommon.h"

#define W 64
#define H 64

static void read_buffer(GLenum buf, const char *path) {
    glReadBuffer(buf);
    write_read_pixels(path, W, H);
}

int main(int argc, char **argv) {
    if (argc < 10) return 2;
    Display *dpy = XOpenDisplay(NULL);
    if (!dpy) fail("no X display");
    int attrs[] = {GLX_RGBA, GLX_DOUBLEBUFFER, GLX_RED_SIZE, 8, GLX_GREEN_SIZE, 8, GLX_BLUE_SIZE, 8,
                   GLX_DEPTH_SIZE, 16, GLX_STENCIL_SIZE, 8, GLX_ACCUM_RED_SIZE, 16,
                   GLX_ACCUM_GREEN_SIZE, 16, GLX_ACCUM_BLUE_SIZE, 16, None};
    XVisualInfo *vi = glXChooseVisual(dpy, DefaultScreen(dpy), attrs);
    if (!vi) fail("no visual");
    XSetWindowAttributes swa = {0};
    swa.colormap = XCreateColormap(dpy, RootWindow(dpy, vi->screen), vi->visual, AllocNone);
    Window win = XCreateWindow(dpy, RootWindow(dpy, vi->screen), 0, 0, W, H, 0, vi->depth, InputOutput,
                               vi->visual, CWColormap, &swa);
    XMapWindow(dpy, win);
    XSync(dpy, False);
    GLXContext ctx = glXCreateContext(dpy, vi, NULL, True);
    if (!ctx || !glXMakeCurrent(dpy, win, ctx)) fail("glXCreateContext/glXMakeCurrent failed");
    fprintf(stderr, "GL_RENDERER: %s\n", (const char *)glGetString(GL_RENDERER));

    glViewport(0, 0, W, H);
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    glOrtho(0, W, 0, H, -1, 1);
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();

    /* Back: dark red, a yellow bar. */
    glDrawBuffer(GL_BACK);
    glClearColor(0.5f, 0, 0, 1);
    glClear(GL_COLOR_BUFFER_BIT);
    glColor3f(1, 1, 0);
    glRectf(2, 2, 62, 10);
    /* Front: dark green, a blue square and a smooth triangle. */
    glDrawBuffer(GL_FRONT);
    glClearColor(0, 0.4f, 0, 1);
    glClear(GL_COLOR_BUFFER_BIT);
    glColor3f(0.2f, 0.3f, 1);
    glRectf(8, 30, 28, 50);
    glBegin(GL_TRIANGLES);
    glColor3f(1, 0, 0); glVertex2f(34, 14);
    glColor3f(0, 1, 0); glVertex2f(60, 20);
    glColor3f(0, 0, 1); glVertex2f(46, 58);
    glEnd();
    check_gl("drawing the front");
    glFlush();
    glXWaitGL();
    read_buffer(GL_BACK, argv[1]);
    read_buffer(GL_FRONT, argv[2]);
    write_x_drawable(dpy, win, W, H, argv[3]);

    /* The front's square copied into the back, and the front loaded into the accumulation
     * buffer and returned into the back's top rows (scissored). */
    glReadBuffer(GL_FRONT);
    glDrawBuffer(GL_BACK);
    glRasterPos2i(36, 30);
    glCopyPixels(4, 26, 28, 28, GL_COLOR);
    glAccum(GL_LOAD, 1.0f);
    glEnable(GL_SCISSOR_TEST);
    glScissor(0, 56, W, 8);
    glAccum(GL_RETURN, 1.0f); /* llvmpipe's RETURN of other scales is off on this visual (glx_reads.c) */
    glDisable(GL_SCISSOR_TEST);
    check_gl("copies");
    read_buffer(GL_BACK, argv[4]);

    /* Both buffers: a depth-tested white square drawn twice (the second at the same depth
     * fails GL_LESS in both), a blended grey band over each buffer's own colours, a
     * stencil-counted magenta square (drawn where the stencil is still 0 only). */
    glDrawBuffer(GL_FRONT_AND_BACK);
    glClearDepth(1.0);
    glClearStencil(0);
    glClear(GL_DEPTH_BUFFER_BIT | GL_STENCIL_BUFFER_BIT);
    glEnable(GL_DEPTH_TEST);
    glDepthFunc(GL_LESS);
    glColor3f(1, 1, 1);
    glRectf(20, 12, 30, 22);
    glColor3f(0, 0, 0);
    glRectf(20, 12, 30, 22);
    glDisable(GL_DEPTH_TEST);
    glEnable(GL_BLEND);
    glBlendFunc(GL_ONE, GL_ONE);
    glColor3f(0.25f, 0.25f, 0.25f);
    glRectf(0, 40, 64, 46);
    glDisable(GL_BLEND);
    glEnable(GL_STENCIL_TEST);
    glStencilFunc(GL_EQUAL, 0, 0xff);
    glStencilOp(GL_KEEP, GL_KEEP, GL_INCR);
    glColor3f(1, 0, 1);
    glRectf(50, 2, 60, 12);
    glColor3f(0, 1, 1);
    glRectf(50, 2, 60, 12);
    glDisable(GL_STENCIL_TEST);
    check_gl("FRONT_AND_BACK");
    read_buffer(GL_FRONT, argv[5]);
    read_buffer(GL_BACK, argv[6]);

    glDrawBuffer(GL_BACK);
    glXSwapBuffers(dpy, win);
    glXWaitGL();
    read_buffer(GL_FRONT, argv[7]);
    read_buffer(GL_BACK, argv[8]);
    write_x_drawable(dpy, win, W, H, argv[9]);
    glXMakeCurrent(dpy, None, NULL);
    glXDestroyContext(dpy, ctx);
    XCloseDisplay(dpy);
    return 0;
}
