#pragma once
// The one place that says which OpenGL the renderer talks to.
//
// Desktop and headless: OpenGL 3.3 core through our own loader (a tiny
// gl3w/glad): every GL entry point the renderer and the vendored ImGui back
// end use is a function pointer filled by load_gl() from the context
// creator's GetProcAddress (GLFW, OSMesa, EGL). Nothing links libGL or
// libOSMesa symbols directly, so one renderer works under any context and
// link order does not matter. Generated once by a script listing the names;
// edit the list by hand. Never include <GL/gl.h> (or headers that do) in the
// same translation unit.
//
// Browser (Emscripten): WebGL2 = OpenGL ES 3.0. Emscripten links the entry
// points directly, so there are no pointers and load_gl() only records that
// GL is there. Every call the renderer makes is in the ES 3.0 subset (no
// glPolygonMode, glDrawBuffer, quads or base-vertex draws there; the ImGui
// back end is compiled with IMGUI_IMPL_OPENGL_ES3, which avoids them too).
#if defined(__EMSCRIPTEN__)
#define FEMXDEM_GLES 1
#include <GLES3/gl3.h>
#else
#include <GL/glcorearb.h>
#endif

namespace femxdem::render {
using GlProcLoader = void* (*)(const char* name);
// Loads every entry point; returns false and names the first missing one.
bool load_gl(GlProcLoader get_proc, const char** missing = nullptr);
bool gl_loaded();

// The first lines of every shader, the renderer's and ImGui's back end's:
// the shader bodies are written once in the common subset of GLSL 3.30 core
// and GLSL ES 3.00; only this header differs. ES fragment shaders have no
// default float precision, hence the precision lines.
#if defined(FEMXDEM_GLES)
inline constexpr const char* kGlslVersion = "#version 300 es";
inline constexpr const char* kGlslDefaults =
    "precision highp float;\nprecision highp int;\nprecision highp sampler2D;\n";
#else
inline constexpr const char* kGlslVersion = "#version 330 core";
inline constexpr const char* kGlslDefaults = "";
#endif
}  // namespace femxdem::render

