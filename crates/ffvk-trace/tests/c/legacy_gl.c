/*
 * Tiny legacy-GL program traced by apitrace in the ffvk-trace tests.
 *
 * It runs headless: EGL surfaceless platform, desktop GL compatibility
 * context, rendering into an FBO.  The calls are chosen to exercise many
 * value types in the trace: floats, enums, bitmasks, blobs (glTexImage2D
 * pixel data), arrays (glGenTextures), strings (glGetString return) and
 * return values (glGetError).
 */
#define GL_GLEXT_PROTOTYPES 1
#include <EGL/egl.h>
#include <EGL/eglext.h>
#include <GL/gl.h>
#include <GL/glext.h>
#include <pthread.h>
#include <stdio.h>
#include <string.h>

#ifndef EGL_PLATFORM_SURFACELESS_MESA
#define EGL_PLATFORM_SURFACELESS_MESA 0x31DD
#endif

typedef void (*PFN_genfb)(GLsizei, GLuint *);
typedef void (*PFN_bindfb)(GLenum, GLuint);
typedef void (*PFN_fbtex)(GLenum, GLenum, GLenum, GLuint, GLint);
typedef GLenum (*PFN_checkfb)(GLenum);

/* A second thread makes a call too, so the trace has two thread numbers. */
static void *other_thread(void *arg)
{
    (void)arg;
    eglGetCurrentContext();
    return NULL;
}

