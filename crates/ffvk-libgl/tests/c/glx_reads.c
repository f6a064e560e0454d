/* Every read and write of a GLX window's framebuffer in GL's order: a 128x128 window,
 * a scene whose red and blue parts sit in different corners (a channel swap or a row flip
 * shows), then glCopyTexImage2D of its lower-left quarter drawn back as a texture,
 * glDrawPixels of an RGBA gradient, glCopyPixels, and the accumulation buffer (GL_LOAD and
 * GL_RETURN of 1.0: its return pass draws into the window; llvmpipe's GL_RETURN of 0.8 on
 * this visual gives 161 where 0.8 x 178 is 142, so the scale stays 1). The back buffer is
 * read with glReadPixels before the swap (argv[1]), the window with XGetImage after
 * glXWaitGL (argv[2]). Run under Xvfb. */
#include <GL/gl.h>
#include <GL/glx.h>
#include "xcommon.h"

#define W 128
#define H 128

static void scene(void) {
    glViewport(0, 0, W, H);
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    glOrtho(0, W, 0, H, -1, 1);
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
    glClearColor(0.1f, 0.2f, 0.7f, 1);
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    glBegin(GL_TRIANGLES); /* red-dominated, lower left */
    glColor3f(1, 0.1f, 0); glVertex2f(4, 4);
    glColor3f(0.9f, 0.5f, 0.1f); glVertex2f(60, 8);
    glColor3f(0.8f, 0, 0.3f); glVertex2f(10, 58);
    glEnd();
    glColor3f(0.1f, 0.3f, 1); /* blue, upper right */
    glRectf(80, 84, 120, 124);
    glColor3f(1, 1, 0); /* yellow bar, bottom right */
    glRectf(70, 2, 126, 10);
}

int main(int argc, char **argv) {
    if (argc < 3) return 2;
    Display *dpy = XOpenDisplay(NULL);
    if (!dpy) fail("no X display");
    int attrs[] = {GLX_RGBA, GLX_DOUBLEBUFFER, GLX_RED_SIZE, 8, GLX_GREEN_SIZE, 8, GLX_BLUE_SIZE, 8,
                   GLX_DEPTH_SIZE, 16, GLX_ACCUM_RED_SIZE, 16, GLX_ACCUM_GREEN_SIZE, 16,
                   GLX_ACCUM_BLUE_SIZE, 16, None};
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

    /* A first frame swapped, so the reads below come from a window that has presented. */
    scene();
    glXSwapBuffers(dpy, win);

    scene();
    GLuint tex;
    glGenTextures(1, &tex);
    glBindTexture(GL_TEXTURE_2D, tex);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_NEAREST);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_NEAREST);
    glCopyTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA, 0, 0, 64, 64, 0);
    check_gl("glCopyTexImage2D");
    /* The copied quarter drawn upper left, at half size. */
    glEnable(GL_TEXTURE_2D);
    glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_REPLACE);
    glBegin(GL_QUADS);
    glTexCoord2f(0, 0); glVertex2f(4, 70);
    glTexCoord2f(1, 0); glVertex2f(36, 70);
    glTexCoord2f(1, 1); glVertex2f(36, 102);
    glTexCoord2f(0, 1); glVertex2f(4, 102);
    glEnd();
    glDisable(GL_TEXTURE_2D);
    check_gl("textured quad");

    /* An RGBA gradient: red grows to the right, blue upwards. */
    static GLubyte grad[24 * 20 * 4];
    for (int y = 0; y < 20; y++)
        for (int x = 0; x < 24; x++) {
            GLubyte *p = grad + (y * 24 + x) * 4;
            p[0] = (GLubyte)(x * 10);
            p[1] = 40;
            p[2] = (GLubyte)(y * 12);
            p[3] = 255;
        }
    glRasterPos2i(44, 100);
    glDrawPixels(24, 20, GL_RGBA, GL_UNSIGNED_BYTE, grad);
    check_gl("glDrawPixels");

    /* The triangle's corner copied to the middle. */
    glRasterPos2i(60, 40);
    glCopyPixels(4, 4, 30, 24, GL_COLOR);
    check_gl("glCopyPixels");

    glAccum(GL_LOAD, 1.0f);
    glAccum(GL_RETURN, 1.0f);
    check_gl("glAccum");

    write_read_pixels(argv[1], W, H);
    glXSwapBuffers(dpy, win);
    glXWaitGL();
    XSync(dpy, False);
    write_x_drawable(dpy, win, W, H, argv[2]);
    glXMakeCurrent(dpy, None, NULL);
    glXDestroyContext(dpy, ctx);
    XCloseDisplay(dpy);
    return 0;
}
