/* ffvk-libgl's C-ABI promises, checked from C (run on ffvk's library only): honest
 * glGetString, unimplemented calls recording GL_INVALID_OPERATION, NULL arguments
 * recording GL_INVALID_VALUE instead of crashing, get-proc-address returning the very
 * functions the library exports (suffixed names too), and eglGetError. Prints "ok". */
#define GL_GLEXT_PROTOTYPES 1
#include "common.h"

typedef void (*fnptr)(void);
extern fnptr glXGetProcAddressARB(const GLubyte *);

static int failures;

static void expect(int ok, const char *what) {
    if (!ok) {
        fprintf(stderr, "FAILED: %s\n", what);
        failures++;
    }
}

int main(void) {
    egl_setup(16, 16, 1);
    const char *ext = (const char *)glGetString(GL_EXTENSIONS);
    expect(ext && strstr(ext, "GL_ARB_multitexture") != NULL, "GL_EXTENSIONS lists multitexture");
    expect(ext && strstr(ext, "GL_ARB_vertex_buffer_object") != NULL, "VBO extension claimed");
    expect(strncmp((const char *)glGetString(GL_VERSION), "2.1", 3) == 0, "GL_VERSION 2.1");
    const char *glsl = (const char *)glGetString(GL_SHADING_LANGUAGE_VERSION);
    expect(glsl && glsl[0] == 0, "no GLSL version (empty)");
    expect(glGetError() == GL_NO_ERROR, "GLSL version query is valid");
    expect(glGetString(0x1234) == NULL && glGetError() == GL_INVALID_ENUM, "unknown string is INVALID_ENUM");

    glUseProgram(0);
    expect(glGetError() == GL_INVALID_OPERATION, "glUseProgram stub records INVALID_OPERATION");
    glUseProgram(0);
    expect(glGetError() == GL_INVALID_OPERATION, "stub records again (reported once only)");

    /* Selection and feedback write the program's buffers at glRenderMode. */
    GLuint hits[16] = {0};
    glSelectBuffer(16, hits);
    void *sel_ptr = NULL;
    glGetPointerv(GL_SELECTION_BUFFER_POINTER, &sel_ptr);
    expect(sel_ptr == (void *)hits, "SELECTION_BUFFER_POINTER is the program's buffer");
    glRenderMode(GL_SELECT);
    glInitNames();
    glPushName(42);
    glBegin(GL_TRIANGLES);
    glVertex3f(0.0f, 0.0f, 0.5f);
    glVertex3f(0.5f, 0.0f, 0.5f);
    glVertex3f(0.0f, 0.5f, 0.5f);
    glEnd();
    expect(glRenderMode(GL_RENDER) == 1, "one hit record");
    expect(hits[0] == 1 && hits[3] == 42 && hits[1] == hits[2], "the hit record is in the program's buffer");
    GLfloat fb[8] = {0};
    glFeedbackBuffer(8, GL_2D, fb);
    glRenderMode(GL_FEEDBACK);
    glPassThrough(7.0f);
    expect(glRenderMode(GL_RENDER) == 2, "two feedback values");
    expect(fb[0] == (GLfloat)GL_PASS_THROUGH_TOKEN && fb[1] == 7.0f, "PASS_THROUGH_TOKEN in the program's buffer");
    expect(glGetError() == GL_NO_ERROR, "selection and feedback raise no error");

    glLightfv(GL_LIGHT0, GL_DIFFUSE, NULL);
    expect(glGetError() == GL_INVALID_VALUE, "glLightfv(NULL) records INVALID_VALUE");
    glLoadMatrixf(NULL);
    expect(glGetError() == GL_INVALID_VALUE, "glLoadMatrixf(NULL) records INVALID_VALUE");
    glEnableClientState(GL_VERTEX_ARRAY);
    glVertexPointer(3, GL_FLOAT, 0, NULL);
    glDrawArrays(GL_TRIANGLES, 0, 3);
    expect(glGetError() == GL_INVALID_OPERATION, "draw from a NULL client array records INVALID_OPERATION");
    glDisableClientState(GL_VERTEX_ARRAY);
    glVertexPointer(5, GL_FLOAT, 0, NULL);
    expect(glGetError() == GL_INVALID_VALUE, "glVertexPointer size 5 is INVALID_VALUE");

    expect((fnptr)eglGetProcAddress("glVertex3f") == (fnptr)glVertex3f, "eglGetProcAddress(glVertex3f)");
    expect((fnptr)eglGetProcAddress("glActiveTextureARB") != NULL, "eglGetProcAddress(glActiveTextureARB)");
    expect((fnptr)eglGetProcAddress("glBindFramebufferEXT") != NULL, "eglGetProcAddress(glBindFramebufferEXT)");
    expect((fnptr)eglGetProcAddress("glNoSuchFunction") == NULL, "unknown names are NULL");
    expect(glXGetProcAddressARB((const GLubyte *)"glClear") == (fnptr)glClear, "glXGetProcAddressARB(glClear)");

    expect(eglGetError() == EGL_SUCCESS, "eglGetError after success");
    expect(eglBindAPI(EGL_OPENGL_ES_API) == EGL_FALSE && eglGetError() == EGL_BAD_PARAMETER, "ES is refused");
    expect(glGetError() == GL_NO_ERROR, "no error left");
    egl_teardown();
    if (failures) return 1;
    printf("ok\n");
    return 0;
}
