#include "femxdem/render/gl.hpp"

#if !defined(FEMXDEM_GLES)
extern "C" {
PFNGLACTIVETEXTUREPROC femxdem_glActiveTexture = nullptr;
PFNGLATTACHSHADERPROC femxdem_glAttachShader = nullptr;
PFNGLBINDBUFFERPROC femxdem_glBindBuffer = nullptr;
PFNGLBINDFRAMEBUFFERPROC femxdem_glBindFramebuffer = nullptr;
PFNGLBINDRENDERBUFFERPROC femxdem_glBindRenderbuffer = nullptr;
PFNGLBINDSAMPLERPROC femxdem_glBindSampler = nullptr;
PFNGLBINDTEXTUREPROC femxdem_glBindTexture = nullptr;
PFNGLBINDVERTEXARRAYPROC femxdem_glBindVertexArray = nullptr;
PFNGLBLENDEQUATIONPROC femxdem_glBlendEquation = nullptr;
PFNGLBLENDEQUATIONSEPARATEPROC femxdem_glBlendEquationSeparate = nullptr;
PFNGLBLENDFUNCPROC femxdem_glBlendFunc = nullptr;
PFNGLBLENDFUNCSEPARATEPROC femxdem_glBlendFuncSeparate = nullptr;
PFNGLBLITFRAMEBUFFERPROC femxdem_glBlitFramebuffer = nullptr;
PFNGLBUFFERDATAPROC femxdem_glBufferData = nullptr;
PFNGLBUFFERSUBDATAPROC femxdem_glBufferSubData = nullptr;
PFNGLCHECKFRAMEBUFFERSTATUSPROC femxdem_glCheckFramebufferStatus = nullptr;
PFNGLCLEARPROC femxdem_glClear = nullptr;
PFNGLCLEARCOLORPROC femxdem_glClearColor = nullptr;
PFNGLCLEARSTENCILPROC femxdem_glClearStencil = nullptr;
PFNGLCOLORMASKPROC femxdem_glColorMask = nullptr;
PFNGLCOMPILESHADERPROC femxdem_glCompileShader = nullptr;
PFNGLCREATEPROGRAMPROC femxdem_glCreateProgram = nullptr;
PFNGLCREATESHADERPROC femxdem_glCreateShader = nullptr;
PFNGLDELETEBUFFERSPROC femxdem_glDeleteBuffers = nullptr;
PFNGLDELETEFRAMEBUFFERSPROC femxdem_glDeleteFramebuffers = nullptr;
PFNGLDELETEPROGRAMPROC femxdem_glDeleteProgram = nullptr;
PFNGLDELETERENDERBUFFERSPROC femxdem_glDeleteRenderbuffers = nullptr;
PFNGLDELETESHADERPROC femxdem_glDeleteShader = nullptr;
PFNGLDELETETEXTURESPROC femxdem_glDeleteTextures = nullptr;
PFNGLDELETEVERTEXARRAYSPROC femxdem_glDeleteVertexArrays = nullptr;
PFNGLDETACHSHADERPROC femxdem_glDetachShader = nullptr;
PFNGLDISABLEPROC femxdem_glDisable = nullptr;
PFNGLDISABLEVERTEXATTRIBARRAYPROC femxdem_glDisableVertexAttribArray = nullptr;
PFNGLDRAWARRAYSPROC femxdem_glDrawArrays = nullptr;
PFNGLDRAWARRAYSINSTANCEDPROC femxdem_glDrawArraysInstanced = nullptr;
PFNGLDRAWBUFFERPROC femxdem_glDrawBuffer = nullptr;
PFNGLDRAWELEMENTSPROC femxdem_glDrawElements = nullptr;
PFNGLDRAWELEMENTSBASEVERTEXPROC femxdem_glDrawElementsBaseVertex = nullptr;
PFNGLENABLEPROC femxdem_glEnable = nullptr;
PFNGLENABLEVERTEXATTRIBARRAYPROC femxdem_glEnableVertexAttribArray = nullptr;
PFNGLFINISHPROC femxdem_glFinish = nullptr;
PFNGLFLUSHPROC femxdem_glFlush = nullptr;
PFNGLFRAMEBUFFERRENDERBUFFERPROC femxdem_glFramebufferRenderbuffer = nullptr;
PFNGLFRAMEBUFFERTEXTURE2DPROC femxdem_glFramebufferTexture2D = nullptr;
PFNGLGENBUFFERSPROC femxdem_glGenBuffers = nullptr;
PFNGLGENFRAMEBUFFERSPROC femxdem_glGenFramebuffers = nullptr;
PFNGLGENRENDERBUFFERSPROC femxdem_glGenRenderbuffers = nullptr;
PFNGLGENTEXTURESPROC femxdem_glGenTextures = nullptr;
PFNGLGENVERTEXARRAYSPROC femxdem_glGenVertexArrays = nullptr;
PFNGLGETATTRIBLOCATIONPROC femxdem_glGetAttribLocation = nullptr;
PFNGLGETERRORPROC femxdem_glGetError = nullptr;
PFNGLGETINTEGERVPROC femxdem_glGetIntegerv = nullptr;
PFNGLGETPROGRAMINFOLOGPROC femxdem_glGetProgramInfoLog = nullptr;
PFNGLGETPROGRAMIVPROC femxdem_glGetProgramiv = nullptr;
PFNGLGETSHADERINFOLOGPROC femxdem_glGetShaderInfoLog = nullptr;
PFNGLGETSHADERIVPROC femxdem_glGetShaderiv = nullptr;
PFNGLGETSTRINGPROC femxdem_glGetString = nullptr;
PFNGLGETSTRINGIPROC femxdem_glGetStringi = nullptr;
PFNGLGETUNIFORMLOCATIONPROC femxdem_glGetUniformLocation = nullptr;
PFNGLISENABLEDPROC femxdem_glIsEnabled = nullptr;
PFNGLLINKPROGRAMPROC femxdem_glLinkProgram = nullptr;
PFNGLPIXELSTOREIPROC femxdem_glPixelStorei = nullptr;
PFNGLPOLYGONMODEPROC femxdem_glPolygonMode = nullptr;
PFNGLREADBUFFERPROC femxdem_glReadBuffer = nullptr;
PFNGLREADPIXELSPROC femxdem_glReadPixels = nullptr;
PFNGLRENDERBUFFERSTORAGEPROC femxdem_glRenderbufferStorage = nullptr;
PFNGLRENDERBUFFERSTORAGEMULTISAMPLEPROC femxdem_glRenderbufferStorageMultisample = nullptr;
PFNGLSCISSORPROC femxdem_glScissor = nullptr;
PFNGLSHADERSOURCEPROC femxdem_glShaderSource = nullptr;
PFNGLSTENCILFUNCPROC femxdem_glStencilFunc = nullptr;
PFNGLSTENCILMASKPROC femxdem_glStencilMask = nullptr;
PFNGLSTENCILOPPROC femxdem_glStencilOp = nullptr;
PFNGLTEXIMAGE2DPROC femxdem_glTexImage2D = nullptr;
PFNGLTEXPARAMETERIPROC femxdem_glTexParameteri = nullptr;
PFNGLUNIFORM1FPROC femxdem_glUniform1f = nullptr;
PFNGLUNIFORM1IPROC femxdem_glUniform1i = nullptr;
PFNGLUNIFORM2FPROC femxdem_glUniform2f = nullptr;
PFNGLUNIFORM4FPROC femxdem_glUniform4f = nullptr;
PFNGLUNIFORMMATRIX4FVPROC femxdem_glUniformMatrix4fv = nullptr;
PFNGLUSEPROGRAMPROC femxdem_glUseProgram = nullptr;
PFNGLVERTEXATTRIBDIVISORPROC femxdem_glVertexAttribDivisor = nullptr;
PFNGLVERTEXATTRIBPOINTERPROC femxdem_glVertexAttribPointer = nullptr;
PFNGLVIEWPORTPROC femxdem_glViewport = nullptr;
}

