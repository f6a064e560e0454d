/*
 * Calls ffvk does not implement (feedback pass-through, colour index), for the coverage
 * report and --strict: glPassThrough twice, glIndexi once, then a frame.
 */
#include "common.h"

int main(void)
{
    setup(32, 32);
    glPassThrough(1.0f);
    glPassThrough(2.0f);
    glIndexi(3);
    glClearColor(0, 0.5f, 0, 1);
    glClear(GL_COLOR_BUFFER_BIT);
    check("unsupported");
    end_frame();
    return 0;
}
