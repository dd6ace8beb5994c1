#pragma once

// Core-profile OpenGL 3.3 entry points, resolved through GLVND's libOpenGL so that the same code
// runs in a GLFW (GLX) window and in a headless EGL context.
#ifndef GL_GLEXT_PROTOTYPES
#define GL_GLEXT_PROTOTYPES
#endif
#include <GL/glcorearb.h>
