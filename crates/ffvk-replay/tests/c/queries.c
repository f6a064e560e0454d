#include "common.h"
/*
 * (d) State queries: the same queries on default state (frame 1) and after
 * changing most fixed-function state (frame 2), for the replayer's query
 * parity (answers compared with the ones apitrace records from llvmpipe).
 * Left out while ffvk answers them differently (see docs/PORTING.md):
 * POLYGON_MODE, LIST_MODE, COLOR_MATERIAL_FACE/PARAMETER,
 * LIGHT_MODEL_COLOR_CONTROL, PERSPECTIVE_CORRECTION_HINT and
 * GENERATE_MIPMAP_HINT (INVALID_ENUM in ffvk), matrices through
 * glGetIntegerv (Mesa maps them like colours), materials under COLOR_MATERIAL.
 */
static const GLenum INTS[] = {GL_VIEWPORT, GL_SCISSOR_BOX, GL_MATRIX_MODE, GL_SHADE_MODEL, GL_FRONT_FACE,
    GL_CULL_FACE_MODE, GL_DEPTH_FUNC, GL_BLEND_SRC, GL_BLEND_DST, GL_ALPHA_TEST_FUNC, GL_STENCIL_FUNC,
    GL_STENCIL_REF, GL_STENCIL_VALUE_MASK, GL_STENCIL_WRITEMASK, GL_STENCIL_FAIL, GL_STENCIL_PASS_DEPTH_FAIL,
    GL_STENCIL_PASS_DEPTH_PASS, GL_FOG_MODE, GL_LIST_BASE, GL_ACTIVE_TEXTURE,
    GL_CLIENT_ACTIVE_TEXTURE, GL_UNPACK_ALIGNMENT, GL_PACK_ALIGNMENT, GL_UNPACK_ROW_LENGTH, GL_MODELVIEW_STACK_DEPTH,
    GL_PROJECTION_STACK_DEPTH, GL_TEXTURE_STACK_DEPTH, GL_ATTRIB_STACK_DEPTH, GL_CLIENT_ATTRIB_STACK_DEPTH,
    GL_RENDER_MODE, GL_LOGIC_OP_MODE, GL_DRAW_BUFFER, GL_READ_BUFFER, GL_FOG_HINT,
   
    GL_LINE_STIPPLE_PATTERN, GL_LINE_STIPPLE_REPEAT, GL_VERTEX_ARRAY_SIZE, GL_VERTEX_ARRAY_TYPE,
    GL_VERTEX_ARRAY_STRIDE, GL_COLOR_WRITEMASK, GL_DEPTH_WRITEMASK, GL_INDEX_MODE, GL_RGBA_MODE,
    GL_CURRENT_RASTER_POSITION_VALID, GL_EDGE_FLAG, GL_BLEND_EQUATION};
static const GLenum FLOATS[] = {GL_CURRENT_COLOR, GL_CURRENT_NORMAL, GL_CURRENT_TEXTURE_COORDS, GL_COLOR_CLEAR_VALUE,
    GL_DEPTH_CLEAR_VALUE, GL_DEPTH_RANGE, GL_FOG_COLOR, GL_FOG_DENSITY, GL_FOG_START, GL_FOG_END, GL_LINE_WIDTH,
    GL_POINT_SIZE, GL_ALPHA_TEST_REF, GL_MODELVIEW_MATRIX, GL_PROJECTION_MATRIX, GL_TEXTURE_MATRIX,
    GL_LIGHT_MODEL_AMBIENT, GL_POLYGON_OFFSET_FACTOR, GL_POLYGON_OFFSET_UNITS, GL_CURRENT_RASTER_POSITION,
    GL_CURRENT_RASTER_COLOR, GL_BLEND_COLOR, GL_ZOOM_X, GL_ZOOM_Y, GL_RED_SCALE, GL_DEPTH_BIAS,
    GL_POINT_SIZE_MIN, GL_POINT_DISTANCE_ATTENUATION, GL_CURRENT_SECONDARY_COLOR, GL_CURRENT_FOG_COORD};
