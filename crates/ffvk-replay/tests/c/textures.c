/*
 * (b) Textures: a mip-mapped receding plane under several MIN filters
 * (frame 1), every env mode on several base formats (frame 2), and every
 * wrap mode with both filters (frame 3).  Each frame is a grid of tiles set
 * with glViewport.
 */
#include "common.h"

#define W 128
#define H 128

static void checker(unsigned char *v, int size, int cell, const unsigned char a[4], const unsigned char b[4])
{
    for (int y = 0; y < size; ++y)
        for (int x = 0; x < size; ++x)
            memcpy(v + (y * size + x) * 4, ((x / cell + y / cell) % 2 == 0) ? a : b, 4);
}

static const unsigned char LEVEL[7][4] = {{255, 0, 0, 255},   {0, 255, 0, 255},   {0, 0, 255, 255},
                                          {255, 255, 0, 255}, {0, 255, 255, 255}, {255, 0, 255, 255},
                                          {255, 255, 255, 255}};
static const unsigned char GREY[4] = {40, 40, 40, 255};

static void tile(int i, int cols, int size)
{
    glViewport((i % cols) * size, (i / cols) * size, size, size);
}

static void mip_frame(void)
{
    static unsigned char data[64 * 64 * 4];
    GLuint t;
    glGenTextures(1, &t);
    glBindTexture(GL_TEXTURE_2D, t);
    for (int level = 0; level < 7; ++level) {
        int size = 64 >> level;
        checker(data, size, size / 4 ? size / 4 : 1, LEVEL[level], GREY);
        glTexImage2D(GL_TEXTURE_2D, level, GL_RGBA, size, size, 0, GL_RGBA, GL_UNSIGNED_BYTE, data);
    }
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_NEAREST);
    glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_REPLACE);
    glEnable(GL_TEXTURE_2D);
    static const GLenum filters[4] = {GL_NEAREST, GL_LINEAR_MIPMAP_NEAREST, GL_NEAREST_MIPMAP_LINEAR,
                                      GL_LINEAR_MIPMAP_LINEAR};
    glClearColor(0.2f, 0.1f, 0.3f, 1);
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    glFrustum(-0.0577, 0.0577, -0.0577, 0.0577, 0.1, 100.0);
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
    for (int i = 0; i < 4; ++i) {
        tile(i, 2, 64);
        glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, filters[i]);
        glBegin(GL_QUADS);
        glTexCoord2f(0, 0), glVertex3f(-4, -1, -1);
        glTexCoord2f(8, 0), glVertex3f(4, -1, -1);
        glTexCoord2f(8, 8), glVertex3f(4, -1, -40);
        glTexCoord2f(0, 8), glVertex3f(-4, -1, -40);
        glEnd();
    }
    glDisable(GL_TEXTURE_2D);
    glDeleteTextures(1, &t);
}

static void unit_quad(void)
{
    glBegin(GL_QUADS);
    glColor4f(1, 0.5f, 0, 1), glTexCoord2f(0, 0), glVertex2f(0, 0);
    glColor4f(0, 0.5f, 1, 0.6f), glTexCoord2f(1, 0), glVertex2f(1, 0);
    glColor4f(0.5f, 1, 0.5f, 0.3f), glTexCoord2f(1, 1), glVertex2f(1, 1);
    glColor4f(1, 1, 1, 0.9f), glTexCoord2f(0, 1), glVertex2f(0, 1);
    glEnd();
}

