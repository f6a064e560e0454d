/*
 * Calls ffvk does not implement (logic op, colour index), for the coverage report
 * and --strict: glLogicOp twice, glIndexi once, then a frame.
 */
#include "common.h"

int main(void)
{
    setup(32, 32);
    glLogicOp(GL_XOR);
    glLogicOp(GL_COPY);
    glIndexi(3);
    glClearColor(0, 0.5f, 0, 1);
    glClear(GL_COLOR_BUFFER_BIT);
    check("unsupported");
    end_frame();
    return 0;
}
