# Headless frame time of the renderer (OSMesa, 1280x720): needs the shell's renderer.
if(TARGET ukms-render-osmesa)
  add_executable(bench-render bench_render.cpp)
  target_link_libraries(bench-render PRIVATE ukms-bench-support ukms-render-osmesa)
  add_dependencies(bench-render ukms-plugins)
endif()
