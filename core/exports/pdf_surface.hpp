#pragma once
// A PDF written through cairo: the surface created at the page size (pt), `draw` drawing every page (each
// ended by cairo_show_page), then finished; any cairo failure is a waymark::Error naming `tmp` and `what`.
#include <cairo.h>

#include <filesystem>
#include <functional>

namespace waymark::exports::detail {

void write_pdf(const std::filesystem::path& tmp, double width_pt, double height_pt, const char* what,
               const std::function<void(cairo_t*)>& draw);

}  // namespace waymark::exports::detail
