/* A plain GLX/Xlib program: glXChooseVisual, a 256x256 window, glXCreateContext,
 * glXMakeCurrent, 8 animated frames of a lit sphere over a textured floor presented with
 * glXSwapBuffers, then a resize to 200x160 (the program follows with glViewport, as on
 * ConfigureNotify) and 3 more frames. The last frame's back buffer is read with
 * glReadPixels before its swap and written to argv[1]; what the window shows after that
 * swap is read back with XGetImage and written to argv[2] (when given): presentation
 * must show exactly the rendered frame. Run under Xvfb. */
#include <GL/gl.h>
#include <GL/glx.h>
#include <X11/Xlib.h>
#include <X11/Xutil.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

static void check_gl(const char *where) {
    GLenum e = glGetError();
    if (e != GL_NO_ERROR) {
        fprintf(stderr, "GL error 0x%x at %s\n", e, where);
        exit(3);
    }
}

static void sphere(float r, int stacks, int slices) {
    for (int i = 0; i < stacks; i++) {
        double a0 = M_PI * i / stacks - M_PI / 2, a1 = M_PI * (i + 1) / stacks - M_PI / 2;
        glBegin(GL_QUAD_STRIP);
        for (int j = 0; j <= slices; j++) {
            double b = 2 * M_PI * j / slices;
            glNormal3d(cos(a1) * cos(b), sin(a1), cos(a1) * sin(b));
            glVertex3d(r * cos(a1) * cos(b), r * sin(a1), r * cos(a1) * sin(b));
            glNormal3d(cos(a0) * cos(b), sin(a0), cos(a0) * sin(b));
            glVertex3d(r * cos(a0) * cos(b), r * sin(a0), r * cos(a0) * sin(b));
        }
        glEnd();
    }
}

static void frame(int n, int w, int h) {
    glViewport(0, 0, w, h);
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    double t = 0.6, a = (double)w / h;
    glFrustum(-t * a, t * a, -t, t, 1.0, 20.0);
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
    glTranslatef(0, -0.5f, -5);
    glRotatef(20, 1, 0, 0);
    glRotatef(9.0f * n, 0, 1, 0);
    glClearColor(0.2f, 0.25f, 0.3f, 1);
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    glDisable(GL_LIGHTING);
    glEnable(GL_TEXTURE_2D);
    glBegin(GL_QUADS);
    glColor3f(1, 1, 1);
    glTexCoord2f(0, 0); glVertex3f(-3, 0, -3);
    glTexCoord2f(0, 4); glVertex3f(-3, 0, 3);
    glTexCoord2f(4, 4); glVertex3f(3, 0, 3);
    glTexCoord2f(4, 0); glVertex3f(3, 0, -3);
    glEnd();
    glDisable(GL_TEXTURE_2D);
    glEnable(GL_LIGHTING);
    glPushMatrix();
    glTranslatef(0, 1.0f + 0.3f * (float)sin(n * 0.5), 0);
    sphere(0.9f, 24, 32);
    glPopMatrix();
    check_gl("frame");
}

static void write_ppm(const char *path, int w, int h) {
    unsigned char *rgba = malloc((size_t)w * h * 4);
    glReadPixels(0, 0, w, h, GL_RGBA, GL_UNSIGNED_BYTE, rgba);
    check_gl("glReadPixels");
    FILE *f = fopen(path, "wb");
    if (!f) exit(4);
    fprintf(f, "P6\n%d %d\n255\n", w, h);
    for (int y = h - 1; y >= 0; y--)
        for (int x = 0; x < w; x++) fwrite(rgba + ((size_t)y * w + x) * 4, 1, 3, f);
    fclose(f);
    free(rgba);
}