#if !defined(FEMXDEM_GLES)
extern "C" {
extern PFNGLACTIVETEXTUREPROC femxdem_glActiveTexture;
extern PFNGLATTACHSHADERPROC femxdem_glAttachShader;
extern PFNGLBINDBUFFERPROC femxdem_glBindBuffer;
extern PFNGLBINDFRAMEBUFFERPROC femxdem_glBindFramebuffer;
extern PFNGLBINDRENDERBUFFERPROC femxdem_glBindRenderbuffer;
extern PFNGLBINDSAMPLERPROC femxdem_glBindSampler;
extern PFNGLBINDTEXTUREPROC femxdem_glBindTexture;
extern PFNGLBINDVERTEXARRAYPROC femxdem_glBindVertexArray;
extern PFNGLBLENDEQUATIONPROC femxdem_glBlendEquation;
extern PFNGLBLENDEQUATIONSEPARATEPROC femxdem_glBlendEquationSeparate;
extern PFNGLBLENDFUNCPROC femxdem_glBlendFunc;
extern PFNGLBLENDFUNCSEPARATEPROC femxdem_glBlendFuncSeparate;
extern PFNGLBLITFRAMEBUFFERPROC femxdem_glBlitFramebuffer;
extern PFNGLBUFFERDATAPROC femxdem_glBufferData;
extern PFNGLBUFFERSUBDATAPROC femxdem_glBufferSubData;
extern PFNGLCHECKFRAMEBUFFERSTATUSPROC femxdem_glCheckFramebufferStatus;
extern PFNGLCLEARPROC femxdem_glClear;
extern PFNGLCLEARCOLORPROC femxdem_glClearColor;
extern PFNGLCLEARSTENCILPROC femxdem_glClearStencil;
extern PFNGLCOLORMASKPROC femxdem_glColorMask;
extern PFNGLCOMPILESHADERPROC femxdem_glCompileShader;
extern PFNGLCREATEPROGRAMPROC femxdem_glCreateProgram;
extern PFNGLCREATESHADERPROC femxdem_glCreateShader;
extern PFNGLDELETEBUFFERSPROC femxdem_glDeleteBuffers;
extern PFNGLDELETEFRAMEBUFFERSPROC femxdem_glDeleteFramebuffers;
extern PFNGLDELETEPROGRAMPROC femxdem_glDeleteProgram;
extern PFNGLDELETERENDERBUFFERSPROC femxdem_glDeleteRenderbuffers;
extern PFNGLDELETESHADERPROC femxdem_glDeleteShader;
extern PFNGLDELETETEXTURESPROC femxdem_glDeleteTextures;
extern PFNGLDELETEVERTEXARRAYSPROC femxdem_glDeleteVertexArrays;
extern PFNGLDETACHSHADERPROC femxdem_glDetachShader;
extern PFNGLDISABLEPROC femxdem_glDisable;
extern PFNGLDISABLEVERTEXATTRIBARRAYPROC femxdem_glDisableVertexAttribArray;
extern PFNGLDRAWARRAYSPROC femxdem_glDrawArrays;
extern PFNGLDRAWARRAYSINSTANCEDPROC femxdem_glDrawArraysInstanced;
extern PFNGLDRAWBUFFERPROC femxdem_glDrawBuffer;
extern PFNGLDRAWELEMENTSPROC femxdem_glDrawElements;
extern PFNGLDRAWELEMENTSBASEVERTEXPROC femxdem_glDrawElementsBaseVertex;
extern PFNGLENABLEPROC femxdem_glEnable;
extern PFNGLENABLEVERTEXATTRIBARRAYPROC femxdem_glEnableVertexAttribArray;
extern PFNGLFINISHPROC femxdem_glFinish;
extern PFNGLFLUSHPROC femxdem_glFlush;
extern PFNGLFRAMEBUFFERRENDERBUFFERPROC femxdem_glFramebufferRenderbuffer;
extern PFNGLFRAMEBUFFERTEXTURE2DPROC femxdem_glFramebufferTexture2D;
extern PFNGLGENBUFFERSPROC femxdem_glGenBuffers;
extern PFNGLGENFRAMEBUFFERSPROC femxdem_glGenFramebuffers;
extern PFNGLGENRENDERBUFFERSPROC femxdem_glGenRenderbuffers;
extern PFNGLGENTEXTURESPROC femxdem_glGenTextures;
extern PFNGLGENVERTEXARRAYSPROC femxdem_glGenVertexArrays;
extern PFNGLGETATTRIBLOCATIONPROC femxdem_glGetAttribLocation;
extern PFNGLGETERRORPROC femxdem_glGetError;
extern PFNGLGETINTEGERVPROC femxdem_glGetIntegerv;
extern PFNGLGETPROGRAMINFOLOGPROC femxdem_glGetProgramInfoLog;
extern PFNGLGETPROGRAMIVPROC femxdem_glGetProgramiv;
extern PFNGLGETSHADERINFOLOGPROC femxdem_glGetShaderInfoLog;
extern PFNGLGETSHADERIVPROC femxdem_glGetShaderiv;
extern PFNGLGETSTRINGPROC femxdem_glGetString;
extern PFNGLGETSTRINGIPROC femxdem_glGetStringi;
extern PFNGLGETUNIFORMLOCATIONPROC femxdem_glGetUniformLocation;
extern PFNGLISENABLEDPROC femxdem_glIsEnabled;
extern PFNGLLINKPROGRAMPROC femxdem_glLinkProgram;
extern PFNGLPIXELSTOREIPROC femxdem_glPixelStorei;
extern PFNGLPOLYGONMODEPROC femxdem_glPolygonMode;
extern PFNGLREADBUFFERPROC femxdem_glReadBuffer;
extern PFNGLREADPIXELSPROC femxdem_glReadPixels;
extern PFNGLRENDERBUFFERSTORAGEPROC femxdem_glRenderbufferStorage;
extern PFNGLRENDERBUFFERSTORAGEMULTISAMPLEPROC femxdem_glRenderbufferStorageMultisample;
extern PFNGLSCISSORPROC femxdem_glScissor;
extern PFNGLSHADERSOURCEPROC femxdem_glShaderSource;
extern PFNGLSTENCILFUNCPROC femxdem_glStencilFunc;
extern PFNGLSTENCILMASKPROC femxdem_glStencilMask;
extern PFNGLSTENCILOPPROC femxdem_glStencilOp;
extern PFNGLTEXIMAGE2DPROC femxdem_glTexImage2D;
extern PFNGLTEXPARAMETERIPROC femxdem_glTexParameteri;
extern PFNGLUNIFORM1FPROC femxdem_glUniform1f;
extern PFNGLUNIFORM1IPROC femxdem_glUniform1i;
extern PFNGLUNIFORM2FPROC femxdem_glUniform2f;
extern PFNGLUNIFORM4FPROC femxdem_glUniform4f;
extern PFNGLUNIFORMMATRIX4FVPROC femxdem_glUniformMatrix4fv;
extern PFNGLUSEPROGRAMPROC femxdem_glUseProgram;
extern PFNGLVERTEXATTRIBDIVISORPROC femxdem_glVertexAttribDivisor;
extern PFNGLVERTEXATTRIBPOINTERPROC femxdem_glVertexAttribPointer;
extern PFNGLVIEWPORTPROC femxdem_glViewport;
}

