/* GLX pixmap rendering: an X pixmap (96x80, depth 24), glXCreateGLXPixmap, a context made
 * current on it, a small textured scene, glFinish; then what the X pixmap holds is read
 * with XGetImage (argv[1]), the framebuffer with glReadPixels (argv[2]). glXSwapBuffers on a pixmap must change nothing (single
 * buffered). Run under Xvfb. */
#include <GL/glx.h>

#include "xcommon.h"

int main(int argc, char **argv) {
    if (argc < 2) return 1;
    Display *dpy = XOpenDisplay(NULL);
    if (!dpy) fail("no X display");
    int attribs[] = {GLX_RGBA, GLX_RED_SIZE, 8, GLX_GREEN_SIZE, 8, GLX_BLUE_SIZE, 8, GLX_DEPTH_SIZE, 16, None};
    XVisualInfo *vi = glXChooseVisual(dpy, DefaultScreen(dpy), attribs);
    if (!vi) fail("glXChooseVisual failed");
    const int w = 96, h = 80;
    Pixmap pm = XCreatePixmap(dpy, RootWindow(dpy, vi->screen), w, h, vi->depth);
    GLXPixmap gpm = glXCreateGLXPixmap(dpy, vi, pm);
    GLXContext ctx = glXCreateContext(dpy, vi, NULL, True);
    if (!gpm || !ctx || !glXMakeCurrent(dpy, gpm, ctx)) fail("glXCreateGLXPixmap/glXMakeCurrent failed");
    fprintf(stderr, "GL_RENDERER: %s\n", (const char *)glGetString(GL_RENDERER));
    glViewport(0, 0, w, h);
    GLuint t;
    glGenTextures(1, &t);
    glBindTexture(GL_TEXTURE_2D, t);
    checker_texture();
    glClearColor(0.1f, 0.3f, 0.2f, 1);
    glClear(GL_COLOR_BUFFER_BIT);
    small_scene();
    check_gl("scene");
    glFinish();
    if (argc > 2) write_read_pixels(argv[2], w, h);
    glXSwapBuffers(dpy, gpm);
    glXWaitGL();
    write_x_drawable(dpy, pm, w, h, argv[1]);
    glXMakeCurrent(dpy, None, NULL);
    glXDestroyContext(dpy, ctx);
    glXDestroyGLXPixmap(dpy, gpm);
    XFreePixmap(dpy, pm);
    XFree(vi);
    XCloseDisplay(dpy);
    return 0;
}