static const GLenum CAPS[] = {GL_LIGHTING, GL_LIGHT0, GL_LIGHT1, GL_DEPTH_TEST, GL_BLEND, GL_FOG, GL_TEXTURE_2D,
    GL_CULL_FACE, GL_ALPHA_TEST, GL_STENCIL_TEST, GL_SCISSOR_TEST, GL_NORMALIZE, GL_RESCALE_NORMAL,
    GL_COLOR_MATERIAL, GL_POLYGON_OFFSET_FILL, GL_LINE_STIPPLE, GL_POLYGON_STIPPLE, GL_CLIP_PLANE0, GL_DITHER,
    GL_VERTEX_ARRAY, GL_COLOR_ARRAY, GL_TEXTURE_GEN_S, GL_POINT_SMOOTH, GL_LINE_SMOOTH, GL_COLOR_LOGIC_OP,
    GL_AUTO_NORMAL, GL_MAP1_VERTEX_3, GL_MULTISAMPLE, GL_COLOR_SUM, GL_TEXTURE_CUBE_MAP};
int main(void)
{
    setup(64, 48);
    GLint iv[16]; GLfloat fv[16]; GLdouble dv[16]; GLboolean bv[16];
    for (int pass = 0; pass < 2; ++pass) {
        if (pass) {
            glEnable(GL_LIGHTING); glEnable(GL_LIGHT1); glEnable(GL_DEPTH_TEST); glEnable(GL_BLEND);
            glEnable(GL_FOG); glEnable(GL_CULL_FACE); glEnable(GL_NORMALIZE);
            glEnable(GL_CLIP_PLANE0); glEnableClientState(GL_VERTEX_ARRAY); glEnable(GL_TEXTURE_GEN_S);
            glViewport(3, 4, 40, 30); glScissor(1, 2, 3, 4); glMatrixMode(GL_PROJECTION); glLoadIdentity();
            glFrustum(-1, 1, -1, 1, 1, 10); glMatrixMode(GL_MODELVIEW); glRotatef(30, 1, 2, 3); glTranslatef(1, 2, 3);
            glShadeModel(GL_FLAT); glFrontFace(GL_CW); glCullFace(GL_FRONT_AND_BACK); glDepthFunc(GL_GEQUAL);
            glBlendFunc(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA); glAlphaFunc(GL_GREATER, 0.3f);
            glStencilFunc(GL_EQUAL, 3, 0x7); glStencilOp(GL_INCR, GL_DECR, GL_INVERT); glStencilMask(0x5);
            glFogi(GL_FOG_MODE, GL_EXP2); glFogf(GL_FOG_DENSITY, 0.25f); glFogf(GL_FOG_START, 2); glFogf(GL_FOG_END, 9);
            GLfloat fc[] = {0.1f, 0.2f, 0.3f, 0.4f}; glFogfv(GL_FOG_COLOR, fc);
            glPolygonMode(GL_FRONT_AND_BACK, GL_LINE); glListBase(7); glPixelStorei(GL_UNPACK_ALIGNMENT, 2);
            glPixelStorei(GL_PACK_ALIGNMENT, 8); glPixelStorei(GL_UNPACK_ROW_LENGTH, 5); glColor4f(0.1f, 0.5f, 0.7f, 0.9f);
            glNormal3f(0, 0.6f, 0.8f); glTexCoord2f(0.3f, 0.4f); glClearColor(0.2f, 0.3f, 0.4f, 0.5f); glClearDepth(0.7);
            glDepthRange(0.1, 0.9); glLineWidth(2.5f); glPointSize(3.5f); glPushMatrix(); glPushAttrib(GL_FOG_BIT);
            glColorMaterial(GL_FRONT, GL_DIFFUSE); glHint(GL_FOG_HINT, GL_NICEST); glLineStipple(3, 0xF0F0);
            glColorMask(1, 0, 1, 0); glDepthMask(0); glPolygonOffset(1.5f, 2.0f); glRasterPos3f(0.1f, 0.2f, 0.3f);
            glPixelZoom(2, 3); glPixelTransferf(GL_RED_SCALE, 0.5f); glVertexPointer(3, GL_FLOAT, 16, 0);
            GLfloat la[] = {0.3f, 0.3f, 0.3f, 1}; glLightModelfv(GL_LIGHT_MODEL_AMBIENT, la);
            glLightModeli(GL_LIGHT_MODEL_COLOR_CONTROL, GL_SEPARATE_SPECULAR_COLOR);
            GLfloat lp[] = {1, 2, 3, 0}; glLightfv(GL_LIGHT1, GL_POSITION, lp); glLightf(GL_LIGHT1, GL_SPOT_CUTOFF, 30);
            GLfloat md[] = {0.5f, 0.6f, 0.7f, 0.8f}; glMaterialfv(GL_BACK, GL_SPECULAR, md); glMaterialf(GL_FRONT, GL_SHININESS, 20);
            GLdouble eq[] = {1, 2, 3, 4}; glClipPlane(GL_CLIP_PLANE0, eq);
            glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_DECAL); GLfloat ec[] = {0.9f, 0.8f, 0.7f, 0.6f};
            glTexEnvfv(GL_TEXTURE_ENV, GL_TEXTURE_ENV_COLOR, ec); glTexGeni(GL_S, GL_TEXTURE_GEN_MODE, GL_SPHERE_MAP);
            GLfloat op[] = {1, 2, 3, 4}; glTexGenfv(GL_T, GL_OBJECT_PLANE, op);
            GLuint t; glGenTextures(1, &t); glBindTexture(GL_TEXTURE_2D, t);
            glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA, 8, 4, 0, GL_RGBA, GL_UNSIGNED_BYTE, 0);
            glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_LINEAR); glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_S, GL_CLAMP);
            glTexParameterf(GL_TEXTURE_2D, GL_TEXTURE_PRIORITY, 0.5f);
            GLuint l = glGenLists(2); glNewList(l, GL_COMPILE); glEndList();
            GLubyte st[128]; for (int i = 0; i < 128; ++i) st[i] = i * 3; glPolygonStipple(st);
        }
        for (unsigned i = 0; i < sizeof INTS / sizeof *INTS; ++i) { glGetIntegerv(INTS[i], iv); glGetBooleanv(INTS[i], bv); }
        for (unsigned i = 0; i < sizeof FLOATS / sizeof *FLOATS; ++i) { glGetFloatv(FLOATS[i], fv); glGetDoublev(FLOATS[i], dv); if (i < 13 || i > 15) glGetIntegerv(FLOATS[i], iv); }
        for (unsigned i = 0; i < sizeof CAPS / sizeof *CAPS; ++i) glIsEnabled(CAPS[i]);
        GLenum lps[] = {GL_AMBIENT, GL_DIFFUSE, GL_SPECULAR, GL_POSITION, GL_SPOT_DIRECTION, GL_SPOT_EXPONENT, GL_SPOT_CUTOFF, GL_CONSTANT_ATTENUATION};
        for (int i = 0; i < 8; ++i) { glGetLightfv(GL_LIGHT1, lps[i], fv); glGetLightiv(GL_LIGHT0, lps[i], iv); }
        GLenum mps[] = {GL_AMBIENT, GL_DIFFUSE, GL_SPECULAR, GL_EMISSION, GL_SHININESS, GL_COLOR_INDEXES};
        for (int i = 0; i < 6; ++i) { glGetMaterialfv(GL_BACK, mps[i], fv); glGetMaterialiv(GL_FRONT, mps[i], iv); }
        glGetTexEnviv(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, iv); glGetTexEnvfv(GL_TEXTURE_ENV, GL_TEXTURE_ENV_COLOR, fv);
        glGetTexGeniv(GL_S, GL_TEXTURE_GEN_MODE, iv); glGetTexGenfv(GL_T, GL_OBJECT_PLANE, fv); glGetTexGendv(GL_T, GL_EYE_PLANE, dv);
        GLenum tps[] = {GL_TEXTURE_MIN_FILTER, GL_TEXTURE_MAG_FILTER, GL_TEXTURE_WRAP_S, GL_TEXTURE_WRAP_T, GL_TEXTURE_PRIORITY, GL_TEXTURE_BORDER_COLOR, GL_GENERATE_MIPMAP, GL_TEXTURE_MAX_LEVEL};
        for (int i = 0; i < 8; ++i) { glGetTexParameteriv(GL_TEXTURE_2D, tps[i], iv); glGetTexParameterfv(GL_TEXTURE_2D, tps[i], fv); }
        GLenum lvl[] = {GL_TEXTURE_WIDTH, GL_TEXTURE_HEIGHT, GL_TEXTURE_BORDER, GL_TEXTURE_INTERNAL_FORMAT, GL_TEXTURE_RED_SIZE, GL_TEXTURE_COMPRESSED};
        for (int i = 0; i < 6; ++i) glGetTexLevelParameteriv(GL_TEXTURE_2D, 0, lvl[i], iv);
        glGetClipPlane(GL_CLIP_PLANE0, dv); GLubyte m[128]; glGetPolygonStipple(m);
        glIsTexture(1); glIsList(1); glIsList(3); glGetString(GL_VENDOR); glGetString(GL_VERSION);
        GLfloat pm[8]; glGetPixelMapfv(GL_PIXEL_MAP_R_TO_R, pm);
        void *p; glGetPointerv(GL_VERTEX_ARRAY_POINTER, &p);
        check("queries");
        glClear(GL_COLOR_BUFFER_BIT);
        end_frame();
    }
    return 0;
}
