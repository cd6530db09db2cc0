#pragma once
// Text wrapped at spaces only, a number kept with its unit (issue 47: ImGui's own wrapping broke "0.500 m" into
// "0." / "500 m", since it breaks after a full stop).
#include <imgui.h>

#include <functional>
#include <string>
#include <string_view>
#include <vector>

namespace waymark::panels {

// The lines of `text` within `width` as `measure` sizes them: broken at spaces, never between a number and the
// unit after it (m, s, %, deg, x, m/s, m^2, ...); a word wider than the width stands on a line of its own.
std::vector<std::string> wrap_at_spaces(std::string_view text, float width,
                                        const std::function<float(std::string_view)>& measure);

// Draws `text` so wrapped in the window's remaining width, in `colour`; returns the width of its last line (so
// that a button can go beside it where it fits).
float wrapped_text(const ImVec4& colour, const std::string& text);

}  // namespace waymark::panels
