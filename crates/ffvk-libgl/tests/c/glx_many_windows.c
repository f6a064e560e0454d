/* Plain X windows created and destroyed with XDestroyWindow while one context moves from
 * each to the next (argv[1] windows of 384x384): every other window is destroyed after the
 * context has moved on, the others while the context still draws into them. What a
 * library keeps for a destroyed window must go: prints the resident set size after the
 * first 8 windows and after all, in MiB. Run under Xvfb. */
#include <GL/gl.h>
#include <GL/glx.h>

#include "xcommon.h"

#define S 384

static long rss_kib(void) {
    FILE *f = fopen("/proc/self/status", "r");
    char line[256];
    long kib = -1;
    while (f && fgets(line, sizeof line, f))
        if (sscanf(line, "VmRSS: %ld kB", &kib) == 1) break;
    if (f) fclose(f);
    return kib;
}

int main(int argc, char **argv) {
    int n = argc > 1 ? atoi(argv[1]) : 48;
    Display *dpy = XOpenDisplay(NULL);
    if (!dpy) fail("XOpenDisplay");
    int attrs[] = {GLX_RGBA, GLX_DOUBLEBUFFER, GLX_RED_SIZE, 8, GLX_GREEN_SIZE, 8, GLX_BLUE_SIZE, 8,
                   GLX_DEPTH_SIZE, 24, None};
    XVisualInfo *vi = glXChooseVisual(dpy, DefaultScreen(dpy), attrs);
    if (!vi) fail("glXChooseVisual");
    XSetWindowAttributes swa = {0};
    swa.colormap = XCreateColormap(dpy, RootWindow(dpy, vi->screen), vi->visual, AllocNone);
    GLXContext ctx = glXCreateContext(dpy, vi, NULL, True);
    if (!ctx) fail("glXCreateContext");
    Window prev = 0;
    long early = 0;
    for (int i = 0; i < n; i++) {
        Window w = XCreateWindow(dpy, RootWindow(dpy, vi->screen), 0, 0, S, S, 0, vi->depth, InputOutput,
                                 vi->visual, CWColormap, &swa);
        XMapWindow(dpy, w);
        XSync(dpy, False);
        if (!glXMakeCurrent(dpy, w, ctx)) fail("glXMakeCurrent");
        if (prev) {
            /* The context has moved on: the previous window's buffers are parked. */
            XDestroyWindow(dpy, prev);
            XSync(dpy, False);
        }
        glViewport(0, 0, S, S);
        glEnable(GL_DEPTH_TEST);
        glClearColor((i % 7) / 7.0f, 0.3f, 0.5f, 1);
        glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
        glBegin(GL_TRIANGLES);
        glColor3f(1, 1, 0);
        glVertex2f(-0.8f, -0.8f);
        glVertex2f(0.8f, -0.8f);
        glVertex2f(0.0f, 0.8f);
        glEnd();
        glXSwapBuffers(dpy, w);
        glFinish();
        check_gl("frame");
        if (i % 2) {
            /* Destroyed while the context still draws into it. */
            XDestroyWindow(dpy, w);
            XSync(dpy, False);
            prev = 0;
        } else {
            prev = w;
        }
        if (i == 7) early = rss_kib();
    }
    long late = rss_kib();
    printf("windows %d\n", n);
    printf("rss after 8: %ld MiB, after %d: %ld MiB\n", early / 1024, n, late / 1024);
    printf("growth MiB %ld\n", (late - early) / 1024);
    glXMakeCurrent(dpy, None, NULL);
    glXDestroyContext(dpy, ctx);
    if (prev) XDestroyWindow(dpy, prev);
    XCloseDisplay(dpy);
    return 0;
}
