#pragma once
// Creation of the raw offscreen contexts, kept in their own translation units
// because <GL/osmesa.h> and <EGL/egl.h> pull <GL/gl.h>, which must not meet
// our loader header.
#include <string>

namespace femxdem::offscreen::detail {
using ProcLoader = void* (*)(const char*);
// Each makes a GL 3.3 core context current on the calling thread and returns
// its GetProcAddress, or nullptr with the reason in `why`.
ProcLoader create_osmesa_context(std::string& why);
ProcLoader create_egl_context(std::string& why);
}  // namespace femxdem::offscreen::detail
