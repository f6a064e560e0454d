/* Two GLX contexts in one share group on a GLX pbuffer (glXChooseFBConfig with
 * GLX_PBUFFER_BIT, glXCreatePbuffer, glXMakeContextCurrent): context A creates a texture,
 * a buffer object and a display list; context B (created with A as its share context)
 * draws with all three, and each context keeps its own state (clear colour, enables,
 * matrices, bindings) across the switches. The pbuffer is read with glReadPixels
 * (argv[1]). Run under Xvfb. */
#include <GL/glx.h>
#include <GL/glext.h>

#include "xcommon.h"

static PFNGLGENBUFFERSPROC genBuffers;
static PFNGLBINDBUFFERPROC bindBuffer;
static PFNGLBUFFERDATAPROC bufferData;

static void expect(int ok, const char *what) {
    if (!ok) {
        fprintf(stderr, "state check failed: %s\n", what);
        exit(6);
    }
}

int main(int argc, char **argv) {
    if (argc < 2) return 1;
    Display *dpy = XOpenDisplay(NULL);
    if (!dpy) fail("no X display");
    int attribs[] = {GLX_DRAWABLE_TYPE, GLX_PBUFFER_BIT, GLX_RENDER_TYPE, GLX_RGBA_BIT, GLX_RED_SIZE, 8,
                     GLX_GREEN_SIZE, 8, GLX_BLUE_SIZE, 8, GLX_DEPTH_SIZE, 16, None};
    int n = 0;
    GLXFBConfig *cfg = glXChooseFBConfig(dpy, DefaultScreen(dpy), attribs, &n);
    if (!cfg || n < 1) fail("glXChooseFBConfig found no pbuffer config");
    const int w = 120, h = 100;
    int pb_attribs[] = {GLX_PBUFFER_WIDTH, w, GLX_PBUFFER_HEIGHT, h, None};
    GLXPbuffer pb = glXCreatePbuffer(dpy, cfg[0], pb_attribs);
    unsigned int qw = 0, qh = 0;
    glXQueryDrawable(dpy, pb, GLX_WIDTH, &qw);
    glXQueryDrawable(dpy, pb, GLX_HEIGHT, &qh);
    if (!pb || qw != (unsigned)w || qh != (unsigned)h) fail("glXCreatePbuffer/glXQueryDrawable");
    GLXContext a = glXCreateNewContext(dpy, cfg[0], GLX_RGBA_TYPE, NULL, True);
    GLXContext b = glXCreateNewContext(dpy, cfg[0], GLX_RGBA_TYPE, a, True);
    if (!a || !b) fail("glXCreateNewContext failed");
    genBuffers = (PFNGLGENBUFFERSPROC)glXGetProcAddress((const GLubyte *)"glGenBuffers");
    bindBuffer = (PFNGLBINDBUFFERPROC)glXGetProcAddress((const GLubyte *)"glBindBuffer");
    bufferData = (PFNGLBUFFERDATAPROC)glXGetProcAddress((const GLubyte *)"glBufferData");

    /* A: the shared objects, and A's own state. */
    if (!glXMakeContextCurrent(dpy, pb, pb, a)) fail("glXMakeContextCurrent(A)");
    fprintf(stderr, "GL_RENDERER: %s\n", (const char *)glGetString(GL_RENDERER));
    GLuint tex, vbo, list = glGenLists(1);
    glGenTextures(1, &tex);
    glBindTexture(GL_TEXTURE_2D, tex);
    checker_texture();
    static const GLfloat fan[] = {0.3f, -0.9f, 0.9f, -0.9f, 0.9f, -0.2f, 0.5f, -0.1f};
    genBuffers(1, &vbo);
    bindBuffer(GL_ARRAY_BUFFER, vbo);
    bufferData(GL_ARRAY_BUFFER, sizeof fan, fan, GL_STATIC_DRAW);
    bindBuffer(GL_ARRAY_BUFFER, 0);
    glNewList(list, GL_COMPILE);
    small_scene();
    glEndList();
    glClearColor(0.6f, 0.1f, 0.1f, 1);
    glEnable(GL_CULL_FACE);
    glCullFace(GL_FRONT_AND_BACK);
    glMatrixMode(GL_MODELVIEW);
    glTranslatef(5, 0, 0);
    check_gl("A setup");

    /* B: GL's initial state of its own, A's objects. */
    if (!glXMakeContextCurrent(dpy, pb, pb, b)) fail("glXMakeContextCurrent(B)");
    GLfloat cc[4];
    glGetFloatv(GL_COLOR_CLEAR_VALUE, cc);
    expect(cc[0] == 0 && cc[1] == 0 && cc[3] == 0, "B's clear colour is GL's initial one");
    expect(!glIsEnabled(GL_CULL_FACE), "A's GL_CULL_FACE is not B's");
    GLint bound = -1;
    glGetIntegerv(GL_TEXTURE_BINDING_2D, &bound);
    expect(bound == 0, "B's texture binding is 0");
    expect(glIsList(list) && glIsTexture(tex), "A's list and texture are B's");
    glViewport(0, 0, w, h);
    glClearColor(0.1f, 0.15f, 0.35f, 1);
    glClear(GL_COLOR_BUFFER_BIT);
    glBindTexture(GL_TEXTURE_2D, tex);
    glCallList(list);
    /* A's buffer object, drawn from B. */
    bindBuffer(GL_ARRAY_BUFFER, vbo);
    glEnableClientState(GL_VERTEX_ARRAY);
    glVertexPointer(2, GL_FLOAT, 0, (const void *)0);
    glColor3f(1, 1, 0);
    glLoadIdentity();
    glDrawArrays(GL_TRIANGLE_FAN, 0, 4);
    glDisableClientState(GL_VERTEX_ARRAY);
    bindBuffer(GL_ARRAY_BUFFER, 0);
    check_gl("B draw");

    /* Back to A: its state is as it left it. */
    if (!glXMakeContextCurrent(dpy, pb, pb, a)) fail("glXMakeContextCurrent(A again)");
    glGetFloatv(GL_COLOR_CLEAR_VALUE, cc);
    expect(cc[0] > 0.59f && cc[0] < 0.61f, "A keeps its clear colour");
    expect(glIsEnabled(GL_CULL_FACE), "A keeps GL_CULL_FACE");
    GLfloat mv[16];
    glGetFloatv(GL_MODELVIEW_MATRIX, mv);
    expect(mv[12] == 5, "A keeps its modelview matrix");
    glDisable(GL_CULL_FACE);
    glLoadIdentity();
    glScalef(0.3f, 0.3f, 1);
    glTranslatef(-2, 2, 0);
    glBindTexture(GL_TEXTURE_2D, tex);
    glCallList(list);
    check_gl("A draw");
    write_read_pixels(argv[1], w, h);

    glXMakeContextCurrent(dpy, None, None, NULL);
    glXDestroyContext(dpy, a);
    /* B outlives A: the shared objects with it. */
    if (!glXMakeContextCurrent(dpy, pb, pb, b)) fail("glXMakeContextCurrent(B after A's destruction)");
    expect(glIsList(list), "the list outlives A");
    glXMakeContextCurrent(dpy, None, None, NULL);
    glXDestroyContext(dpy, b);
    glXDestroyPbuffer(dpy, pb);
    XFree(cfg);
    XCloseDisplay(dpy);
    return 0;
}
