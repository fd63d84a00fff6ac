#pragma once
// The one place the renderer includes OpenGL. Functions are called directly
// (GL_GLEXT_PROTOTYPES, set by the ukms-render target): the executable's GL
// provider (libOSMesa or GLVND's libOpenGL) resolves them at link time.

#ifndef GL_GLEXT_PROTOTYPES
#define GL_GLEXT_PROTOTYPES 1
#endif
#include <GL/gl.h>
#include <GL/glext.h>