int main(int argc, char **argv)
{
    PFNEGLGETPLATFORMDISPLAYEXTPROC get_platform_display =
        (PFNEGLGETPLATFORMDISPLAYEXTPROC)eglGetProcAddress("eglGetPlatformDisplayEXT");
    if (!get_platform_display) {
        fprintf(stderr, "no eglGetPlatformDisplayEXT\n");
        return 2;
    }
    EGLDisplay dpy = get_platform_display(EGL_PLATFORM_SURFACELESS_MESA, EGL_DEFAULT_DISPLAY, NULL);
    if (dpy == EGL_NO_DISPLAY) {
        fprintf(stderr, "no surfaceless display\n");
        return 2;
    }
    EGLint major = 0, minor = 0;
    if (!eglInitialize(dpy, &major, &minor)) {
        fprintf(stderr, "eglInitialize failed\n");
        return 2;
    }
    if (!eglBindAPI(EGL_OPENGL_API)) {
        fprintf(stderr, "eglBindAPI failed\n");
        return 2;
    }
    static const EGLint cfg_attribs[] = {
        EGL_SURFACE_TYPE, EGL_PBUFFER_BIT,
        EGL_RENDERABLE_TYPE, EGL_OPENGL_BIT,
        EGL_NONE,
    };
    EGLConfig cfg;
    EGLint ncfg = 0;
    if (!eglChooseConfig(dpy, cfg_attribs, &cfg, 1, &ncfg) || ncfg < 1) {
        fprintf(stderr, "eglChooseConfig failed\n");
        return 2;
    }
    static const EGLint ctx_attribs[] = {
        EGL_CONTEXT_OPENGL_PROFILE_MASK, EGL_CONTEXT_OPENGL_COMPATIBILITY_PROFILE_BIT,
        EGL_NONE,
    };
    EGLContext ctx = eglCreateContext(dpy, cfg, EGL_NO_CONTEXT, ctx_attribs);
    if (ctx == EGL_NO_CONTEXT) {
        fprintf(stderr, "eglCreateContext failed\n");
        return 2;
    }
    if (!eglMakeCurrent(dpy, EGL_NO_SURFACE, EGL_NO_SURFACE, ctx)) {
        fprintf(stderr, "eglMakeCurrent failed\n");
        return 2;
    }

    /* Go through eglGetProcAddress so the traced pointers are the wrapped ones. */
    PFN_genfb gen_fb = (PFN_genfb)eglGetProcAddress("glGenFramebuffers");
    PFN_bindfb bind_fb = (PFN_bindfb)eglGetProcAddress("glBindFramebuffer");
    PFN_fbtex fb_tex = (PFN_fbtex)eglGetProcAddress("glFramebufferTexture2D");
    PFN_checkfb check_fb = (PFN_checkfb)eglGetProcAddress("glCheckFramebufferStatus");
    if (!gen_fb || !bind_fb || !fb_tex || !check_fb) {
        fprintf(stderr, "missing FBO entry points\n");
        return 2;
    }

    const GLubyte *version = glGetString(GL_VERSION);
    (void)version;

    /* Render target: 16x16 RGBA texture. */
    GLuint targets[2];
    glGenTextures(2, targets);
    glBindTexture(GL_TEXTURE_2D, targets[0]);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_NEAREST);
    glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA8, 16, 16, 0, GL_RGBA, GL_UNSIGNED_BYTE, NULL);

    GLuint fbo = 0;
    gen_fb(1, &fbo);
    bind_fb(GL_FRAMEBUFFER, fbo);
    fb_tex(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_TEXTURE_2D, targets[0], 0);
    GLenum status = check_fb(GL_FRAMEBUFFER);
    (void)status;

    /* Source texture with real pixel data: a 4x4 RGBA checkerboard (64 bytes). */
    unsigned char pixels[4 * 4 * 4];
    for (int i = 0; i < 16; ++i) {
        unsigned char c = ((i / 4 + i % 4) & 1) ? 255 : 0;
        pixels[i * 4 + 0] = c;
        pixels[i * 4 + 1] = (unsigned char)(i * 16);
        pixels[i * 4 + 2] = 255 - c;
        pixels[i * 4 + 3] = 255;
    }
    glBindTexture(GL_TEXTURE_2D, targets[1]);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_NEAREST);
    glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA, 4, 4, 0, GL_RGBA, GL_UNSIGNED_BYTE, pixels);

    glViewport(0, 0, 16, 16);
    glClearColor(0.25f, 0.5f, 0.75f, 1.0f);
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);

    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    glOrtho(-1.0, 1.0, -1.0, 1.0, -1.0, 1.0);
    glEnable(GL_TEXTURE_2D);
    glBegin(GL_TRIANGLES);
    glColor3f(1.0f, 0.0f, 0.0f);
    glTexCoord2f(0.0f, 0.0f);
    glVertex3f(-1.0f, -1.0f, 0.0f);
    glColor3f(0.0f, 1.0f, 0.0f);
    glTexCoord2f(1.0f, 0.0f);
    glVertex3f(1.0f, -1.0f, 0.0f);
    glColor3f(0.0f, 0.0f, 1.0f);
    glTexCoord2f(0.5f, 1.0f);
    glVertex2i(0, 1);
    glEnd();

    /* Buffer object written through a mapping: apitrace records the written
     * bytes with a fake memcpy call.  And a multi-line shader string. */
    PFNGLGENBUFFERSPROC gen_buffers = (PFNGLGENBUFFERSPROC)eglGetProcAddress("glGenBuffers");
    PFNGLBINDBUFFERPROC bind_buffer = (PFNGLBINDBUFFERPROC)eglGetProcAddress("glBindBuffer");
    PFNGLBUFFERDATAPROC buffer_data = (PFNGLBUFFERDATAPROC)eglGetProcAddress("glBufferData");
    PFNGLMAPBUFFERPROC map_buffer = (PFNGLMAPBUFFERPROC)eglGetProcAddress("glMapBuffer");
    PFNGLUNMAPBUFFERPROC unmap_buffer = (PFNGLUNMAPBUFFERPROC)eglGetProcAddress("glUnmapBuffer");
    PFNGLCREATESHADERPROC create_shader = (PFNGLCREATESHADERPROC)eglGetProcAddress("glCreateShader");
    PFNGLSHADERSOURCEPROC shader_source = (PFNGLSHADERSOURCEPROC)eglGetProcAddress("glShaderSource");
    if (!gen_buffers || !bind_buffer || !buffer_data || !map_buffer || !unmap_buffer || !create_shader ||
        !shader_source) {
        fprintf(stderr, "missing GL 2 entry points\n");
        return 2;
    }
    GLuint vbo = 0;
    gen_buffers(1, &vbo);
    bind_buffer(GL_ARRAY_BUFFER, vbo);
    buffer_data(GL_ARRAY_BUFFER, 32, NULL, GL_STATIC_DRAW);
    void *mapped = map_buffer(GL_ARRAY_BUFFER, GL_WRITE_ONLY);
    if (mapped) {
        memset(mapped, 0x5a, 32);
    }
    unmap_buffer(GL_ARRAY_BUFFER);
    GLuint shader = create_shader(GL_VERTEX_SHADER);
    const GLchar *src = "void main() {\n\tgl_Position = vec4(0.0);\n}\n";
    shader_source(shader, 1, &src, NULL);

    pthread_t thread;
    if (pthread_create(&thread, NULL, other_thread, NULL) == 0) {
        pthread_join(thread, NULL);
    }

    if (argc > 1 && strcmp(argv[1], "crash") == 0) {
        /* Crash inside the driver, after apitrace has written the call's
         * enter event: the trace then ends with an incomplete call. */
        glReadPixels(0, 0, 16, 16, GL_RGBA, GL_UNSIGNED_BYTE, (void *)16);
    }

    unsigned char readback[16 * 16 * 4];
    glReadPixels(0, 0, 16, 16, GL_RGBA, GL_UNSIGNED_BYTE, readback);
    GLenum err = glGetError();
    glFinish();

    eglMakeCurrent(dpy, EGL_NO_SURFACE, EGL_NO_SURFACE, EGL_NO_CONTEXT);
    eglDestroyContext(dpy, ctx);
    eglTerminate(dpy);
    printf("status=0x%x err=0x%x px=%u,%u,%u,%u\n", status, err, readback[0], readback[1], readback[2], readback[3]);
    return 0;
}
