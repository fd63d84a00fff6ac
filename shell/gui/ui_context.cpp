#include "gui/ui_context.hpp"

#include <filesystem>

#include <imgui.h>
#include <imgui_impl_opengl3.h>

#include "render/gl_api.hpp"

namespace ukms::gui {

Expected<std::unique_ptr<UiContext>> UiContext::create() {
  if (!glGetString(GL_VERSION)) return Error{"no current OpenGL context for the user interface"};
  std::unique_ptr<UiContext> ui(new UiContext);
  ui->context_ = ImGui::CreateContext();
  ImGuiIO& io = ImGui::GetIO();
  io.IniFilename = nullptr;  // window layout is not kept between runs (and tests write nothing)
  io.LogFilename = nullptr;
  ImGui::StyleColorsDark();
  ImGuiStyle& style = ImGui::GetStyle();
  style.WindowRounding = 4.0f;
  style.FrameRounding = 3.0f;
  style.GrabRounding = 3.0f;
  const char* font = "/usr/share/fonts/truetype/dejavu/DejaVuSans.ttf";
  std::error_code ec;
  if (std::filesystem::exists(font, ec)) io.Fonts->AddFontFromFileTTF(font, 15.0f);
  if (!ImGui_ImplOpenGL3_Init("#version 330 core"))
    return Error{"the ImGui OpenGL 3 backend did not initialise (GLSL 3.30 core needed)"};
  ui->backend_ = true;
  return ui;
}

UiContext::~UiContext() {
  if (backend_) ImGui_ImplOpenGL3_Shutdown();
  if (context_) ImGui::DestroyContext(context_);
}

Status UiContext::frame(Editor& editor, int fb_width, int fb_height) {
  ImGui_ImplOpenGL3_NewFrame();
  ImGui::NewFrame();
  editor.build_ui(ImGui::GetIO().DeltaTime);
  ImGui::Render();
  Status s = editor.render_scene(fb_width, fb_height);
  ImGui_ImplOpenGL3_RenderDrawData(ImGui::GetDrawData());
  return s;
}

}  // namespace ukms::gui
