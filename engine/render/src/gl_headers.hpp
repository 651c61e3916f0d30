#pragma once
// The only way ccsim includes GL: core-profile prototypes, resolved at link time by libOSMesa.
// Never mix with <GL/gl.h> (osmesa.h pulls it in, so osmesa_context.cpp includes neither this nor GL calls).
#ifndef GL_GLEXT_PROTOTYPES
#define GL_GLEXT_PROTOTYPES 1
#endif
#include <GL/glcorearb.h>
