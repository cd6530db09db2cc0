#include "core/jobs/export.hpp"

#include "core/base/atomic_file.hpp"
#include "core/exports/config_export.hpp"
#include "core/imports/floorplan_files.hpp"
#include "core/installation/marker_codes.hpp"

namespace waymark::jobs {

exports::ExportOptions export_options(const project::Project& p, const ExportRequest& r) {
  exports::ExportOptions eo;
  const auto format = exports::parse_export_format(r.format);
  eo.sheet.paper = sheet::parse_paper(r.paper);
  eo.sheet.scale = r.scale;
  eo.sheet.fov = r.fov;
  // One family for every document of the plan (issue 46 point 3): a map whose reader cannot detect it is
  // refused there, naming the family that works for all.
  eo.sheet.installation.family = r.family.empty() ? installation::default_marker_family(p) : r.family;
  eo.sheet.installation.marker_size = r.marker_size;
  eo.localizer.reuse_codes = r.reuse_codes;
  eo.localizer.node_name = r.node_name;
  eo.localizer.map_frame = r.map_frame;
  eo.dxf.millimetres = r.millimetres;
  eo.csv.excel = r.excel || r.decimal_comma;
  eo.csv.decimal_comma = r.decimal_comma;
  eo.csv.notes_beside = r.companions;
  eo.localizer.launch_beside = r.companions;
  eo.nav350.type = r.cylindrical ? 2 : 1;
  if (r.reflector_size_mm) eo.nav350.size_mm = *r.reflector_size_mm;
  eo.nav350.layer = r.layer;
  eo.nav350.subtype = r.subtype;
  eo.sheet.revision = r.revision;
  eo.sheet.author = r.author;
  eo.sheet.date = p.sheet.date.empty() ? r.today : p.sheet.date;
  eo.sheet.montecarlo = r.montecarlo ? r.montecarlo : p.recorded_montecarlo();
  // Only the printed sheets draw a raster plan's pixels; the file is decoded for them alone.
  if (p.floorplan && !r.project_file.empty() &&
      (format == exports::ExportFormat::svg || format == exports::ExportFormat::pdf))
    eo.sheet.floorplan_picture = imports::floorplan_picture(*p.floorplan, r.project_file);
  return eo;
}

exports::ExportReport run_export(const project::Project& p, const ExportRequest& r) {
  if (r.format == "config") {
    exports::ExportReport rep;
    rep.path = r.out;
    const auto a = r.analysis ? *r.analysis : estimation::analyze(p);
    base::write_file_atomic(
        r.out, exports::config_export_json(p, a, r.montecarlo ? r.montecarlo : p.recorded_montecarlo()).dump(2) + "\n");
    return rep;
  }
  return exports::export_plan(p, exports::parse_export_format(r.format), r.out, export_options(p, r), r.analysis.get());
}

}  // namespace waymark::jobs
