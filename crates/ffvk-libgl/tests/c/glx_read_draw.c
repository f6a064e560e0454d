/* Different draw and read drawables (GLX 1.3 section 3.3.7): one context draws scene A
 * into pbuffer P1 and scene B into pbuffer P2 (P1 keeps its pixels meanwhile), then is
 * made current with draw = P2, read = P1 (glXMakeContextCurrent): glReadPixels reads P1
 * (argv[1]); glCopyPixels copies a block of P1 into P2; glCopyTexImage2D takes a texture
 * from P1 that is drawn into P2. Then glXMakeCurrentReadSGI(P1, P2) and glReadPixels of
 * P2 (argv[2]: B with A's block and texture), and draw = read = P1 again: P1 unchanged by
 * all that (argv[3]); glAccum's error with read = draw and read != draw. Prints what glXGetCurrentDrawable/ReadDrawable answer. Run under
 * Xvfb. */
#include <GL/glx.h>

#include "xcommon.h"

#define W 64
#define H 48

typedef Bool (*MakeCurrentRead)(Display *, GLXDrawable, GLXDrawable, GLXContext);

static Display *dpy;

static void ortho(void) {
    glViewport(0, 0, W, H);
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    glOrtho(0, W, 0, H, -1, 1);
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
}

/* Scene A: a smooth quad over a dark clear, a yellow bar. */
static void scene_a(void) {
    ortho();
    glClearColor(0.05f, 0.1f, 0.2f, 1);
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    glBegin(GL_TRIANGLES);
    glColor3f(1, 0, 0); glVertex2f(4, 4);
    glColor3f(0, 1, 0); glVertex2f(60, 8);
    glColor3f(0, 0, 1); glVertex2f(30, 44);
    glEnd();
    glColor3f(1, 1, 0.2f);
    glRectf(40, 30, 62, 40);
    check_gl("scene A");
}

/* Scene B: a grey clear and a magenta square. */
static void scene_b(void) {
    ortho();
    glClearColor(0.5f, 0.5f, 0.5f, 1);
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    glColor3f(0.9f, 0.1f, 0.8f);
    glRectf(8, 8, 28, 28);
    check_gl("scene B");
}

static const char *name(GLXDrawable d, GLXPbuffer p1, GLXPbuffer p2) {
    return d == p1 ? "P1" : d == p2 ? "P2" : d == None ? "None" : "another";
}

static void print_current(const char *when, GLXPbuffer p1, GLXPbuffer p2) {
    printf("%s: draw %s, read %s\n", when, name(glXGetCurrentDrawable(), p1, p2),
           name(glXGetCurrentReadDrawable(), p1, p2));
}

int main(int argc, char **argv) {
    if (argc < 4) return 2;
    dpy = XOpenDisplay(NULL);
    if (!dpy) fail("no X display");
    int attrs[] = {GLX_DRAWABLE_TYPE, GLX_PBUFFER_BIT, GLX_RENDER_TYPE, GLX_RGBA_BIT, GLX_RED_SIZE, 8,
                   GLX_GREEN_SIZE, 8, GLX_BLUE_SIZE, 8, GLX_DEPTH_SIZE, 16, GLX_ACCUM_RED_SIZE, 8,
                   GLX_ACCUM_GREEN_SIZE, 8, GLX_ACCUM_BLUE_SIZE, 8, None};
    int n = 0;
    GLXFBConfig *cfg = glXChooseFBConfig(dpy, DefaultScreen(dpy), attrs, &n);
    if (!cfg || n < 1) fail("glXChooseFBConfig");
    int pa[] = {GLX_PBUFFER_WIDTH, W, GLX_PBUFFER_HEIGHT, H, None};
    GLXPbuffer p1 = glXCreatePbuffer(dpy, cfg[0], pa), p2 = glXCreatePbuffer(dpy, cfg[0], pa);
    GLXContext ctx = glXCreateNewContext(dpy, cfg[0], GLX_RGBA_TYPE, NULL, True);
    if (!p1 || !p2 || !ctx) fail("glXCreatePbuffer/glXCreateNewContext");
    MakeCurrentRead sgi = (MakeCurrentRead)glXGetProcAddress((const GLubyte *)"glXMakeCurrentReadSGI");

    if (!glXMakeContextCurrent(dpy, p1, p1, ctx)) fail("current on P1");
    scene_a();
    glFinish();
    if (!glXMakeContextCurrent(dpy, p2, p2, ctx)) fail("current on P2");
    scene_b();

    /* Draw P2, read P1. */
    if (!glXMakeContextCurrent(dpy, p2, p1, ctx)) fail("glXMakeContextCurrent(draw P2, read P1)");
    print_current("draw P2 read P1", p1, p2);
    write_read_pixels(argv[1], W, H);
    /* glCopyPixels: P1's lower-left 24x20 block into P2 at (36, 24). */
    ortho();
    glRasterPos2i(36, 24);
    glCopyPixels(0, 0, 24, 20, GL_COLOR);
    /* glCopyTexImage2D of P1's 32x32 at (24, 8), drawn 1:1 into P2's upper-left corner. */
    GLuint tex;
    glGenTextures(1, &tex);
    glBindTexture(GL_TEXTURE_2D, tex);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_NEAREST);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_NEAREST);
    glCopyTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA, 24, 8, 32, 32, 0);
    glEnable(GL_TEXTURE_2D);
    glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_REPLACE);
    glBegin(GL_QUADS);
    glTexCoord2f(0, 0); glVertex2f(0, 16);
    glTexCoord2f(1, 0); glVertex2f(32, 16);
    glTexCoord2f(1, 1); glVertex2f(32, 48);
    glTexCoord2f(0, 1); glVertex2f(0, 48);
    glEnd();
    glDisable(GL_TEXTURE_2D);
    check_gl("copies from the read drawable");

    /* Read P2 through the SGI call (draw P1, read P2): what the copies drew. */
    /* (Mesa's glXGetCurrentDrawable/ReadDrawable still name P2/P1 after this call, though
     * its reads come from P2: not printed.) */
    if (!sgi || !sgi(dpy, p1, p2, ctx)) fail("glXMakeCurrentReadSGI(draw P1, read P2)");
    write_read_pixels(argv[2], W, H);

    /* P1 as both: scene A as drawn. */
    if (!glXMakeContextCurrent(dpy, p1, p1, ctx)) fail("current on P1 again");
    print_current("P1 again", p1, p2);
    write_read_pixels(argv[3], W, H);

    /* glAccum: GL_INVALID_OPERATION while read != draw (Mesa, after GLX_SGI_make_current_read),
     * none with one drawable. */
    glAccum(GL_LOAD, 0.5f);
    printf("glAccum, read = draw: error 0x%x\n", glGetError());
    if (!glXMakeContextCurrent(dpy, p2, p1, ctx)) fail("glXMakeContextCurrent(draw P2, read P1) again");
    glAccum(GL_LOAD, 0.5f);
    printf("glAccum, read != draw: error 0x%x\n", glGetError());

    glXMakeContextCurrent(dpy, None, None, NULL);
    print_current("released", p1, p2);
    glXDestroyContext(dpy, ctx);
    glXDestroyPbuffer(dpy, p1);
    glXDestroyPbuffer(dpy, p2);
    XFree(cfg);
    XCloseDisplay(dpy);
    return 0;
}
