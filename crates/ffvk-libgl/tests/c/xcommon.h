/* Shared by the X11 test programs (GLX pbuffer/pixmap/shared contexts, EGL window):
 * GL error checks and PPM writers for glReadPixels and XGetImage results. Nothing here
 * knows which libGL/libEGL it runs on. */
#include <GL/gl.h>
#include <X11/Xlib.h>
#include <X11/Xutil.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

static inline void check_gl(const char *where) {
    GLenum e = glGetError();
    if (e != GL_NO_ERROR) {
        fprintf(stderr, "GL error 0x%x at %s\n", e, where);
        exit(3);
    }
}

static inline void fail(const char *what) {
    fprintf(stderr, "%s\n", what);
    exit(5);
}

/* The bound framebuffer's w x h pixels (glReadPixels) as a PPM, top row first. */
static inline void write_read_pixels(const char *path, int w, int h) {
    unsigned char *rgba = malloc((size_t)w * h * 4);
    glPixelStorei(GL_PACK_ALIGNMENT, 4);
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

/* What an X drawable holds (XGetImage, 24-bit TrueColor) as a PPM. */
static inline void write_x_drawable(Display *dpy, Drawable d, int w, int h, const char *path) {
    XSync(dpy, False);
    XImage *img = XGetImage(dpy, d, 0, 0, w, h, AllPlanes, ZPixmap);
    FILE *f = img ? fopen(path, "wb") : NULL;
    if (!f) exit(4);
    fprintf(f, "P6\n%d %d\n255\n", w, h);
    /* A pixmap's image has no visual, so no masks: the screen's TrueColor layout. */
    unsigned long rm = img->red_mask ? img->red_mask : 0xff0000, gm = img->green_mask ? img->green_mask : 0xff00,
                  bm = img->blue_mask ? img->blue_mask : 0xff;
    for (int y = 0; y < h; y++)
        for (int x = 0; x < w; x++) {
            unsigned long p = XGetPixel(img, x, y);
            unsigned char rgb[3] = {(unsigned char)((p & rm) >> 16), (unsigned char)((p & gm) >> 8),
                                    (unsigned char)(p & bm)};
            fwrite(rgb, 1, 3, f);
        }
    fclose(f);
    XDestroyImage(img);
}

/* A 32x32 checker texture in the bound 2D texture object. */
static inline void checker_texture(void) {
    static GLubyte tex[32 * 32 * 3];
    for (int y = 0; y < 32; y++)
        for (int x = 0; x < 32; x++) {
            int on = ((x / 4) ^ (y / 4)) & 1;
            tex[(y * 32 + x) * 3 + 0] = on ? 240 : 40;
            tex[(y * 32 + x) * 3 + 1] = on ? 200 : 90;
            tex[(y * 32 + x) * 3 + 2] = on ? 60 : 160;
        }
    glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
    glTexImage2D(GL_TEXTURE_2D, 0, GL_RGB, 32, 32, 0, GL_RGB, GL_UNSIGNED_BYTE, tex);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_NEAREST);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_NEAREST);
}

/* A small scene: a textured quad and a smooth-shaded triangle (pixel-centre friendly). */
static inline void small_scene(void) {
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    glOrtho(-1, 1, -1, 1, -1, 1);
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
    glRotatef(20, 0, 0, 1);
    glEnable(GL_TEXTURE_2D);
    glBegin(GL_QUADS);
    glColor3f(1, 1, 1);
    glTexCoord2f(0, 0); glVertex2f(-0.8f, -0.8f);
    glTexCoord2f(2, 0); glVertex2f(0.1f, -0.8f);
    glTexCoord2f(2, 2); glVertex2f(0.1f, 0.1f);
    glTexCoord2f(0, 2); glVertex2f(-0.8f, 0.1f);
    glEnd();
    glDisable(GL_TEXTURE_2D);
    glBegin(GL_TRIANGLES);
    glColor3f(1, 0, 0); glVertex2f(0.0f, 0.2f);
    glColor3f(0, 1, 0); glVertex2f(0.9f, 0.3f);
    glColor3f(0, 0, 1); glVertex2f(0.4f, 0.9f);
    glEnd();
}
