#include "core/exports/export_plan.hpp"

#include <algorithm>
#include <cctype>

#include "core/base/atomic_file.hpp"
#include "core/base/error.hpp"
#include "core/project/project_file.hpp"
#include "core/sheet/svg_sink.hpp"

namespace waymark::exports {
namespace {

// The ceiling the glTF draws: asked for, the project's or the floor plan's, the highest marker's, the
// profile's landmark height; none when nothing says (the caller draws 4 m and says so).
std::optional<double> ceiling_for(const project::Project& p, const ExportOptions& o) {
  if (o.ceiling_height) return o.ceiling_height;
  if (const auto c = installation::ceiling_of(p)) return c;
  double h = 0.0;
  for (const auto& l : p.landmarks)
    if (l.height) h = std::max(h, *l.height);
  if (h > 0) return h;
  return p.default_landmark_height();
}

}  // namespace

std::filesystem::path csv_notes_path(const std::filesystem::path& csv) {
  auto p = csv;
  return p.replace_filename(csv.stem().string() + "_notes.txt");
}

ExportFormat parse_export_format(const std::string& s) {
  std::string l = s;
  std::transform(l.begin(), l.end(), l.begin(), [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  std::string all;
  for (const auto& f : export_formats) {
    if (l == f.name) return f.format;
    all += (all.empty() ? "" : ", ") + std::string(f.name);
  }
  throw Error("unknown export format \"" + s + "\": use one of " + all);
}

namespace {

void write_csv(const installation::InstallationList& list, const std::filesystem::path& path, const ExportOptions& o,
               ExportReport& rep) {
  const auto notes = installation::installation_csv_notes(list);
  if (!o.csv.notes_beside) {
    base::write_file_atomic(path, installation::installation_csv(list, o.csv));
    rep.notes.insert(rep.notes.end(), notes.begin(), notes.end());
    return;
  }
  const auto beside = csv_notes_path(path);
  base::OutputSet out({{path, "-o"}, {beside, "the list's notes"}});
  std::string text = "Waymark installation list " + path.filename().string() + ": what its columns mean\n";
  for (const auto& n : notes) text += n + "\n";
  out.put(path, installation::installation_csv(list, o.csv));
  out.put(beside, text);
  out.commit();
  rep.companions.push_back(beside);
}

void write_localizer(const project::Project& p, const installation::InstallationList& list, ExportFormat f,
                     const std::filesystem::path& path, const ExportOptions& o, ExportReport& rep) {
  // Every file and every refusal first, then all files at once.
  const auto files = localizer_files(p, list, f, o.localizer, path);
  const auto n = localizer_notes(list, f, o.localizer);
  std::vector<base::OutputTarget> targets{{path, "-o"}};
  for (size_t k = 1; k < files.size(); ++k) targets.push_back({files[k].path, "its companion file"});
  base::OutputSet out(targets);
  for (const auto& file : files) out.put(file.path, file.text);
  out.commit();
  for (size_t k = 1; k < files.size(); ++k) rep.companions.push_back(files[k].path);
  rep.notes.insert(rep.notes.end(), n.begin(), n.end());
}

// The plan sheet as SVG or PDF; its notes replace the report's.
void write_sheet(const project::Project& p, ExportFormat f, const std::filesystem::path& path, const ExportOptions& o,
                 const estimation::ProjectAnalysis* analysis, ExportReport& rep) {
  estimation::ProjectAnalysis own;
  if (!analysis) {
    own = estimation::analyze(p);
    analysis = &own;
  }
  const sheet::Sheet sheet = sheet::build_sheet(p, analysis, o.sheet);
  rep.notes = sheet.notes;
  if (f == ExportFormat::svg && sheet.pages.size() > 1)
    rep.notes.push_back("an SVG holds sheet 1 of " + std::to_string(sheet.pages.size()) +
                        (sheet.tiles > 0 ? " (the overview)" : "") + "; the PDF holds every sheet");
  if (sheet.fails) rep.notes.push_back("the plan carries a FAILS banner: its guarantee or Monte Carlo check fails");
  if (f == ExportFormat::svg)
    base::write_file_atomic(path, sheet::sheet_svg(sheet));
  else
    base::write_via_temporary(path, [&](const auto& tmp) { detail::write_plan_pdf(sheet, tmp); });
}

void write_sdf(const project::Project& p, const installation::InstallationList& list, const std::filesystem::path& path,
               const ExportOptions& o, ExportReport& rep) {
  const auto ceiling = ceiling_for(p, o);
  const bool textures = detail::sdf_has_textures(list);
  const auto folder = detail::sdf_texture_folder(path);
  std::vector<base::OutputTarget> targets{{path, "-o"}};
  if (textures) targets.push_back({folder, "the textures' folder", true});
  base::OutputSet out(targets);
  const auto staged = textures ? out.stage_folder(folder) : std::filesystem::path();
  out.put(path, detail::sdf_world(p, list, ceiling.value_or(4.0), staged, path, rep.notes));
  out.commit();
  if (textures) rep.companions.push_back(folder);
  if (!ceiling) rep.notes.push_back("no ceiling height known: full-height walls drawn 4 m high");
}

void write_gltf(const project::Project& p, const installation::InstallationList& list, ExportFormat f,
                const std::filesystem::path& path, const ExportOptions& o, ExportReport& rep) {
  const auto ceiling = ceiling_for(p, o);
  const bool binary = f == ExportFormat::glb;
  std::vector<base::OutputTarget> targets{{path, "-o"}};
  if (!binary) targets.push_back({detail::gltf_buffer_path(path), "the glTF's buffer"});
  base::OutputSet out(targets);
  detail::write_plan_gltf(p, list, ceiling.value_or(4.0), binary, out, path);
  out.commit();
  if (!binary) rep.companions.push_back(targets[1].path);
  if (!ceiling)
    rep.notes.push_back("the project gives no ceiling height: the ceiling is drawn at 4 m (set ceiling_height)");
}

}  // namespace

ExportReport export_plan(const project::Project& p, ExportFormat f, const std::filesystem::path& path,
                         const ExportOptions& o, const estimation::ProjectAnalysis* analysis) {
  ExportReport rep;
  rep.path = path;
  installation::InstallationOptions io = o.sheet.installation;
  if (f == ExportFormat::nav350) io.family = "";  // reflectors carry no code
  const installation::InstallationList list = installation::installation_list(p, io);
  rep.codes = list.codes;
  if (list.codes.reused) rep.notes.push_back("marker codes: " + installation::code_rule(list.codes));
  switch (f) {
    case ExportFormat::csv: write_csv(list, path, o, rep); break;
    case ExportFormat::json:
      base::write_file_atomic(path, installation::installation_json(p, list).dump(2) + "\n");
      break;
    case ExportFormat::nav350: {
      base::write_file_atomic(path, detail::nav350_layout(list, o.nav350));
      const auto n = detail::nav350_notes(p, list);
      rep.notes.insert(rep.notes.end(), n.begin(), n.end());
      break;
    }
    case ExportFormat::apriltag_ros:
    case ExportFormat::apriltag_ros2:
    case ExportFormat::fiducial_slam: write_localizer(p, list, f, path, o, rep); break;
    case ExportFormat::svg:
    case ExportFormat::pdf: write_sheet(p, f, path, o, analysis, rep); break;
    case ExportFormat::tags_pdf:
      base::write_via_temporary(
          path, [&](const auto& tmp) { detail::write_tags_pdf(p, list, o.sheet.paper, tmp, rep.notes); });
      break;
    case ExportFormat::dxf: {
      base::OutputSet out({{path, "-o"}});
      DxfOptions d = o.dxf;
      d.fov = d.fov || o.sheet.fov;
      out.put(path, detail::plan_dxf(p, list, d, out.stage(path), path));
      out.commit();
      break;
    }
    case ExportFormat::sdf: write_sdf(p, list, path, o, rep); break;
    case ExportFormat::gltf:
    case ExportFormat::glb: write_gltf(p, list, f, path, o, rep); break;
  }
  return rep;
}

}  // namespace waymark::exports
