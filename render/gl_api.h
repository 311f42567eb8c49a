// OpenGL declarations for the renderer's own .cc files (never include this from a public header).
// libOSMesa exports the whole GL API, so the renderer calls GL 3.3 functions directly instead of
// loading pointers; GL_GLEXT_PROTOTYPES makes glext.h declare them.
#pragma once

#ifndef GL_GLEXT_PROTOTYPES
#define GL_GLEXT_PROTOTYPES 1
#endif
#include <GL/gl.h>
#include <GL/glext.h>

#include <string>

namespace graspsim::render::gl {

// Throws std::runtime_error naming `where` if GL recorded an error (clears all pending errors).
void checkError(const char* where);

// A linked vertex + fragment program; throws std::runtime_error with the compiler's log.
GLuint buildProgram(const char* vertex_source, const char* fragment_source, const char* name);

}  // namespace graspsim::render::gl
