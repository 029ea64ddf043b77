#include "sim/endoscope/osmesa_context.h"

#include <fmt/format.h>

#include <cstdlib>

namespace purkinje::sim {

std::variant<std::unique_ptr<OsmesaContext>, std::string> OsmesaContext::Create(
    int width_px, int height_px, OsmesaPixelType type) {
  if (width_px <= 0 || height_px <= 0) {
    return fmt::format("OSMesa: invalid buffer size {}x{}", width_px, height_px);
  }
  // Deterministic, single-threaded llvmpipe unless the caller asked otherwise (see header).
  setenv("LP_NUM_THREADS", "1", /*overwrite=*/0);
  setenv("GALLIUM_DRIVER", "llvmpipe", /*overwrite=*/0);

  // Compatibility profile: OSMesa then gives the highest version it supports (4.5 on llvmpipe);
  // the renderer needs GLSL 3.30.
  const int attribs[] = {OSMESA_FORMAT,
                         OSMESA_RGBA,
                         OSMESA_DEPTH_BITS,
                         24,
                         OSMESA_STENCIL_BITS,
                         0,
                         OSMESA_ACCUM_BITS,
                         0,
                         OSMESA_PROFILE,
                         OSMESA_COMPAT_PROFILE,
                         OSMESA_CONTEXT_MAJOR_VERSION,
                         3,
                         OSMESA_CONTEXT_MINOR_VERSION,
                         3,
                         0};
  std::unique_ptr<OsmesaContext> c(new OsmesaContext());
  c->ctx_ = OSMesaCreateContextAttribs(attribs, nullptr);
  if (c->ctx_ == nullptr) {
    return std::string(
        "OSMesa: OSMesaCreateContextAttribs failed for an OpenGL 3.3 compatibility context "
        "(is Mesa's libOSMesa with llvmpipe installed? Debian: libosmesa6)");
  }
  c->type_ = type;
  std::string error;
  if (!c->Resize(width_px, height_px, &error)) return error;

  bool missing = false;
  std::string missing_names;
#define PURKINJE_GL_LOAD(name)                                                    \
  c->gl_.name = reinterpret_cast<decltype(&::name)>(OSMesaGetProcAddress(#name)); \
  if (c->gl_.name == nullptr) {                                                   \
    missing = true;                                                               \
    missing_names += " " #name;                                                   \
  }
  PURKINJE_GL_FUNCTIONS(PURKINJE_GL_LOAD)
#undef PURKINJE_GL_LOAD
  if (missing) return "OSMesa: missing GL entry points:" + missing_names;

  const auto* renderer = c->gl_.glGetString(GL_RENDERER);
  const auto* version = c->gl_.glGetString(GL_VERSION);
  c->renderer_ = renderer ? reinterpret_cast<const char*>(renderer) : "?";
  c->version_ = version ? reinterpret_cast<const char*>(version) : "?";
  // Float colour buffers must not be clamped to [0,1]: the renderer writes depth in alpha.
  c->gl_.glClampColor(GL_CLAMP_READ_COLOR, GL_FALSE);
  c->gl_.glClampColor(GL_CLAMP_FRAGMENT_COLOR_ARB, GL_FALSE);
  c->gl_.glClampColor(GL_CLAMP_VERTEX_COLOR_ARB, GL_FALSE);
  return c;
}

OsmesaContext::~OsmesaContext() {
  if (ctx_ != nullptr) OSMesaDestroyContext(ctx_);
}

bool OsmesaContext::Resize(int width_px, int height_px, std::string* error) {
  width_ = width_px;
  height_ = height_px;
  const size_t n = static_cast<size_t>(width_px) * height_px * 4;
  if (type_ == OsmesaPixelType::kFloat32) {
    float_buffer_.assign(n, 0.0f);
  } else {
    byte_buffer_.assign(n, 0);
  }
  if (!MakeCurrent()) {
    if (error) {
      *error =
          fmt::format("OSMesa: OSMesaMakeCurrent failed for a {}x{} buffer", width_px, height_px);
    }
    return false;
  }
  return true;
}

bool OsmesaContext::MakeCurrent() {
  void* buffer = type_ == OsmesaPixelType::kFloat32 ? static_cast<void*>(float_buffer_.data())
                                                    : static_cast<void*>(byte_buffer_.data());
  const GLenum gl_type = type_ == OsmesaPixelType::kFloat32 ? GL_FLOAT : GL_UNSIGNED_BYTE;
  if (!OSMesaMakeCurrent(ctx_, buffer, gl_type, width_, height_)) return false;
  // Row 0 of the buffer is GL's bottom row (the default); the renderer's projection maps
  // image row 0 there, so the buffer reads top-first.
  OSMesaPixelStore(OSMESA_Y_UP, 1);
  return true;
}

}  // namespace purkinje::sim