static void env_frame(void)
{
    static const unsigned char rgb[12] = {255, 0, 0, 0, 255, 0, 0, 0, 255, 255, 255, 255};
    static const unsigned char rgba[16] = {255, 0, 0, 255, 0, 255, 0, 128, 0, 0, 255, 64, 255, 255, 255, 0};
    static const unsigned char lum[4] = {50, 100, 150, 250};
    static const GLenum modes[5] = {GL_MODULATE, GL_REPLACE, GL_DECAL, GL_BLEND, GL_ADD};
    static const GLfloat env_color[4] = {0.2f, 0.9f, 0.4f, 0.7f};
    GLuint tex[3];
    glGenTextures(3, tex);
    glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
    const void *data[3] = {rgb, rgba, lum};
    const GLenum fmt[3] = {GL_RGB, GL_RGBA, GL_LUMINANCE};
    for (int f = 0; f < 3; ++f) {
        glBindTexture(GL_TEXTURE_2D, tex[f]);
        glTexImage2D(GL_TEXTURE_2D, 0, fmt[f], 2, 2, 0, fmt[f], GL_UNSIGNED_BYTE, data[f]);
        glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_NEAREST);
        glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_NEAREST);
    }
    glClearColor(0.3f, 0.3f, 0.3f, 0.5f);
    glClear(GL_COLOR_BUFFER_BIT);
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    glOrtho(0, 1, 0, 1, -1, 1);
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
    glTexEnvfv(GL_TEXTURE_ENV, GL_TEXTURE_ENV_COLOR, env_color);
    glEnable(GL_TEXTURE_2D);
    glEnable(GL_BLEND);
    glBlendFunc(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA);
    int i = 0;
    for (int m = 0; m < 5; ++m)
        for (int f = 0; f < 3; ++f) {
            if (modes[m] == GL_DECAL && fmt[f] == GL_LUMINANCE)
                continue; /* undefined in GL */
            tile(i++, 4, 32);
            glBindTexture(GL_TEXTURE_2D, tex[f]);
            glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, modes[m]);
            unit_quad();
        }
    glDisable(GL_BLEND);
    glDisable(GL_TEXTURE_2D);
    glDeleteTextures(3, tex);
}

static void wrap_frame(void)
{
    static const GLenum wraps[5] = {GL_REPEAT, GL_CLAMP, GL_CLAMP_TO_EDGE, GL_CLAMP_TO_BORDER, GL_MIRRORED_REPEAT};
    static const GLfloat border[4] = {1, 0, 1, 1};
    static const unsigned char a[4] = {255, 255, 0, 255}, b[4] = {0, 128, 255, 255};
    static unsigned char data[8 * 8 * 4];
    checker(data, 8, 2, a, b);
    GLuint t;
    glGenTextures(1, &t);
    glBindTexture(GL_TEXTURE_2D, t);
    glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA, 8, 8, 0, GL_RGBA, GL_UNSIGNED_BYTE, data);
    glTexParameterfv(GL_TEXTURE_2D, GL_TEXTURE_BORDER_COLOR, border);
    glClearColor(0.2f, 0.1f, 0.3f, 1);
    glClear(GL_COLOR_BUFFER_BIT);
    glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_REPLACE);
    glEnable(GL_TEXTURE_2D);
    int i = 0;
    for (int w = 0; w < 5; ++w)
        for (int f = 0; f < 2; ++f) {
            GLenum filter = f ? GL_LINEAR : GL_NEAREST;
            tile(i++, 4, 32);
            glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, filter);
            glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, filter);
            glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_S, wraps[w]);
            glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_T, wraps[w]);
            glBegin(GL_QUADS);
            glTexCoord2f(-1, -1), glVertex2f(0, 0);
            glTexCoord2f(2, -1), glVertex2f(1, 0);
            glTexCoord2f(2, 2), glVertex2f(1, 1);
            glTexCoord2f(-1, 2), glVertex2f(0, 1);
            glEnd();
        }
    glDisable(GL_TEXTURE_2D);
    glDeleteTextures(1, &t);
}

int main(void)
{
    setup(W, H);
    mip_frame();
    check("mip");
    end_frame();
    env_frame();
    check("env");
    end_frame();
    wrap_frame();
    /* A deliberate error, recorded as glGetError's return: INVALID_ENUM. */
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_REPEAT);
    check("deliberate");
    end_frame();
    return 0;
}
