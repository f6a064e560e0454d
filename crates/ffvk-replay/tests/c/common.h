/*
 * Shared set-up of the ffvk-replay test programs: EGL surfaceless platform,
 * a desktop GL compatibility context, and a W x H FBO (RGBA8 colour texture
 * + 24-bit depth renderbuffer) that stays bound as the render target.
 *
 * Frames end with eglSwapBuffers on a 1x1 pbuffer: the swap marks the frame
 * boundary in the trace (what `-S frame` snapshots), while the image lives in
 * the FBO that is bound at that moment (glretrace snapshots the bound draw
 * framebuffer).
 */
#define GL_GLEXT_PROTOTYPES 1
#include <EGL/egl.h>
#include <EGL/eglext.h>
#include <GL/gl.h>
#include <GL/glext.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#ifndef EGL_PLATFORM_SURFACELESS_MESA
#define EGL_PLATFORM_SURFACELESS_MESA 0x31DD
#endif

static EGLDisplay g_dpy;
static EGLSurface g_surf;

static PFNGLGENFRAMEBUFFERSPROC p_gen_fb;
static PFNGLBINDFRAMEBUFFERPROC p_bind_fb;
static PFNGLFRAMEBUFFERTEXTURE2DPROC p_fb_tex;
static PFNGLCHECKFRAMEBUFFERSTATUSPROC p_check_fb;
static PFNGLGENRENDERBUFFERSPROC p_gen_rb;
static PFNGLBINDRENDERBUFFERPROC p_bind_rb;
static PFNGLRENDERBUFFERSTORAGEPROC p_rb_storage;
static PFNGLFRAMEBUFFERRENDERBUFFERPROC p_fb_rb;
static PFNGLACTIVETEXTUREPROC p_active_texture;

static void die(const char *what)
{
    fprintf(stderr, "%s failed\n", what);
    exit(2);
}

/* Context + FBO of w x h; returns the FBO name. */
static GLuint setup(int w, int h)
{
    PFNEGLGETPLATFORMDISPLAYEXTPROC get_platform_display =
        (PFNEGLGETPLATFORMDISPLAYEXTPROC)eglGetProcAddress("eglGetPlatformDisplayEXT");
    if (!get_platform_display)
        die("eglGetPlatformDisplayEXT");
    g_dpy = get_platform_display(EGL_PLATFORM_SURFACELESS_MESA, EGL_DEFAULT_DISPLAY, NULL);
    EGLint major, minor;
    if (g_dpy == EGL_NO_DISPLAY || !eglInitialize(g_dpy, &major, &minor))
        die("eglInitialize");
    if (!eglBindAPI(EGL_OPENGL_API))
        die("eglBindAPI");
    static const EGLint cfg_attribs[] = {EGL_SURFACE_TYPE, EGL_PBUFFER_BIT, EGL_RENDERABLE_TYPE, EGL_OPENGL_BIT,
                                         EGL_RED_SIZE, 8, EGL_GREEN_SIZE, 8, EGL_BLUE_SIZE, 8, EGL_NONE};
    EGLConfig cfg;
    EGLint n = 0;
    if (!eglChooseConfig(g_dpy, cfg_attribs, &cfg, 1, &n) || n < 1)
        die("eglChooseConfig");
    static const EGLint ctx_attribs[] = {EGL_CONTEXT_OPENGL_PROFILE_MASK,
                                         EGL_CONTEXT_OPENGL_COMPATIBILITY_PROFILE_BIT, EGL_NONE};
    EGLContext ctx = eglCreateContext(g_dpy, cfg, EGL_NO_CONTEXT, ctx_attribs);
    if (ctx == EGL_NO_CONTEXT)
        die("eglCreateContext");
    static const EGLint pb_attribs[] = {EGL_WIDTH, 1, EGL_HEIGHT, 1, EGL_NONE};
    g_surf = eglCreatePbufferSurface(g_dpy, cfg, pb_attribs);
    if (g_surf == EGL_NO_SURFACE)
        die("eglCreatePbufferSurface");
    if (!eglMakeCurrent(g_dpy, g_surf, g_surf, ctx))
        die("eglMakeCurrent");

    p_gen_fb = (PFNGLGENFRAMEBUFFERSPROC)eglGetProcAddress("glGenFramebuffers");
    p_bind_fb = (PFNGLBINDFRAMEBUFFERPROC)eglGetProcAddress("glBindFramebuffer");
    p_fb_tex = (PFNGLFRAMEBUFFERTEXTURE2DPROC)eglGetProcAddress("glFramebufferTexture2D");
    p_check_fb = (PFNGLCHECKFRAMEBUFFERSTATUSPROC)eglGetProcAddress("glCheckFramebufferStatus");
    p_gen_rb = (PFNGLGENRENDERBUFFERSPROC)eglGetProcAddress("glGenRenderbuffers");
    p_bind_rb = (PFNGLBINDRENDERBUFFERPROC)eglGetProcAddress("glBindRenderbuffer");
    p_rb_storage = (PFNGLRENDERBUFFERSTORAGEPROC)eglGetProcAddress("glRenderbufferStorage");
    p_fb_rb = (PFNGLFRAMEBUFFERRENDERBUFFERPROC)eglGetProcAddress("glFramebufferRenderbuffer");
    p_active_texture = (PFNGLACTIVETEXTUREPROC)eglGetProcAddress("glActiveTexture");
    if (!p_gen_fb || !p_bind_fb || !p_fb_tex || !p_check_fb || !p_gen_rb || !p_bind_rb || !p_rb_storage ||
        !p_fb_rb || !p_active_texture)
        die("FBO entry points");

    GLuint color;
    glGenTextures(1, &color);
    glBindTexture(GL_TEXTURE_2D, color);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_NEAREST);
    glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA8, w, h, 0, GL_RGBA, GL_UNSIGNED_BYTE, NULL);
    glBindTexture(GL_TEXTURE_2D, 0);
    GLuint depth;
    p_gen_rb(1, &depth);
    p_bind_rb(GL_RENDERBUFFER, depth);
    p_rb_storage(GL_RENDERBUFFER, GL_DEPTH_COMPONENT24, w, h);
    GLuint fbo;
    p_gen_fb(1, &fbo);
    p_bind_fb(GL_FRAMEBUFFER, fbo);
    p_fb_tex(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_TEXTURE_2D, color, 0);
    p_fb_rb(GL_FRAMEBUFFER, GL_DEPTH_ATTACHMENT, GL_RENDERBUFFER, depth);
    if (p_check_fb(GL_FRAMEBUFFER) != GL_FRAMEBUFFER_COMPLETE)
        die("FBO completeness");
    glViewport(0, 0, w, h);
    return fbo;
}

static void end_frame(void)
{
    eglSwapBuffers(g_dpy, g_surf);
}

/* Prints the GL error (recorded in the trace as glGetError's return). */
static void check(const char *where)
{
    GLenum e = glGetError();
    if (e != GL_NO_ERROR)
        fprintf(stderr, "GL error 0x%x at %s\n", e, where);
}
