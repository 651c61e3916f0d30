#pragma once
// "Custom loader" for imgui_impl_opengl3.cpp (IMGUI_IMPL_OPENGL_LOADER_CUSTOM): the GL core prototypes,
// resolved at link time by libOSMesa. Force-included into that third-party file only.
#include "gl_headers.hpp"
