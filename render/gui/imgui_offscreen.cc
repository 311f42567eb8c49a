#include "render/gui/imgui_offscreen.h"

#include <filesystem>
#include <vector>

#include "render/gl_api.h"
#include "render/gui/imgui_gl_backend.h"
#include "render/osmesa_context.h"

namespace graspsim::render::gui {

namespace {

std::mutex& guiMutex() {
  static std::mutex m;
  return m;
}

// Latin-1, Greek (ε, μ, Δ), dashes, bullets, arrows, minus, √ ∞, ≤ ≥, circles and squares, check marks.
const ImWchar kGlyphRanges[] = {0x0020, 0x00FF, 0x0391, 0x03C9, 0x2012, 0x2026, 0x2190, 0x2193, 0x2212, 0x2212,
                                0x221A, 0x221E, 0x2264, 0x2265, 0x25A0, 0x25CF, 0x2713, 0x2717, 0};

// DejaVu (Debian's fonts-dejavu-core) is on nearly every Linux system; without it the built-in
// ProggyClean font (ASCII, 13 px) still gives readable, if plainer, reports.
const char* kFontDirs[] = {"/usr/share/fonts/truetype/dejavu", "/usr/share/fonts/dejavu",
                           "/usr/share/fonts/TTF"};

std::string findFont(const char* file) {
  for (const char* dir : kFontDirs) {
    const std::string path = std::string(dir) + "/" + file;
    if (std::filesystem::exists(path)) return path;
  }
  return "";
}

GuiFonts loadFonts(ImFontAtlas& atlas) {
  GuiFonts fonts;
  const std::string regular = findFont("DejaVuSans.ttf"), bold = findFont("DejaVuSans-Bold.ttf");
  ImFontConfig config;
  config.OversampleH = 2;
  config.OversampleV = 2;
  if (!regular.empty() && !bold.empty()) {
    fonts.regular = atlas.AddFontFromFileTTF(regular.c_str(), 15.0f, &config, kGlyphRanges);
    fonts.small = atlas.AddFontFromFileTTF(regular.c_str(), 12.5f, &config, kGlyphRanges);
    fonts.bold = atlas.AddFontFromFileTTF(bold.c_str(), 15.0f, &config, kGlyphRanges);
    fonts.title = atlas.AddFontFromFileTTF(bold.c_str(), 21.0f, &config, kGlyphRanges);
    fonts.unicode = fonts.regular && fonts.small && fonts.bold && fonts.title;
  }
  if (!fonts.unicode) {
    atlas.Clear();
    fonts = GuiFonts{};
    fonts.regular = fonts.small = fonts.bold = atlas.AddFontDefault();
    ImFontConfig big;
    big.SizePixels = 26.0f;  // ProggyClean doubled: crisp pixels, a readable title
    fonts.title = atlas.AddFontDefault(&big);
  }
  return fonts;
}

}  // namespace

// A GL context of one size with its ImGui renderer and baked fonts (the font texture is the
// renderer's first). Only touched with guiMutex() held.
struct GuiBackend {
  std::unique_ptr<OffscreenContext> context;
  std::unique_ptr<ImGuiGlRenderer> renderer;
  ImFontAtlas atlas;
  GuiFonts fonts;
  size_t kept_textures = 0;  // the fonts': textures from here on belong to one picture

