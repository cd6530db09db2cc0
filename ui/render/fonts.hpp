#pragma once
// The scene's text font at print sizes: DejaVu Sans (fonts-dejavu-core) loaded at several sizes so that
// text is rasterised near its drawn size; ImGui's built-in font when no TTF is found.
#include <string>

struct ImFont;
struct ImFontAtlas;

namespace waymark::render {

// Adds the scene fonts to `atlas` (before the backend builds its texture). `scale` multiplies the sizes
// (high DPI). Returns where the font came from, e.g. "/usr/share/fonts/truetype/dejavu/DejaVuSans.ttf".
// Search order: $WAYMARK_FONT, the build's assets/fonts, <exe>/../share/waymark/fonts, the system.
std::string load_scene_fonts(ImFontAtlas* atlas, float scale = 1.0f);

// The font of the current ImGui context best suited to text `size_px` tall: the smallest loaded size
// at least that large (downscaling stays sharp), else the largest.
ImFont* pick_font(float size_px);

}  // namespace waymark::render
