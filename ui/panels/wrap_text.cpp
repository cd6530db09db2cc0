#include "ui/panels/wrap_text.hpp"

#include <algorithm>
#include <cctype>

namespace waymark::panels {
namespace {

bool is_unit(std::string_view w) {
  // A unit may end a clause: "0.50 m," or "3 s)".
  while (!w.empty() && (w.back() == ',' || w.back() == ';' || w.back() == ')' || w.back() == ']' || w.back() == '.'))
    w.remove_suffix(1);
  static const std::string_view units[] = {"m", "s", "%", "deg", "x", "m/s", "m^2", "m²", "mm", "cm", "km", "ms", "rad"};
  return std::find(std::begin(units), std::end(units), w) != std::end(units);
}

bool ends_with_digit(std::string_view w) { return !w.empty() && std::isdigit(static_cast<unsigned char>(w.back())); }

}  // namespace

std::vector<std::string> wrap_at_spaces(std::string_view text, float width,
                                        const std::function<float(std::string_view)>& measure) {
  // Words, with a number's unit joined to it.
  std::vector<std::string> words;
  size_t i = 0;
  while (i < text.size()) {
    while (i < text.size() && text[i] == ' ') ++i;
    size_t j = i;
    while (j < text.size() && text[j] != ' ') ++j;
    if (j > i) {
      const std::string_view w = text.substr(i, j - i);
      if (!words.empty() && is_unit(w) && ends_with_digit(words.back()))
        words.back() += " " + std::string(w);
      else
        words.emplace_back(w);
    }
    i = j;
  }
  std::vector<std::string> lines;
  std::string line;
  for (const auto& w : words) {
    const std::string candidate = line.empty() ? w : line + " " + w;
    if (!line.empty() && measure(candidate) > width) {
      lines.push_back(line);
      line = w;
    } else {
      line = candidate;
    }
  }
  if (!line.empty() || lines.empty()) lines.push_back(line);
  return lines;
}

float wrapped_text(const ImVec4& colour, const std::string& text) {
  const float width = std::max(ImGui::GetContentRegionAvail().x, 40.0f);
  const auto lines =
      wrap_at_spaces(text, width, [](std::string_view s) { return ImGui::CalcTextSize(s.data(), s.data() + s.size()).x; });
  ImGui::PushStyleColor(ImGuiCol_Text, colour);
  for (const auto& l : lines) ImGui::TextUnformatted(l.c_str(), l.c_str() + l.size());
  ImGui::PopStyleColor();
  const auto& last = lines.back();
  return ImGui::CalcTextSize(last.c_str(), last.c_str() + last.size()).x;
}

}  // namespace waymark::panels
