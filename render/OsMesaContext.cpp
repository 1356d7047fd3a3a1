// The only file that knows about OSMesa.
#include "render/OsMesaContext.h"

#include <GL/osmesa.h>
#include <Inventor/C/glue/gl.h>

#include <mutex>
#include <vector>

namespace evograsp::render {

namespace {

struct OsMesaBuffer {
  OSMesaContext context = nullptr;
  std::vector<unsigned char> pixels;
  GLsizei width = 0;
  GLsizei height = 0;
};

cc_glglue_offscreen_data createContext(unsigned int width, unsigned int height) {
  // RGBA with 24-bit depth and 8-bit stencil; Coin needs no accumulation buffer.
  OSMesaContext context = OSMesaCreateContextExt(OSMESA_RGBA, 24, 8, 0, nullptr);
  if (!context) return nullptr;
  auto* buffer = new OsMesaBuffer;
  buffer->context = context;
  buffer->width = static_cast<GLsizei>(width);
  buffer->height = static_cast<GLsizei>(height);
  buffer->pixels.resize(static_cast<std::size_t>(width) * height * 4);
  return buffer;
}

SbBool makeCurrent(cc_glglue_offscreen_data data) {
  auto* buffer = static_cast<OsMesaBuffer*>(data);
  if (!buffer) return FALSE;
  return OSMesaMakeCurrent(buffer->context, buffer->pixels.data(), GL_UNSIGNED_BYTE, buffer->width,
                           buffer->height)
             ? TRUE
             : FALSE;
}

// Nothing to restore: a headless process has no other context.
void reinstatePrevious(cc_glglue_offscreen_data) {}

void destruct(cc_glglue_offscreen_data data) {
  auto* buffer = static_cast<OsMesaBuffer*>(data);
  if (!buffer) return;
  OSMesaDestroyContext(buffer->context);
  delete buffer;
}

}  // namespace

void installOsMesaOffscreen() {
  // Coin keeps the pointer, so the table must outlive every render.
  static cc_glglue_offscreen_cb_functions callbacks = {&createContext, &makeCurrent,
                                                       &reinstatePrevious, &destruct};
  static std::once_flag once;
  std::call_once(once, [] { cc_glglue_context_set_offscreen_cb_functions(&callbacks); });
}

}  // namespace evograsp::render

// Coin looks OpenGL extension functions up through glXGetProcAddress, which would hand out
// libGLX dispatch stubs that know nothing of an OSMesa context. An executable that exports
// these (see render/CMakeLists.txt) answers with OSMesa's own entry points instead.
extern "C" {
using EvoGraspGlProc = void (*)();
__attribute__((visibility("default"))) EvoGraspGlProc glXGetProcAddress(const unsigned char* name) {
  return reinterpret_cast<EvoGraspGlProc>(
      OSMesaGetProcAddress(reinterpret_cast<const char*>(name)));
}
__attribute__((visibility("default"))) EvoGraspGlProc glXGetProcAddressARB(
    const unsigned char* name) {
  return glXGetProcAddress(name);
}
}
