// Headless frame time at 1280x720 (OSMesa llvmpipe) for case study one, a 1,000-
// and a 10,000-object cell (issue 8 goal: 16 ms or less for 10,000 objects). One
// iteration = one full frame: sync with the scene, draw, glFinish. The moving
// variants also move one object (or the robot) every frame.
// Run: build-*/bin/bench-render  (LP_NUM_THREADS changes the figures, not the pixels)
#include <benchmark/benchmark.h>

#include <memory>

#include "render/gl_api.hpp"
#include "render/offscreen_render.hpp"
#include "render/osmesa_context.hpp"
#include "render/scene_renderer.hpp"
#include "ukms/io/cell_file.hpp"
#include "ukms/scene/robot.hpp"

using namespace ukms;

namespace {

Registry& registry() {
  static Registry r;
  static bool loaded = false;
  if (!loaded) {
    r.discover({.directories = {UKMS_PLUGIN_DIR}, .default_locations = false});
    loaded = true;
  }
  return r;
}

/// n cubes on a square grid, 300 mm apart, four colours.
std::unique_ptr<WorkCell> grid_cell(int n) {
  auto cell = std::make_unique<WorkCell>();
  const int side = int(std::ceil(std::sqrt(double(n))));
  for (int i = 0; i < n; ++i) {
    auto cube = registry().create_object("cube");
    if (!cube) throw std::runtime_error(cube.error().message);
    (*cube)->set_origin(make_pose(Vector3((i % side) * 300.0, (i / side) * 300.0, 100.0)));
    const float shade = 0.4f + 0.15f * float(i % 4);
    (*cube)->set_colour({shade, 0.5f, 1.0f - shade, 1});
    (void)(*cube)->set("width", 200.0);
    (void)(*cube)->set("depth", 200.0);
    (void)(*cube)->set("height", 200.0);
    (void)cell->scene.add(std::move(*cube), "cube " + std::to_string(i));
  }
  return cell;
}

std::unique_ptr<WorkCell> case_study_one() {
  auto cell = load_work_cell(std::string(UKMS_SOURCE_DIR) + "/examples/case_study_1.yaml", registry());
  if (!cell) throw std::runtime_error(cell.error().message);
  return std::make_unique<WorkCell>(std::move(*cell));
}

void run_frames(benchmark::State& state, WorkCell& cell, bool moving) {
  auto gl = render::OsmesaContext::create(1280, 720);
  if (!gl) {
    state.SkipWithError(gl.error().message.c_str());
    return;
  }
  render::SceneRenderer renderer;
  if (Status s = renderer.init(); !s) {
    state.SkipWithError(s.message().c_str());
    return;
  }
  renderer.sync(cell.scene);
  render::FrameSettings frame;
  frame.camera = render::framing_camera(renderer.cache().bounds(), render::StandardView::iso, true, 1280, 720);
  render::LineBatch overlay;
  render::add_grid(overlay, render::grid_spacing_for(renderer.cache().bounds()), 10);
  frame.overlay = &overlay;
  const std::vector<NodeId> nodes = cell.scene.preorder();
  frame.selected = nodes.front();
  Robot* robot = nullptr;
  for (NodeId n : nodes)
    if ((robot = as_robot(cell.scene.object(n)))) break;
  long k = 0;
  render::FrameStats stats;
  for (auto _ : state) {
    if (moving) {
      ++k;
      if (robot) {
        JointVector q = robot->joints();
        q[0] = 0.3 * std::sin(double(k) * 0.05);
        (void)robot->set_joints(q);
      } else {
        Object3D& o = cell.scene.object(nodes[std::size_t(k) % nodes.size()]);
        Pose p = o.origin();
        p.translation().z() += (k % 2 ? 10.0 : -10.0);
        o.set_origin(p);
      }
    }
    stats = renderer.draw(cell.scene, frame);
    glFinish();
  }
  state.counters["objects"] = double(cell.scene.size());
  state.counters["triangles"] = double(stats.triangles);
  state.counters["draw_calls"] = stats.draw_calls;
}

void BM_frame_case_study_one(benchmark::State& state) {
  auto cell = case_study_one();
  run_frames(state, *cell, state.range(0) != 0);
}
void BM_frame_cubes(benchmark::State& state) {
  auto cell = grid_cell(int(state.range(0)));
  run_frames(state, *cell, state.range(1) != 0);
}

}  // namespace

BENCHMARK(BM_frame_case_study_one)->Arg(0)->Arg(1)->ArgName("moving")->Unit(benchmark::kMillisecond)->MinTime(1.0);
BENCHMARK(BM_frame_cubes)
    ->Args({1000, 0})->Args({1000, 1})->Args({10000, 0})->Args({10000, 1})
    ->ArgNames({"objects", "moving"})->Unit(benchmark::kMillisecond)->MinTime(1.0);