#endif  // !FEMXDEM_GLES

namespace femxdem::render {
namespace {
bool g_loaded = false;
}

#if defined(FEMXDEM_GLES)
// Entry points are linked in (gl.hpp): nothing to load.
bool load_gl(GlProcLoader, const char**) {
  g_loaded = true;
  return true;
}
#else
bool load_gl(GlProcLoader get_proc, const char** missing) {
  bool ok = true;
#define FEMXDEM_LOAD(name, type)                                    \
  femxdem_gl##name = reinterpret_cast<type>(get_proc("gl" #name)); \
  if (!femxdem_gl##name && ok) {                                   \
    ok = false;                                                    \
    if (missing) *missing = "gl" #name;                            \
  }
  FEMXDEM_LOAD(ActiveTexture, PFNGLACTIVETEXTUREPROC)
  FEMXDEM_LOAD(AttachShader, PFNGLATTACHSHADERPROC)
  FEMXDEM_LOAD(BindBuffer, PFNGLBINDBUFFERPROC)
  FEMXDEM_LOAD(BindFramebuffer, PFNGLBINDFRAMEBUFFERPROC)
  FEMXDEM_LOAD(BindRenderbuffer, PFNGLBINDRENDERBUFFERPROC)
  FEMXDEM_LOAD(BindSampler, PFNGLBINDSAMPLERPROC)
  FEMXDEM_LOAD(BindTexture, PFNGLBINDTEXTUREPROC)
  FEMXDEM_LOAD(BindVertexArray, PFNGLBINDVERTEXARRAYPROC)
  FEMXDEM_LOAD(BlendEquation, PFNGLBLENDEQUATIONPROC)
  FEMXDEM_LOAD(BlendEquationSeparate, PFNGLBLENDEQUATIONSEPARATEPROC)
  FEMXDEM_LOAD(BlendFunc, PFNGLBLENDFUNCPROC)
  FEMXDEM_LOAD(BlendFuncSeparate, PFNGLBLENDFUNCSEPARATEPROC)
  FEMXDEM_LOAD(BlitFramebuffer, PFNGLBLITFRAMEBUFFERPROC)
  FEMXDEM_LOAD(BufferData, PFNGLBUFFERDATAPROC)
  FEMXDEM_LOAD(BufferSubData, PFNGLBUFFERSUBDATAPROC)
  FEMXDEM_LOAD(CheckFramebufferStatus, PFNGLCHECKFRAMEBUFFERSTATUSPROC)
  FEMXDEM_LOAD(Clear, PFNGLCLEARPROC)
  FEMXDEM_LOAD(ClearColor, PFNGLCLEARCOLORPROC)
  FEMXDEM_LOAD(ClearStencil, PFNGLCLEARSTENCILPROC)
  FEMXDEM_LOAD(ColorMask, PFNGLCOLORMASKPROC)
  FEMXDEM_LOAD(CompileShader, PFNGLCOMPILESHADERPROC)
  FEMXDEM_LOAD(CreateProgram, PFNGLCREATEPROGRAMPROC)
  FEMXDEM_LOAD(CreateShader, PFNGLCREATESHADERPROC)
  FEMXDEM_LOAD(DeleteBuffers, PFNGLDELETEBUFFERSPROC)
  FEMXDEM_LOAD(DeleteFramebuffers, PFNGLDELETEFRAMEBUFFERSPROC)
  FEMXDEM_LOAD(DeleteProgram, PFNGLDELETEPROGRAMPROC)
  FEMXDEM_LOAD(DeleteRenderbuffers, PFNGLDELETERENDERBUFFERSPROC)
  FEMXDEM_LOAD(DeleteShader, PFNGLDELETESHADERPROC)
  FEMXDEM_LOAD(DeleteTextures, PFNGLDELETETEXTURESPROC)
  FEMXDEM_LOAD(DeleteVertexArrays, PFNGLDELETEVERTEXARRAYSPROC)
  FEMXDEM_LOAD(DetachShader, PFNGLDETACHSHADERPROC)
  FEMXDEM_LOAD(Disable, PFNGLDISABLEPROC)
  FEMXDEM_LOAD(DisableVertexAttribArray, PFNGLDISABLEVERTEXATTRIBARRAYPROC)
  FEMXDEM_LOAD(DrawArrays, PFNGLDRAWARRAYSPROC)
  FEMXDEM_LOAD(DrawArraysInstanced, PFNGLDRAWARRAYSINSTANCEDPROC)
  FEMXDEM_LOAD(DrawBuffer, PFNGLDRAWBUFFERPROC)
  FEMXDEM_LOAD(DrawElements, PFNGLDRAWELEMENTSPROC)
  FEMXDEM_LOAD(DrawElementsBaseVertex, PFNGLDRAWELEMENTSBASEVERTEXPROC)
  FEMXDEM_LOAD(Enable, PFNGLENABLEPROC)
  FEMXDEM_LOAD(EnableVertexAttribArray, PFNGLENABLEVERTEXATTRIBARRAYPROC)
  FEMXDEM_LOAD(Finish, PFNGLFINISHPROC)
  FEMXDEM_LOAD(Flush, PFNGLFLUSHPROC)
  FEMXDEM_LOAD(FramebufferRenderbuffer, PFNGLFRAMEBUFFERRENDERBUFFERPROC)
  FEMXDEM_LOAD(FramebufferTexture2D, PFNGLFRAMEBUFFERTEXTURE2DPROC)
  FEMXDEM_LOAD(GenBuffers, PFNGLGENBUFFERSPROC)
  FEMXDEM_LOAD(GenFramebuffers, PFNGLGENFRAMEBUFFERSPROC)
  FEMXDEM_LOAD(GenRenderbuffers, PFNGLGENRENDERBUFFERSPROC)
  FEMXDEM_LOAD(GenTextures, PFNGLGENTEXTURESPROC)
  FEMXDEM_LOAD(GenVertexArrays, PFNGLGENVERTEXARRAYSPROC)
  FEMXDEM_LOAD(GetAttribLocation, PFNGLGETATTRIBLOCATIONPROC)
  FEMXDEM_LOAD(GetError, PFNGLGETERRORPROC)
  FEMXDEM_LOAD(GetIntegerv, PFNGLGETINTEGERVPROC)
  FEMXDEM_LOAD(GetProgramInfoLog, PFNGLGETPROGRAMINFOLOGPROC)
  FEMXDEM_LOAD(GetProgramiv, PFNGLGETPROGRAMIVPROC)
  FEMXDEM_LOAD(GetShaderInfoLog, PFNGLGETSHADERINFOLOGPROC)
  FEMXDEM_LOAD(GetShaderiv, PFNGLGETSHADERIVPROC)
  FEMXDEM_LOAD(GetString, PFNGLGETSTRINGPROC)
  FEMXDEM_LOAD(GetStringi, PFNGLGETSTRINGIPROC)
  FEMXDEM_LOAD(GetUniformLocation, PFNGLGETUNIFORMLOCATIONPROC)
  FEMXDEM_LOAD(IsEnabled, PFNGLISENABLEDPROC)
  FEMXDEM_LOAD(LinkProgram, PFNGLLINKPROGRAMPROC)
  FEMXDEM_LOAD(PixelStorei, PFNGLPIXELSTOREIPROC)
  FEMXDEM_LOAD(PolygonMode, PFNGLPOLYGONMODEPROC)
  FEMXDEM_LOAD(ReadBuffer, PFNGLREADBUFFERPROC)
  FEMXDEM_LOAD(ReadPixels, PFNGLREADPIXELSPROC)
  FEMXDEM_LOAD(RenderbufferStorage, PFNGLRENDERBUFFERSTORAGEPROC)
  FEMXDEM_LOAD(RenderbufferStorageMultisample, PFNGLRENDERBUFFERSTORAGEMULTISAMPLEPROC)
  FEMXDEM_LOAD(Scissor, PFNGLSCISSORPROC)
  FEMXDEM_LOAD(ShaderSource, PFNGLSHADERSOURCEPROC)
  FEMXDEM_LOAD(StencilFunc, PFNGLSTENCILFUNCPROC)
  FEMXDEM_LOAD(StencilMask, PFNGLSTENCILMASKPROC)
  FEMXDEM_LOAD(StencilOp, PFNGLSTENCILOPPROC)
  FEMXDEM_LOAD(TexImage2D, PFNGLTEXIMAGE2DPROC)
  FEMXDEM_LOAD(TexParameteri, PFNGLTEXPARAMETERIPROC)
  FEMXDEM_LOAD(Uniform1f, PFNGLUNIFORM1FPROC)
  FEMXDEM_LOAD(Uniform1i, PFNGLUNIFORM1IPROC)
  FEMXDEM_LOAD(Uniform2f, PFNGLUNIFORM2FPROC)
  FEMXDEM_LOAD(Uniform4f, PFNGLUNIFORM4FPROC)
  FEMXDEM_LOAD(UniformMatrix4fv, PFNGLUNIFORMMATRIX4FVPROC)
  FEMXDEM_LOAD(UseProgram, PFNGLUSEPROGRAMPROC)
  FEMXDEM_LOAD(VertexAttribDivisor, PFNGLVERTEXATTRIBDIVISORPROC)
  FEMXDEM_LOAD(VertexAttribPointer, PFNGLVERTEXATTRIBPOINTERPROC)
  FEMXDEM_LOAD(Viewport, PFNGLVIEWPORTPROC)
#undef FEMXDEM_LOAD
  g_loaded = ok;
  return ok;
}
#endif

bool gl_loaded() { return g_loaded; }

}  // namespace femxdem::render
