/*
 * Calls ffvk does not implement (GLSL objects: programmable stages stay out of scope), for
 * the coverage report and --strict: glUseProgram twice, glCreateShader once, then a frame.
 */
#include "common.h"

int main(void)
{
    setup(32, 32);
    glUseProgram(0);
    glUseProgram(0);
    glCreateShader(GL_VERTEX_SHADER);
    glClearColor(0, 0.5f, 0, 1);
    glClear(GL_COLOR_BUFFER_BIT);
    check("unsupported");
    end_frame();
    return 0;
}
