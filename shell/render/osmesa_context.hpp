#pragma once
// A headless OpenGL context on Mesa's OSMesa (llvmpipe): no display, no GPU. The
// colour buffer is client memory; depth 24 and stencil 8 bits. Whoever links this
// gets libOSMesa as its GL provider (never link libGL/libOpenGL before it).

#include <memory>
#include <string>
#include <vector>

#include "ukms/base/expected.hpp"

namespace ukms::render {

class OsmesaContext {
 public:
  /// A 3.3 (or newer) core-profile context of w x h pixels, made current. The error
  /// says what failed (context creation, too old a version).
  static Expected<std::unique_ptr<OsmesaContext>> create(int width, int height);
  ~OsmesaContext();
  OsmesaContext(const OsmesaContext&) = delete;
  OsmesaContext& operator=(const OsmesaContext&) = delete;

  /// Makes the context current on this thread with a buffer of the new size.
  Status resize(int width, int height);
  Status make_current();
  int width() const { return width_; }
  int height() const { return height_; }
  /// GL_VERSION and GL_RENDERER, e.g. "4.5 (Core Profile) Mesa 22.3.6, llvmpipe ...".
  std::string description() const;

 private:
  OsmesaContext() = default;
  void* context_ = nullptr;  // OSMesaContext
  int width_ = 0, height_ = 0;
  std::vector<unsigned char> buffer_;
};

}  // namespace ukms::render
