// waymark export PROJECT --config OUT.json: the configuration with its computed results, for pipelines.
//        waymark export PROJECT --format csv|json|svg|pdf|tags-pdf|dxf|gltf|glb|sdf|nav350|... -o OUT: installation
//        plans (issue 8), printed tags, a simulation world, marker maps.
#include <unistd.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <memory>
#include <optional>

#include "app/commands.hpp"
#include "app/output.hpp"
#include "core/base/error.hpp"
#include "core/base/input_files.hpp"
#include "core/base/today.hpp"
#include "core/estimation/analysis.hpp"
#include "core/exports/config_export.hpp"
#include "core/installation/marker_codes.hpp"
#include "core/jobs/export.hpp"
#include "core/project/project_file.hpp"

namespace waymark::app {
namespace {

// A file of its own in the temporary directory, removed when done; its name keeps the format's extension,
// which some writers go by.
class TemporaryOutput {
 public:
  explicit TemporaryOutput(const std::string& format) {
    std::string stem = (std::filesystem::temp_directory_path() / "waymark-export-XXXXXX").string();
    const int fd = ::mkstemp(stem.data());
    if (fd < 0) throw Error("export: cannot create a temporary file for -o -");
    ::close(fd);
    std::filesystem::remove(stem);
    dir_ = stem;
    std::filesystem::create_directory(dir_);
    path = dir_ / ("out." + format);
  }
  ~TemporaryOutput() {
    std::error_code ec;
    std::filesystem::remove_all(dir_, ec);
  }
  TemporaryOutput(const TemporaryOutput&) = delete;
  TemporaryOutput& operator=(const TemporaryOutput&) = delete;
  void copy_to(std::ostream& out) const {
    std::ifstream in(path, std::ios::binary);
    out << in.rdbuf();
    out.flush();
    if (!out) throw Error("export: writing to stdout failed");
  }
  std::filesystem::path path;

