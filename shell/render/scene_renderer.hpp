#pragma once
// The one OpenGL 3.3 core renderer (DESIGN.md section 7), shared by the GLFW window
// and the OSMesa context. Draws into whatever framebuffer is bound, sets all the GL
// state it needs each frame and unbinds its objects afterwards, so an ImGui backend
// can draw on top. The whole cell is one draw call (see GeometryCache).

#include <cstddef>
#include <optional>

#include "render/camera.hpp"
#include "render/geometry_cache.hpp"
#include "render/overlay.hpp"
#include "render/shader_program.hpp"

namespace ukms::render {

struct FrameSettings {
  int width = 1280, height = 720;  ///< viewport, pixels
  int x = 0, y = 0;                ///< viewport origin (GL: from the bottom left)
  Camera camera;
  std::optional<NodeId> selected;  ///< drawn tinted and outlined
  const LineBatch* overlay = nullptr;  ///< depth-tested (grid, axes)
  /// Drawn over everything (link frames, targets, paths, findings): what must stay
  /// visible inside and behind solids.
  const LineBatch* markers = nullptr;
  Colour background_top{0.20f, 0.23f, 0.28f, 1};
  Colour background_bottom{0.42f, 0.45f, 0.50f, 1};
  Colour selection_colour{1.0f, 0.60f, 0.05f, 1};
};

struct FrameStats {
  int draw_calls = 0;
  std::size_t triangles = 0;
  std::size_t objects_tessellated = 0;
};

class SceneRenderer {
 public:
  SceneRenderer();
  ~SceneRenderer();
  SceneRenderer(const SceneRenderer&) = delete;
  SceneRenderer& operator=(const SceneRenderer&) = delete;

  /// Compiles the shaders and creates the buffers. Needs a current context of
  /// OpenGL 3.3 or newer; the error says what the context offers otherwise.
  Status init();
  bool initialised() const { return mesh_program_.id() != 0; }

  /// Brings the geometry cache up to date (draw() does it too); call it to get the
  /// scene's bounds before choosing a camera. Uploads happen at the next draw().
  void sync(const Scene& scene);
  /// Syncs the geometry cache with the scene and draws one frame.
  FrameStats draw(const Scene& scene, const FrameSettings& settings);

  GeometryCache& cache() { return cache_; }
  const GeometryCache& cache() const { return cache_; }

 private:
  void upload(const CacheUpdate& update);
  void draw_lines(unsigned vao, unsigned vbo, std::size_t& capacity, const std::vector<LineVertex>& lines);

  GeometryCache cache_;
  CacheUpdate pending_;  // synced but not yet uploaded
  ShaderProgram mesh_program_, line_program_, background_program_;
  unsigned mesh_vao_ = 0, mesh_vbo_ = 0, mesh_ebo_ = 0;
  unsigned scene_line_vao_ = 0, scene_line_vbo_ = 0;
  unsigned overlay_vao_ = 0, overlay_vbo_ = 0;
  unsigned background_vao_ = 0;
  std::size_t overlay_capacity_ = 0;
  unsigned markers_vao_ = 0, markers_vbo_ = 0;
  std::size_t markers_capacity_ = 0;
  float max_line_width_ = 1.0f;
};

}  // namespace ukms::render
