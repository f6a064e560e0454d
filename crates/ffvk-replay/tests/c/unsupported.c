/*
 * Calls ffvk does not implement (feedback pass-through, line stipple), for the coverage
 * report and --strict: glPassThrough twice, glLineStipple once, then a frame.
 */
#include "common.h"

int main(void)
{
    setup(32, 32);
    glPassThrough(1.0f);
    glPassThrough(2.0f);
    glLineStipple(1, 0x0f0f);
    glClearColor(0, 0.5f, 0, 1);
    glClear(GL_COLOR_BUFFER_BIT);
    check("unsupported");
    end_frame();
    return 0;
}