#define glActiveTexture femxdem_glActiveTexture
#define glAttachShader femxdem_glAttachShader
#define glBindBuffer femxdem_glBindBuffer
#define glBindFramebuffer femxdem_glBindFramebuffer
#define glBindRenderbuffer femxdem_glBindRenderbuffer
#define glBindSampler femxdem_glBindSampler
#define glBindTexture femxdem_glBindTexture
#define glBindVertexArray femxdem_glBindVertexArray
#define glBlendEquation femxdem_glBlendEquation
#define glBlendEquationSeparate femxdem_glBlendEquationSeparate
#define glBlendFunc femxdem_glBlendFunc
#define glBlendFuncSeparate femxdem_glBlendFuncSeparate
#define glBlitFramebuffer femxdem_glBlitFramebuffer
#define glBufferData femxdem_glBufferData
#define glBufferSubData femxdem_glBufferSubData
#define glCheckFramebufferStatus femxdem_glCheckFramebufferStatus
#define glClear femxdem_glClear
#define glClearColor femxdem_glClearColor
#define glClearStencil femxdem_glClearStencil
#define glColorMask femxdem_glColorMask
#define glCompileShader femxdem_glCompileShader
#define glCreateProgram femxdem_glCreateProgram
#define glCreateShader femxdem_glCreateShader
#define glDeleteBuffers femxdem_glDeleteBuffers
#define glDeleteFramebuffers femxdem_glDeleteFramebuffers
#define glDeleteProgram femxdem_glDeleteProgram
#define glDeleteRenderbuffers femxdem_glDeleteRenderbuffers
#define glDeleteShader femxdem_glDeleteShader
#define glDeleteTextures femxdem_glDeleteTextures
#define glDeleteVertexArrays femxdem_glDeleteVertexArrays
#define glDetachShader femxdem_glDetachShader
#define glDisable femxdem_glDisable
#define glDisableVertexAttribArray femxdem_glDisableVertexAttribArray
#define glDrawArrays femxdem_glDrawArrays
#define glDrawArraysInstanced femxdem_glDrawArraysInstanced
#define glDrawBuffer femxdem_glDrawBuffer
#define glDrawElements femxdem_glDrawElements
#define glDrawElementsBaseVertex femxdem_glDrawElementsBaseVertex
#define glEnable femxdem_glEnable
#define glEnableVertexAttribArray femxdem_glEnableVertexAttribArray
#define glFinish femxdem_glFinish
#define glFlush femxdem_glFlush
#define glFramebufferRenderbuffer femxdem_glFramebufferRenderbuffer
#define glFramebufferTexture2D femxdem_glFramebufferTexture2D
#define glGenBuffers femxdem_glGenBuffers
#define glGenFramebuffers femxdem_glGenFramebuffers
#define glGenRenderbuffers femxdem_glGenRenderbuffers
#define glGenTextures femxdem_glGenTextures
#define glGenVertexArrays femxdem_glGenVertexArrays
#define glGetAttribLocation femxdem_glGetAttribLocation
#define glGetError femxdem_glGetError
#define glGetIntegerv femxdem_glGetIntegerv
#define glGetProgramInfoLog femxdem_glGetProgramInfoLog
#define glGetProgramiv femxdem_glGetProgramiv
#define glGetShaderInfoLog femxdem_glGetShaderInfoLog
#define glGetShaderiv femxdem_glGetShaderiv
#define glGetString femxdem_glGetString
#define glGetStringi femxdem_glGetStringi
#define glGetUniformLocation femxdem_glGetUniformLocation
#define glIsEnabled femxdem_glIsEnabled
#define glLinkProgram femxdem_glLinkProgram
#define glPixelStorei femxdem_glPixelStorei
#define glPolygonMode femxdem_glPolygonMode
#define glReadBuffer femxdem_glReadBuffer
#define glReadPixels femxdem_glReadPixels
#define glRenderbufferStorage femxdem_glRenderbufferStorage
#define glRenderbufferStorageMultisample femxdem_glRenderbufferStorageMultisample
#define glScissor femxdem_glScissor
#define glShaderSource femxdem_glShaderSource
#define glStencilFunc femxdem_glStencilFunc
#define glStencilMask femxdem_glStencilMask
#define glStencilOp femxdem_glStencilOp
#define glTexImage2D femxdem_glTexImage2D
#define glTexParameteri femxdem_glTexParameteri
#define glUniform1f femxdem_glUniform1f
#define glUniform1i femxdem_glUniform1i
#define glUniform2f femxdem_glUniform2f
#define glUniform4f femxdem_glUniform4f
#define glUniformMatrix4fv femxdem_glUniformMatrix4fv
#define glUseProgram femxdem_glUseProgram
#define glVertexAttribDivisor femxdem_glVertexAttribDivisor
#define glVertexAttribPointer femxdem_glVertexAttribPointer
#define glViewport femxdem_glViewport
#endif  // !FEMXDEM_GLES