 private:
  std::filesystem::path dir_;
};

struct ExportArgs {
  std::string path, config_out;
  // Issue 8: installation plans; all logic in exports::export_plan.
  std::string format, out, family, paper = "A4";
  std::optional<double> marker_size, reflector_size;
  std::string units = "m", reflector_type = "flat", revision, author;
  int scale = 0, layer = 0, subtype = 1;
  bool fov = false, save_codes = false, excel = false, decimal_comma = false, reuse_codes = false;
  std::string node_name, map_frame = "map";
};

// What to write, and the options every document and marker map shares.
void add_export_options(CLI::App* sub, ExportArgs& a) {
  sub->add_option("project", a.path, "Project file (.json)")->required();
  sub->add_option("--config", a.config_out, "Write the configuration (waymark_config 1) here; '-' for stdout");
  sub->add_option("--format", a.format,
                  "Installation plan: csv, json, svg, pdf, dxf, gltf, glb, nav350; printed tags: tags-pdf; a Gazebo "
                  "world: sdf; marker map for a localizer: apriltag-ros, apriltag-ros2, fiducial-slam (with -o)");
  sub->add_option("-o,--output", a.out, "Where --format writes; - for stdout (formats that write one file)");
  sub->add_option("--family", a.family,
                  "Marker code family, e.g. aruco_4x4_50, apriltag_36h11 (default, the same for every document: the "
                  "project's code table, else apriltag_36h11, which apriltag_ros and aruco_detect both read; for "
                  "more than 587 markers apriltag_standard41h12, then standard52h13)");
  sub->add_flag("--reuse-codes", a.reuse_codes,
                "apriltag-ros, apriltag-ros2, fiducial-slam: write a plan whose markers share codes (refused "
                "otherwise); only for a reader that tells markers apart by position");
  sub->add_option("--node-name", a.node_name,
                  "apriltag-ros2: the node the parameters are for, e.g. /apriltag/apriltag (default /**: every node)");
  sub->add_option("--map-frame", a.map_frame, "apriltag-ros2: the parent frame of the markers' static transforms")
      ->capture_default_str();
  sub->add_option("--marker-size", a.marker_size,
                  "The markers' side in metres, in every plan and marker map (default robot.marker_size)")
      ->check(CLI::Range(0.001, 10.0));
}

// The options of one format each (dxf, csv, nav350, svg/pdf), and --save-codes.
void add_export_format_options(CLI::App* sub, ExportArgs& a) {
  sub->add_option("--units", a.units, "dxf: drawing units, m or mm ($INSUNITS); mm plots at 1:100 in CAD")
      ->check(CLI::IsMember({"m", "mm"}))
      ->capture_default_str();
  sub->add_flag("--excel", a.excel, "csv: a UTF-8 byte order mark and CRLF line ends, for Excel");
  sub->add_flag("--decimal-comma", a.decimal_comma,
                "csv: ';' between fields and decimal commas, as a German or French Excel reads (implies --excel)");
  sub->add_option("--reflector-type", a.reflector_type, "nav350: flat or cylindrical reflectors")
      ->check(CLI::IsMember({"flat", "cylindrical"}))
      ->capture_default_str();
  sub->add_option("--reflector-subtype", a.subtype, "nav350: the reflector subtype SOPAS lists (foil or mounting)")
      ->check(CLI::Range(0, 65535))
      ->capture_default_str();
  sub->add_option("--size,--reflector-size", a.reflector_size,
                  "nav350: a flat reflector's width or a cylinder's diameter, mm (default 80)")
      ->check(CLI::Range(10.0, 2000.0));
  sub->add_option("--layer", a.layer, "nav350: the layer the reflectors are stored in")
      ->check(CLI::Range(0, 255))
      ->capture_default_str();
  sub->add_option("--revision", a.revision, "svg/pdf: the revision in the title block (default the project's)");
  sub->add_option("--author", a.author, "svg/pdf: the author in the title block (default the project's)");
  sub->add_option("--paper", a.paper, "svg/pdf: A4 or A3 (landscape)")->capture_default_str();
  sub->add_option("--scale", a.scale,
                  "svg/pdf: 1:N; 0 picks the largest at which the site fits one sheet, or, where labels would collide "
                  "there, the largest at which none do (tiled)")
      ->check(CLI::Range(0, 1000000))
      ->capture_default_str();
  sub->add_flag("--fov", a.fov, "svg/pdf/dxf: draw the fields of view");
  sub->add_flag("--save-codes", a.save_codes, "Store the marker code table in the project file");
}

jobs::ExportRequest export_request(const ExportArgs& a, const std::filesystem::path& out, bool to_stdout) {
  jobs::ExportRequest r;
  r.format = a.format;
  r.out = out;
  r.project_file = a.path;
  r.family = a.family;
  r.marker_size = a.marker_size;
  r.paper = a.paper;
  r.scale = a.scale;
  r.fov = a.fov;
  r.millimetres = a.units == "mm";
  r.excel = a.excel;
  r.decimal_comma = a.decimal_comma;
  r.companions = !to_stdout;
  r.cylindrical = a.reflector_type == "cylindrical";
  r.reflector_size_mm = a.reflector_size;
  r.layer = a.layer;
  r.subtype = a.subtype;
  r.revision = a.revision;
  r.author = a.author;
  r.today = base::today_utc();
  r.reuse_codes = a.reuse_codes;
  r.node_name = a.node_name;
  r.map_frame = a.map_frame;
  return r;
}

int export_format(const ExportArgs& a, const project::LoadResult& loaded) {
  if (a.out.empty()) throw Error("export: --format needs -o OUT");
  // "-o -": the one file to stdout, through a temporary (a format with companion files needs a path).
  const bool to_stdout = a.out == "-";
  if (to_stdout && exports::writes_companions(exports::parse_export_format(a.format)))
    throw Error("export: --format " + a.format +
                " writes files beside the one named (nothing goes to stdout); give -o a path instead of -");
  std::optional<TemporaryOutput> tmp;
  if (to_stdout) tmp.emplace(a.format);
  const auto r = export_request(a, to_stdout ? tmp->path : std::filesystem::path(a.out), to_stdout);
  const auto rep = jobs::run_export(loaded.project, r);  // its writes refuse the project (an input)
  for (const auto& n : rep.notes) std::cerr << "note: " << n << "\n";
  if (a.save_codes && rep.codes.changed) {
    auto p = loaded.project;
    installation::store_code_table(p, rep.codes);
    base::allow_in_place(a.path);  // --save-codes writes the project in place by design
    project::save_project(p, a.path);
  }
  if (to_stdout) {
    tmp->copy_to(std::cout);
    return exit_ok;
  }
  std::cout << "wrote " << a.out << "\n";
  for (const auto& c : rep.companions) std::cout << "wrote " << c.string() << "\n";
  return exit_ok;
}

int run_export(const ExportArgs& a) {
  const auto loaded = load_project_reporting(a.path);
  if (a.config_out.empty() == a.format.empty()) throw Error("export: give --config OUT.json or --format F -o OUT");
  if (!a.format.empty()) return export_format(a, loaded);
  const auto analysis = estimation::analyze(loaded.project);
  write_json_output(a.config_out,
                    exports::config_export_json(loaded.project, analysis, loaded.project.recorded_montecarlo()));
  return exit_ok;
}

}  // namespace

void register_export(CLI::App& app) {
  auto* sub =
      app.add_subcommand("export", "Write the configuration with computed results (landmarks, t_max, a_t, p_MC)");
  auto a = std::make_shared<ExportArgs>();
  add_export_options(sub, *a);
  add_export_format_options(sub, *a);
  add_command(app, sub, [a]() { return run_export(*a); });
}

}  // namespace waymark::app