  GuiBackend(int width, int height) : context(OffscreenContext::create(width, height)) {
    renderer = std::make_unique<ImGuiGlRenderer>();
    fonts = loadFonts(atlas);
    unsigned char* pixels = nullptr;
    int w = 0, h = 0;
    atlas.GetTexDataAsRGBA32(&pixels, &w, &h);
    atlas.SetTexID(renderer->uploadRgba(pixels, w, h));
    kept_textures = renderer->textureCount();
  }
  ~GuiBackend() {
    context->makeCurrent();  // the renderer's GL objects are this context's
    renderer.reset();
  }
};

namespace {

// The process's backend for width x height, made when none is kept or the size changed. Never
// destroyed at exit: Mesa's own exit handlers may already have run by then.
GuiBackend& backendFor(int width, int height) {
  static GuiBackend* kept = nullptr;
  if (kept && (kept->context->width() != width || kept->context->height() != height)) {
    delete kept;
    kept = nullptr;
  }
  if (!kept) kept = new GuiBackend(width, height);
  return *kept;
}

}  // namespace

void applyReportStyle(ImGuiStyle& style) {
  ImGui::StyleColorsLight(&style);
  style.WindowRounding = 0;
  style.WindowBorderSize = 1;
  style.WindowPadding = ImVec2(8, 6);
  style.WindowTitleAlign = ImVec2(0.0f, 0.5f);
  style.FramePadding = ImVec2(6, 3);
  style.ItemSpacing = ImVec2(6, 3);
  style.CellPadding = ImVec2(6, 2);
  style.AntiAliasedLines = true;
  style.AntiAliasedFill = true;
  ImVec4* c = style.Colors;
  c[ImGuiCol_WindowBg] = ImVec4(1, 1, 1, 1);
  c[ImGuiCol_Border] = ImVec4(0.70f, 0.72f, 0.76f, 1);
  c[ImGuiCol_Text] = ImVec4(0.10f, 0.11f, 0.13f, 1);
  c[ImGuiCol_TextDisabled] = ImVec4(0.45f, 0.47f, 0.50f, 1);
  // No window has focus off-screen; all title bars look alike.
  c[ImGuiCol_TitleBg] = c[ImGuiCol_TitleBgActive] = c[ImGuiCol_TitleBgCollapsed] = ImVec4(0.84f, 0.87f, 0.92f, 1);
  c[ImGuiCol_TableHeaderBg] = ImVec4(0.90f, 0.92f, 0.95f, 1);
  c[ImGuiCol_TableRowBgAlt] = ImVec4(0.96f, 0.97f, 0.98f, 1);
}

OffscreenGui::OffscreenGui(int width, int height) : lock_(guiMutex()), width_(width), height_(height) {
  backend_ = &backendFor(width, height);
  backend_->context->makeCurrent();
  imgui_ = ImGui::CreateContext(&backend_->atlas);
  ImGui::SetCurrentContext(imgui_);
  ImGuiIO& io = ImGui::GetIO();
  io.IniFilename = nullptr;  // nothing is saved between reports
  io.LogFilename = nullptr;
  io.DisplaySize = ImVec2(static_cast<float>(width), static_cast<float>(height));
  io.DeltaTime = 1.0f / 60.0f;
  io.BackendRendererName = "graspsim_osmesa_gl33";
  io.BackendFlags |= ImGuiBackendFlags_RendererHasVtxOffset;  // we draw with a base vertex
  io.FontDefault = backend_->fonts.regular;
  applyReportStyle(ImGui::GetStyle());
}

OffscreenGui::~OffscreenGui() {
  backend_->context->makeCurrent();
  backend_->renderer->dropTexturesFrom(backend_->kept_textures);
  ImGui::DestroyContext(imgui_);  // not the shared font atlas
}

const GuiFonts& OffscreenGui::fonts() const { return backend_->fonts; }

ImTextureID OffscreenGui::texture(const ImageRGB8& image) {
  backend_->context->makeCurrent();  // a Renderer may have made its own context current meanwhile
  return backend_->renderer->uploadRgb(image);
}

ImageRGB8 OffscreenGui::draw(const std::function<void()>& build, Rgb8 background) {
  backend_->context->makeCurrent();
  ImGui::SetCurrentContext(imgui_);
  for (int frame = 0; frame < 2; ++frame) {
    ImGui::NewFrame();
    build();
    ImGui::Render();
  }
  glBindFramebuffer(GL_FRAMEBUFFER, 0);
  glViewport(0, 0, width_, height_);
  glDisable(GL_SCISSOR_TEST);
  glClearColor(background.r / 255.0f, background.g / 255.0f, background.b / 255.0f, 1.0f);
  glClear(GL_COLOR_BUFFER_BIT);
  backend_->renderer->render(*ImGui::GetDrawData(), width_, height_);
  std::vector<std::uint8_t> rgba(static_cast<size_t>(width_) * height_ * 4);
  glPixelStorei(GL_PACK_ALIGNMENT, 1);
  glReadPixels(0, 0, width_, height_, GL_RGBA, GL_UNSIGNED_BYTE, rgba.data());
  gl::checkError("reading the report image");
  // GL's row 0 is the bottom one.
  ImageRGB8 out(width_, height_);
  for (int v = 0; v < height_; ++v) {
    const std::uint8_t* row = rgba.data() + static_cast<size_t>(height_ - 1 - v) * width_ * 4;
    for (int u = 0; u < width_; ++u) out.at(u, v) = {row[4 * u], row[4 * u + 1], row[4 * u + 2]};
  }
  return out;
}

}  // namespace graspsim::render::gui
