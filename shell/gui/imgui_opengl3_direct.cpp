// Debian's Dear ImGui 1.86 opengl3 backend, compiled here without its gl3w loader.
// The copy inside libimgui.a dlopens libGL.so.1 and fails under OSMesa ("Failed to
// initialize OpenGL loader!"); with IMGUI_IMPL_OPENGL_LOADER_CUSTOM its gl* calls
// resolve at link time to whichever GL provider the executable links. It must sit
// in the same static library as the code that calls ImGui_ImplOpenGL3_* (else the
// linker takes libimgui.a's copy): see reference/notes/gui-stack.md.
// The source is the installed package file (libimgui-dev), not a copy in our tree.
#include "render/gl_api.hpp"
#define IMGUI_IMPL_OPENGL_LOADER_CUSTOM
#include IMGUI_OPENGL3_BACKEND_SOURCE
