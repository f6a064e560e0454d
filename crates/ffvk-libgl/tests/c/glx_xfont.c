/* glXUseXFont: display lists of the X server's built-in "cursor" font (glyphs 32..127; Mesa
 * 22.3 answers GL_OUT_OF_MEMORY for the file fonts such as "fixed" here), two
 * lines of text drawn with glRasterPos + glCallLists in two colours,
 * one glyph also from a list called inside another list, in a window; the back buffer is
 * read with glReadPixels before the swap (argv[1]). Run under Xvfb. */
#include <GL/glx.h>

#include "xcommon.h"

int main(int argc, char **argv) {
    if (argc < 2) return 1;
    Display *dpy = XOpenDisplay(NULL);
    if (!dpy) fail("no X display");
    int attribs[] = {GLX_RGBA, GLX_RED_SIZE, 8, GLX_GREEN_SIZE, 8, GLX_BLUE_SIZE, 8, GLX_DOUBLEBUFFER, None};
    XVisualInfo *vi = glXChooseVisual(dpy, DefaultScreen(dpy), attribs);
    if (!vi) fail("glXChooseVisual");
    const int w = 160, h = 48;
    Window root = RootWindow(dpy, vi->screen);
    XSetWindowAttributes swa;
    memset(&swa, 0, sizeof swa);
    swa.colormap = XCreateColormap(dpy, root, vi->visual, AllocNone);
    Window win = XCreateWindow(dpy, root, 0, 0, w, h, 0, vi->depth, InputOutput, vi->visual, CWColormap, &swa);
    XMapWindow(dpy, win);
    XSync(dpy, False);
    GLXContext ctx = glXCreateContext(dpy, vi, NULL, True);
    if (!ctx || !glXMakeCurrent(dpy, win, ctx)) fail("window context");
    fprintf(stderr, "GL_RENDERER: %s\n", (const char *)glGetString(GL_RENDERER));
    Font font = XLoadFont(dpy, argc > 2 ? argv[2] : "cursor");
    GLuint base = glGenLists(96);
    glPixelStorei(GL_UNPACK_ALIGNMENT, 4); /* glXUseXFont must not depend on it */
    glXUseXFont(font, 32, 96, (int)base);
    GLuint twice = glGenLists(1);
    glNewList(twice, GL_COMPILE);
    glCallList(base + ('#' - 32));
    glCallList(base + ('#' - 32));
    glEndList();
    check_gl("glXUseXFont");
    glViewport(0, 0, w, h);
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    glOrtho(0, w, 0, h, -1, 1);
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
    glClearColor(0.05f, 0.1f, 0.2f, 1);
    glClear(GL_COLOR_BUFFER_BIT);
    /* A smooth background under the text (bitmaps replace what they cover). */
    glBegin(GL_QUADS);
    glColor3f(0.1f, 0.1f, 0.3f); glVertex2i(0, 0);
    glColor3f(0.3f, 0.1f, 0.1f); glVertex2i(w, 0);
    glColor3f(0.3f, 0.1f, 0.1f); glVertex2i(w, h);
    glColor3f(0.1f, 0.1f, 0.3f); glVertex2i(0, h);
    glEnd();
    glListBase(base - 32);
    const char *l1 = "Hello, ffvk! 0123 {}", *l2 = "glXUseXFont: gjpqy|";
    glColor3f(1, 1, 0.6f);
    glRasterPos2f(4.5f, 30.5f); /* pixel centres: no rounding ambiguity */
    glCallLists((GLsizei)strlen(l1), GL_UNSIGNED_BYTE, l1);
    glColor3f(0.4f, 1, 0.8f);
    glRasterPos2f(4.5f, 10.5f);
    glCallLists((GLsizei)strlen(l2), GL_UNSIGNED_BYTE, l2);
    glListBase(0);
    glCallList(twice);
    check_gl("text");
    write_read_pixels(argv[1], w, h);
    glXSwapBuffers(dpy, win);
    glXMakeCurrent(dpy, None, NULL);
    glXDestroyContext(dpy, ctx);
    XDestroyWindow(dpy, win);
    XUnloadFont(dpy, font);
    XFree(vi);
    XCloseDisplay(dpy);
    return 0;
}