int main(int argc, char **argv) {
    if (argc < 2) return 1;
    Display *dpy = XOpenDisplay(NULL);
    if (!dpy) {
        fprintf(stderr, "no X display\n");
        return 2;
    }
    int err, ev;
    if (!glXQueryExtension(dpy, &err, &ev)) return 2;
    int attribs[] = {GLX_RGBA, GLX_RED_SIZE, 8, GLX_GREEN_SIZE, 8, GLX_BLUE_SIZE, 8,
                     GLX_DEPTH_SIZE, 24, GLX_DOUBLEBUFFER, None};
    XVisualInfo *vi = glXChooseVisual(dpy, DefaultScreen(dpy), attribs);
    if (!vi) {
        fprintf(stderr, "glXChooseVisual failed\n");
        return 2;
    }
    Window root = RootWindow(dpy, vi->screen);
    XSetWindowAttributes swa;
    memset(&swa, 0, sizeof swa);
    swa.colormap = XCreateColormap(dpy, root, vi->visual, AllocNone);
    swa.event_mask = StructureNotifyMask;
    Window win = XCreateWindow(dpy, root, 0, 0, 256, 256, 0, vi->depth, InputOutput, vi->visual,
                               CWColormap | CWEventMask, &swa);
    XMapWindow(dpy, win);
    XSync(dpy, False);
    GLXContext ctx = glXCreateContext(dpy, vi, NULL, True);
    if (!ctx || !glXMakeCurrent(dpy, win, ctx)) {
        fprintf(stderr, "glXCreateContext/glXMakeCurrent failed\n");
        return 2;
    }
    fprintf(stderr, "GL_RENDERER: %s | GLX: %s\n", (const char *)glGetString(GL_RENDERER),
            glXQueryExtensionsString(dpy, vi->screen));

    static GLubyte tex[64 * 64 * 3];
    for (int y = 0; y < 64; y++)
        for (int x = 0; x < 64; x++) {
            int on = ((x / 8) ^ (y / 8)) & 1;
            tex[(y * 64 + x) * 3 + 0] = on ? 230 : 60;
            tex[(y * 64 + x) * 3 + 1] = on ? 230 : 120;
            tex[(y * 64 + x) * 3 + 2] = on ? 230 : 60;
        }
    GLuint t;
    glGenTextures(1, &t);
    glBindTexture(GL_TEXTURE_2D, t);
    glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
    glTexImage2D(GL_TEXTURE_2D, 0, GL_RGB, 64, 64, 0, GL_RGB, GL_UNSIGNED_BYTE, tex);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_NEAREST);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_NEAREST);
    const GLfloat pos[] = {1, 2, 3, 0}, red[] = {0.9f, 0.2f, 0.1f, 1}, spec[] = {1, 1, 1, 1};
    glLightfv(GL_LIGHT0, GL_POSITION, pos);
    glEnable(GL_LIGHT0);
    glMaterialfv(GL_FRONT, GL_AMBIENT_AND_DIFFUSE, red);
    glMaterialfv(GL_FRONT, GL_SPECULAR, spec);
    glMaterialf(GL_FRONT, GL_SHININESS, 32);
    glEnable(GL_DEPTH_TEST);

    for (int n = 0; n < 8; n++) {
        frame(n, 256, 256);
        glXSwapBuffers(dpy, win);
    }
    XResizeWindow(dpy, win, 200, 160);
    XSync(dpy, False);
    for (int n = 8; n < 11; n++) {
        frame(n, 200, 160);
        if (n == 10) write_ppm(argv[1], 200, 160);
        glXSwapBuffers(dpy, win);
    }
    if (argc > 2) {
        glXWaitGL();
        XSync(dpy, False);
        XImage *img = XGetImage(dpy, win, 0, 0, 200, 160, AllPlanes, ZPixmap);
        FILE *f = img ? fopen(argv[2], "wb") : NULL;
        if (!f) return 4;
        fprintf(f, "P6\n200 160\n255\n");
        for (int y = 0; y < 160; y++)
            for (int x = 0; x < 200; x++) {
                unsigned long p = XGetPixel(img, x, y);
                unsigned char rgb[3] = {(unsigned char)((p & img->red_mask) >> 16),
                                        (unsigned char)((p & img->green_mask) >> 8),
                                        (unsigned char)(p & img->blue_mask)};
                fwrite(rgb, 1, 3, f);
            }
        fclose(f);
        XDestroyImage(img);
    }
    glXMakeCurrent(dpy, None, NULL);
    glXDestroyContext(dpy, ctx);
    XDestroyWindow(dpy, win);
    XFree(vi);
    XCloseDisplay(dpy);
    return 0;
}
