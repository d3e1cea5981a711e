// GlApi: the OpenGL 3.3 core entry points the renderer uses, loaded through the context's
// proc-address function (so nothing links libGL and both backends share one code path).
#pragma once

#include <GL/glcorearb.h>

#include <functional>
#include <string>

#include "pipeline/status.h"

namespace sp {

// X(pointer type, name without the gl prefix) for every function the renderer calls.
#define SP_GL_FUNCTIONS(X)                                          \
  X(PFNGLGETERRORPROC, GetError)                                    \
  X(PFNGLGETSTRINGPROC, GetString)                                  \
  X(PFNGLGETINTEGERVPROC, GetIntegerv)                              \
  X(PFNGLVIEWPORTPROC, Viewport)                                    \
  X(PFNGLSCISSORPROC, Scissor)                                      \
  X(PFNGLCLEARCOLORPROC, ClearColor)                                \
  X(PFNGLCLEARSTENCILPROC, ClearStencil)                            \
  X(PFNGLCLEARPROC, Clear)                                          \
  X(PFNGLENABLEPROC, Enable)                                        \
  X(PFNGLDISABLEPROC, Disable)                                      \
  X(PFNGLBLENDFUNCSEPARATEPROC, BlendFuncSeparate)                  \
  X(PFNGLSTENCILFUNCPROC, StencilFunc)                              \
  X(PFNGLSTENCILOPPROC, StencilOp)                                  \
  X(PFNGLSTENCILMASKPROC, StencilMask)                              \
  X(PFNGLCOLORMASKPROC, ColorMask)                                  \
  X(PFNGLCREATESHADERPROC, CreateShader)                            \
  X(PFNGLSHADERSOURCEPROC, ShaderSource)                            \
  X(PFNGLCOMPILESHADERPROC, CompileShader)                          \
  X(PFNGLGETSHADERIVPROC, GetShaderiv)                              \
  X(PFNGLGETSHADERINFOLOGPROC, GetShaderInfoLog)                    \
  X(PFNGLDELETESHADERPROC, DeleteShader)                            \
  X(PFNGLCREATEPROGRAMPROC, CreateProgram)                          \
  X(PFNGLATTACHSHADERPROC, AttachShader)                            \
  X(PFNGLBINDATTRIBLOCATIONPROC, BindAttribLocation)                \
  X(PFNGLLINKPROGRAMPROC, LinkProgram)                              \
  X(PFNGLGETPROGRAMIVPROC, GetProgramiv)                            \
  X(PFNGLGETPROGRAMINFOLOGPROC, GetProgramInfoLog)                  \
  X(PFNGLDELETEPROGRAMPROC, DeleteProgram)                          \
  X(PFNGLUSEPROGRAMPROC, UseProgram)                                \
  X(PFNGLGETUNIFORMLOCATIONPROC, GetUniformLocation)                \
  X(PFNGLUNIFORM1IPROC, Uniform1i)                                  \
  X(PFNGLUNIFORM1FPROC, Uniform1f)                                  \
  X(PFNGLUNIFORM2FPROC, Uniform2f)                                  \
  X(PFNGLUNIFORM3FPROC, Uniform3f)                                  \
  X(PFNGLUNIFORM1FVPROC, Uniform1fv)                                \
  X(PFNGLUNIFORM2FVPROC, Uniform2fv)                                \
  X(PFNGLGENVERTEXARRAYSPROC, GenVertexArrays)                      \
  X(PFNGLBINDVERTEXARRAYPROC, BindVertexArray)                      \
  X(PFNGLDELETEVERTEXARRAYSPROC, DeleteVertexArrays)                \
  X(PFNGLGENBUFFERSPROC, GenBuffers)                                \
  X(PFNGLBINDBUFFERPROC, BindBuffer)                                \
  X(PFNGLBUFFERDATAPROC, BufferData)                                \
  X(PFNGLDELETEBUFFERSPROC, DeleteBuffers)                          \
  X(PFNGLVERTEXATTRIBPOINTERPROC, VertexAttribPointer)              \
  X(PFNGLENABLEVERTEXATTRIBARRAYPROC, EnableVertexAttribArray)      \
  X(PFNGLDRAWARRAYSPROC, DrawArrays)                                \
  X(PFNGLGENTEXTURESPROC, GenTextures)                              \
  X(PFNGLBINDTEXTUREPROC, BindTexture)                              \
  X(PFNGLACTIVETEXTUREPROC, ActiveTexture)                          \
  X(PFNGLTEXIMAGE2DPROC, TexImage2D)                                \
  X(PFNGLTEXPARAMETERIPROC, TexParameteri)                          \
  X(PFNGLGENERATEMIPMAPPROC, GenerateMipmap)                        \
  X(PFNGLDELETETEXTURESPROC, DeleteTextures)                        \
  X(PFNGLGENFRAMEBUFFERSPROC, GenFramebuffers)                      \
  X(PFNGLBINDFRAMEBUFFERPROC, BindFramebuffer)                      \
  X(PFNGLFRAMEBUFFERTEXTURE2DPROC, FramebufferTexture2D)            \
  X(PFNGLFRAMEBUFFERRENDERBUFFERPROC, FramebufferRenderbuffer)      \
  X(PFNGLCHECKFRAMEBUFFERSTATUSPROC, CheckFramebufferStatus)        \
  X(PFNGLDELETEFRAMEBUFFERSPROC, DeleteFramebuffers)                \
  X(PFNGLGENRENDERBUFFERSPROC, GenRenderbuffers)                    \
  X(PFNGLBINDRENDERBUFFERPROC, BindRenderbuffer)                    \
  X(PFNGLRENDERBUFFERSTORAGEPROC, RenderbufferStorage)              \
  X(PFNGLDELETERENDERBUFFERSPROC, DeleteRenderbuffers)              \
  X(PFNGLPIXELSTOREIPROC, PixelStorei)                              \
  X(PFNGLREADBUFFERPROC, ReadBuffer)                                \
  X(PFNGLREADPIXELSPROC, ReadPixels)                                \
  X(PFNGLFINISHPROC, Finish)

// A table of GL entry points for the context that is current on this thread.
struct GlApi {
#define SP_GL_MEMBER(type, name) type name = nullptr;
  SP_GL_FUNCTIONS(SP_GL_MEMBER)
#undef SP_GL_MEMBER

  // Fills the table; fails naming the first function the context does not provide.
  Status load(const std::function<void*(const char*)>& procAddress);
  // The first pending GL error as text ("" when none), prefixed by `where`.
  std::string errorText(const std::string& where) const;
};

}  // namespace sp
