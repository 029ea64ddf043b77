// RAII off-screen OpenGL context on OSMesa (Mesa's software rasteriser, llvmpipe), with the
// GL entry points it needs fetched through OSMesaGetProcAddress.
//
// Why a function table rather than calling gl* directly: other libraries in the process (OpenCV's
// highgui links libGL/libOpenGL from glvnd) export the same gl* symbols, and whichever is loaded
// first wins; glvnd's versions are no-ops without a GLX context. OSMesaGetProcAddress always
// returns OSMesa's own functions.
//
// Determinism: llvmpipe is deterministic for a given machine and thread count. Create() sets
// LP_NUM_THREADS=1 and GALLIUM_DRIVER=llvmpipe unless the caller has set them, so the same inputs
// give the same bytes (and the renderer does not compete for the shared cores).
#pragma once

#define GL_GLEXT_PROTOTYPES 1
#include <GL/gl.h>
#include <GL/glext.h>
#include <GL/osmesa.h>

#include <memory>
#include <string>
#include <variant>
#include <vector>

namespace purkinje::sim {

/// OSMesa-side GL functions used by the renderer (core 1.x and 2.0-3.3 entry points).
struct GlApi {
#define PURKINJE_GL_FUNCTIONS(X)                                                                   \
  X(glGetString)                                                                                   \
  X(glGetError) X(glViewport) X(glClearColor) X(glClear) X(glEnable) X(glDisable) X(glDepthFunc)   \
      X(glFinish) X(glDrawElements) X(glCreateShader) X(glShaderSource) X(glCompileShader)         \
          X(glGetShaderiv) X(glGetShaderInfoLog) X(glDeleteShader) X(glCreateProgram)              \
              X(glAttachShader) X(glLinkProgram) X(glGetProgramiv) X(glGetProgramInfoLog)          \
                  X(glDeleteProgram) X(glUseProgram) X(glGetUniformLocation) X(glUniformMatrix4fv) \
                      X(glUniformMatrix3fv) X(glUniform3fv) X(glUniform1f) X(glGenBuffers)         \
                          X(glDeleteBuffers) X(glBindBuffer) X(glBufferData) X(glGenVertexArrays)  \
                              X(glDeleteVertexArrays) X(glBindVertexArray)                         \
                                  X(glVertexAttribPointer) X(glEnableVertexAttribArray)            \
                                      X(glClampColor)
#define PURKINJE_GL_MEMBER(name) decltype(&::name) name = nullptr;
  PURKINJE_GL_FUNCTIONS(PURKINJE_GL_MEMBER)
#undef PURKINJE_GL_MEMBER
};

/// Colour buffer type of the context's default framebuffer.
enum class OsmesaPixelType {
  kUint8,    // RGBA, 8 bits per channel, values 0..255
  kFloat32,  // RGBA, 32-bit float per channel, unclamped (the renderer stores depth in alpha)
};

/// An OSMesa context (compatibility profile, 24-bit depth buffer) with its own colour buffer.
/// Not copyable; one thread at a time; the context is made current by Create() and Resize().
class OsmesaContext {
 public:
  /// Creates a context with a width x height colour buffer of the given type. On failure
  /// returns an error message (OSMesa missing or unable to create a GL >= 3.3 context).
  static std::variant<std::unique_ptr<OsmesaContext>, std::string> Create(int width_px,
                                                                          int height_px,
                                                                          OsmesaPixelType type);
  ~OsmesaContext();
  OsmesaContext(const OsmesaContext&) = delete;
  OsmesaContext& operator=(const OsmesaContext&) = delete;

  /// Re-binds the context to a buffer of a new size (makes it current). Returns false, with
  /// the reason in *error, when OSMesa refuses the size.
  bool Resize(int width_px, int height_px, std::string* error);
  /// Makes this context current on the calling thread.
  bool MakeCurrent();

  const GlApi& gl() const { return gl_; }
  int width_px() const { return width_; }
  int height_px() const { return height_; }
  OsmesaPixelType type() const { return type_; }
  /// GL_RENDERER and GL_VERSION strings, e.g. "llvmpipe (LLVM 15.0.6, 256 bits)", "4.5 (Compat...".
  const std::string& renderer() const { return renderer_; }
  const std::string& version() const { return version_; }

  /// The colour buffer after glFinish(): RGBA, rows top-first (image row 0 is GL's y = 0 row,
  /// i.e. the renderer's projection puts image row 0 at the bottom of clip space).
  const std::vector<float>& float_pixels() const { return float_buffer_; }
  const std::vector<unsigned char>& byte_pixels() const { return byte_buffer_; }

 private:
  OsmesaContext() = default;
  OSMesaContext ctx_ = nullptr;
  GlApi gl_;
  OsmesaPixelType type_ = OsmesaPixelType::kUint8;
  int width_ = 0, height_ = 0;
  std::vector<float> float_buffer_;
  std::vector<unsigned char> byte_buffer_;
  std::string renderer_, version_;
};

}  // namespace purkinje::sim
