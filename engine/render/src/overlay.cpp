#include "overlay.hpp"

#include <imgui.h>
#include <imgui_impl_opengl3.h>

#include <stb/stb_truetype.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <vector>

#include "ccsim/render/renderer.hpp"
#include "plot_draw.hpp"
#include "shader.hpp"

namespace ccsim::render::detail {
namespace {

// Makes one ImGui context current for a scope and restores the previous one (several Renderers may coexist).
class ContextScope {
 public:
  explicit ContextScope(ImGuiContext* context) : previous_(ImGui::GetCurrentContext()) {
    ImGui::SetCurrentContext(context);
  }
  ~ContextScope() { ImGui::SetCurrentContext(previous_); }
  ContextScope(const ContextScope&) = delete;
  ContextScope& operator=(const ContextScope&) = delete;

 private:
  ImGuiContext* previous_;
};

constexpr float kMarginPx = 8.0f;

// ImGui asserts (aborts the process) on a file that is not a font: check it with stb_truetype first (the same
// parser ImGui uses): a TrueType/OpenType header at offset 0 and the tables a font needs.
void checkFont(const std::string& resolved) {
  std::ifstream in(resolved, std::ios::binary);
  if (!in) throw RenderError("cannot read overlay font: " + resolved);
  const std::vector<unsigned char> data((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  const std::string bad = "overlay font is not a TrueType/OpenType font: " + resolved;
  constexpr std::size_t kMinFontBytes = 64;  // header and table directory of the smallest real font
  const int offset = data.size() >= kMinFontBytes ? stbtt_GetFontOffsetForIndex(data.data(), 0) : -1;
  if (offset < 0) throw RenderError(bad);
  // stb_truetype trusts the table directory: every table must lie inside the file (a truncated font would
  // otherwise be read past its end). Big-endian: numTables at +4, 16-byte records from +12.
  auto u16 = [&](std::size_t at) { return static_cast<std::size_t>(data[at] << 8 | data[at + 1]); };
  auto u32 = [&](std::size_t at) { return u16(at) << 16 | u16(at + 2); };
  const auto base = static_cast<std::size_t>(offset);
  if (base + 12 > data.size()) throw RenderError(bad);
  const std::size_t tables = u16(base + 4);
  if (tables == 0 || base + 12 + 16 * tables > data.size()) throw RenderError(bad);
  for (std::size_t t = 0; t < tables; ++t) {
    const std::size_t record = base + 12 + 16 * t;
    const std::size_t at = u32(record + 8), length = u32(record + 12);
    if (at > data.size() || length > data.size() - at) throw RenderError(bad + " (truncated)");
  }
  stbtt_fontinfo info;
  if (stbtt_InitFont(&info, data.data(), offset) == 0) throw RenderError(bad);
}

}  // namespace

Overlay::Overlay(int width_px, int height_px, double fps, const std::string& font_path, float font_size_px) {
  // ImGui aborts (rather than returning null) on a missing or corrupt font: check first.
  const std::string resolved = resolvePath("", font_path);
  std::error_code ec;
  if (font_path.empty() || !std::filesystem::is_regular_file(resolved, ec)) {
    throw RenderError("overlay font not found: " + resolved);
  }
  checkFont(resolved);
  if (!(font_size_px > 0.0f)) throw RenderError("font_size_px must be > 0");
  if (!(fps > 0.0)) throw RenderError("fps must be > 0 (ImGui's DeltaTime is 1 / fps)");

  IMGUI_CHECKVERSION();
  context_ = ImGui::CreateContext();
  ContextScope scope(context_);
  ImGuiIO& io = ImGui::GetIO();
  io.DisplaySize = ImVec2(static_cast<float>(width_px), static_cast<float>(height_px));
  io.DisplayFramebufferScale = ImVec2(1.0f, 1.0f);
  io.IniFilename = nullptr;  // else imgui.ini lands in the working directory
  io.LogFilename = nullptr;
  io.DeltaTime = static_cast<float>(1.0 / fps);
  ImGui::StyleColorsDark();
  ImGui::GetStyle().WindowRounding = 4.0f;
  if (io.Fonts->AddFontFromFileTTF(resolved.c_str(), font_size_px) == nullptr) {
    ImGui::DestroyContext(context_);
    throw RenderError("ImGui cannot load overlay font: " + resolved);
  }
  if (!ImGui_ImplOpenGL3_Init("#version 330 core")) {
    ImGui::DestroyContext(context_);
    throw RenderError("ImGui OpenGL3 backend failed to initialise");
  }
  backend_ready_ = true;
}

Overlay::~Overlay() {
  if (context_ == nullptr) return;
  ContextScope scope(context_);
  if (backend_ready_) ImGui_ImplOpenGL3_Shutdown();
  ImGui::DestroyContext(context_);
}

void Overlay::draw(const std::vector<std::string>& caption_lines, const std::vector<plot::Panel>& panels,
                   bool caption_as_title) {
  ContextScope scope(context_);
  ImGui_ImplOpenGL3_NewFrame();
  ImGui::NewFrame();
  // Panels go to the background list: under the caption window, over the scene.
  ImDrawList& panel_list = *ImGui::GetBackgroundDrawList();
  for (const auto& panel : panels) drawPlot(panel_list, ImGui::GetFont(), ImGui::GetFontSize(), panel);
  if (caption_as_title) {
    float y = kMarginPx;
    for (const auto& line : caption_lines) {
      panel_list.AddText(ImGui::GetFont(), ImGui::GetFontSize() * 1.1f, ImVec2(std::round(kMarginPx * 2), y),
                         IM_COL32(25, 27, 32, 255), line.c_str(), line.c_str() + line.size());
      y += ImGui::GetFontSize() * 1.35f;
    }
  } else if (!caption_lines.empty()) {
    // Fixed size and position: an auto-resizing window is invisible on its first frame.
    const ImGuiStyle& style = ImGui::GetStyle();
    float text_width_px = 0.0f;
    for (const auto& line : caption_lines) {
      text_width_px = std::max(text_width_px, ImGui::CalcTextSize(line.c_str()).x);
    }
    const float line_px = ImGui::GetTextLineHeightWithSpacing();
    const float height_px =
        2.0f * style.WindowPadding.y + line_px * static_cast<float>(caption_lines.size()) - style.ItemSpacing.y;
    ImGui::SetNextWindowPos(ImVec2(kMarginPx, kMarginPx));
    ImGui::SetNextWindowSize(ImVec2(text_width_px + 2.0f * style.WindowPadding.x, height_px));
    ImGui::SetNextWindowBgAlpha(0.55f);
    constexpr ImGuiWindowFlags flags = ImGuiWindowFlags_NoDecoration | ImGuiWindowFlags_NoInputs |
                                       ImGuiWindowFlags_NoSavedSettings | ImGuiWindowFlags_NoFocusOnAppearing |
                                       ImGuiWindowFlags_NoNav | ImGuiWindowFlags_NoMove;
    ImGui::Begin("##caption", nullptr, flags);
    for (const auto& line : caption_lines) ImGui::TextUnformatted(line.c_str(), line.c_str() + line.size());
    ImGui::End();
  }
  ImGui::Render();
  ImGui_ImplOpenGL3_RenderDrawData(ImGui::GetDrawData());
}

}  // namespace ccsim::render::detail
