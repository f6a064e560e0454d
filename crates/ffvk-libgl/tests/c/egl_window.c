/* EGL on X11: eglGetPlatformDisplay(EGL_PLATFORM_X11_KHR, Display*), a window config,
 * eglCreateWindowSurface on a 160x120 X window, 4 frames presented with eglSwapBuffers.
 * The last frame is read with glReadPixels before its swap (argv[1]) and what the
 * window shows after it with XGetImage (argv[2]). Then a second context shares the first's
 * texture (eglCreateContext with a share context) with its own state. Run under Xvfb. */
#include <EGL/egl.h>
#include <EGL/eglext.h>

#include "xcommon.h"

int main(int argc, char **argv) {
    if (argc < 3) return 1;
    Display *x = XOpenDisplay(NULL);
    if (!x) fail("no X display");
    EGLDisplay dpy = eglGetPlatformDisplay(EGL_PLATFORM_X11_KHR, x, NULL);
    if (dpy == EGL_NO_DISPLAY || !eglInitialize(dpy, NULL, NULL)) fail("eglInitialize");
    EGLint attribs[] = {EGL_SURFACE_TYPE, EGL_WINDOW_BIT, EGL_RENDERABLE_TYPE, EGL_OPENGL_BIT, EGL_RED_SIZE, 8,
                        EGL_GREEN_SIZE, 8, EGL_BLUE_SIZE, 8, EGL_NONE};
    EGLConfig cfg;
    EGLint n = 0;
    if (!eglChooseConfig(dpy, attribs, &cfg, 1, &n) || n < 1) fail("eglChooseConfig");
    EGLint vid = 0;
    eglGetConfigAttrib(dpy, cfg, EGL_NATIVE_VISUAL_ID, &vid);
    XVisualInfo tmpl;
    tmpl.visualid = (VisualID)vid;
    int nv = 0;
    XVisualInfo *vi = XGetVisualInfo(x, VisualIDMask, &tmpl, &nv);
    if (!vi) fail("no X visual for the config");
    Window root = RootWindow(x, DefaultScreen(x));
    XSetWindowAttributes swa;
    memset(&swa, 0, sizeof swa);
    swa.colormap = XCreateColormap(x, root, vi->visual, AllocNone);
    const int w = 160, h = 120;
    Window win = XCreateWindow(x, root, 0, 0, w, h, 0, vi->depth, InputOutput, vi->visual, CWColormap, &swa);
    XMapWindow(x, win);
    XSync(x, False);
    if (!eglBindAPI(EGL_OPENGL_API)) fail("eglBindAPI");
    EGLContext ctx = eglCreateContext(dpy, cfg, EGL_NO_CONTEXT, NULL);
    EGLSurface surf = eglCreateWindowSurface(dpy, cfg, (EGLNativeWindowType)win, NULL);
    if (ctx == EGL_NO_CONTEXT || surf == EGL_NO_SURFACE) fail("eglCreateContext/eglCreateWindowSurface");
    if (!eglMakeCurrent(dpy, surf, surf, ctx)) fail("eglMakeCurrent");
    if (eglGetCurrentSurface(EGL_DRAW) != surf) fail("eglGetCurrentSurface");
    EGLint sw = 0;
    eglQuerySurface(dpy, surf, EGL_WIDTH, &sw);
    if (sw != w) fail("eglQuerySurface(EGL_WIDTH)");
    eglSwapInterval(dpy, 1);
    fprintf(stderr, "GL_RENDERER: %s\n", (const char *)glGetString(GL_RENDERER));
    GLuint t;
    glGenTextures(1, &t);
    glBindTexture(GL_TEXTURE_2D, t);
    checker_texture();
    glViewport(0, 0, w, h);
    for (int f = 0; f < 4; f++) {
        glClearColor(0.1f * f, 0.2f, 0.3f, 1);
        glClear(GL_COLOR_BUFFER_BIT);
        small_scene();
        check_gl("frame");
        if (f == 3) write_read_pixels(argv[1], w, h);
        eglSwapBuffers(dpy, surf);
    }
    eglWaitGL();
    write_x_drawable(x, win, w, h, argv[2]);
    /* A second context sharing the first's objects, on the same surface: the texture is
     * shared, the clear colour is its own. */
    EGLContext ctx2 = eglCreateContext(dpy, cfg, ctx, NULL);
    if (ctx2 == EGL_NO_CONTEXT || !eglMakeCurrent(dpy, surf, surf, ctx2)) fail("shared eglCreateContext");
    GLfloat cc[4];
    glGetFloatv(GL_COLOR_CLEAR_VALUE, cc);
    if (!glIsTexture(t) || cc[0] != 0 || cc[1] != 0) fail("shared context: texture not shared or state not its own");
    if (!eglMakeCurrent(dpy, surf, surf, ctx)) fail("eglMakeCurrent back");
    glGetFloatv(GL_COLOR_CLEAR_VALUE, cc);
    if (cc[1] < 0.19f || cc[1] > 0.21f) fail("first context lost its clear colour");
    eglDestroyContext(dpy, ctx2);
    eglMakeCurrent(dpy, EGL_NO_SURFACE, EGL_NO_SURFACE, EGL_NO_CONTEXT);
    eglDestroySurface(dpy, surf);
    eglDestroyContext(dpy, ctx);
    eglTerminate(dpy);
    XDestroyWindow(x, win);
    XFree(vi);
    XCloseDisplay(x);
    return 0;
}
