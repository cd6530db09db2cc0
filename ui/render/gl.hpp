#pragma once
// OpenGL 3.3 core entry points, called directly: libOpenGL (GLVND) exports them and dispatches to the
// current context, whether GLX (GLFW window) or EGL made it current.
#ifndef GL_GLEXT_PROTOTYPES
#define GL_GLEXT_PROTOTYPES 1
#endif
#include <GL/glcorearb.h>
