#pragma once
// The OpenGL API as libOSMesa exports it. Private to render/*.cc: no public
// header of the library includes GL, so nothing outside render/ sees it.
// libOSMesa exports every core-profile entry point itself, so prototypes are
// used directly (no loader, no libGL).

#ifndef GL_GLEXT_PROTOTYPES
#define GL_GLEXT_PROTOTYPES 1
#endif
#include <GL/osmesa.h>
#include <GL/glext.h>
