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

}  // namespace

void register_export(CLI::App& app) {
  auto* sub =
      app.add_subcommand("export", "Write the configuration with computed results (landmarks, t_max, a_t, p_MC)");
  struct Options {
    std::string path, config_out;
    // Issue 8: installation plans; all logic in exports::export_plan.
    std::string format, out, family, paper = "A4";
    std::optional<double> marker_size, reflector_size;
    std::string units = "m", reflector_type = "flat", revision, author;
    int scale = 0, layer = 0, subtype = 1;
    bool fov = false, save_codes = false, excel = false, decimal_comma = false, reuse_codes = false;
    std::string node_name, map_frame = "map";
  };
  auto o = std::make_shared<Options>();
  sub->add_option("project", o->path, "Project file (.json)")->required();
  sub->add_option("--config", o->config_out, "Write the configuration (waymark_config 1) here; '-' for stdout");
  sub->add_option("--format", o->format,
                  "Installation plan: csv, json, svg, pdf, dxf, gltf, glb, nav350; printed tags: tags-pdf; a Gazebo "
                  "world: sdf; marker map for a localizer: apriltag-ros, apriltag-ros2, fiducial-slam (with -o)");
  sub->add_option("-o,--output", o->out, "Where --format writes; - for stdout (formats that write one file)");
  sub->add_option("--family", o->family,
                  "Marker code family, e.g. aruco_4x4_50, apriltag_36h11 (default, the same for every document: the "
                  "project's code table, else apriltag_36h11, which apriltag_ros and aruco_detect both read; for "
                  "more than 587 markers apriltag_standard41h12, then standard52h13)");
  sub->add_flag("--reuse-codes", o->reuse_codes,
                "apriltag-ros, apriltag-ros2, fiducial-slam: write a plan whose markers share codes (refused "
                "otherwise); only for a reader that tells markers apart by position");
  sub->add_option("--node-name", o->node_name,
                  "apriltag-ros2: the node the parameters are for, e.g. /apriltag/apriltag (default /**: every node)");
  sub->add_option("--map-frame", o->map_frame, "apriltag-ros2: the parent frame of the markers' static transforms")
      ->capture_default_str();
  sub->add_option("--marker-size", o->marker_size,
                  "The markers' side in metres, in every plan and marker map (default robot.marker_size)")
      ->check(CLI::Range(0.001, 10.0));
  sub->add_option("--units", o->units, "dxf: drawing units, m or mm ($INSUNITS); mm plots at 1:100 in CAD")
      ->check(CLI::IsMember({"m", "mm"}))
      ->capture_default_str();
  sub->add_flag("--excel", o->excel, "csv: a UTF-8 byte order mark and CRLF line ends, for Excel");
  sub->add_flag("--decimal-comma", o->decimal_comma,
                "csv: ';' between fields and decimal commas, as a German or French Excel reads (implies --excel)");
  sub->add_option("--reflector-type", o->reflector_type, "nav350: flat or cylindrical reflectors")
      ->check(CLI::IsMember({"flat", "cylindrical"}))
      ->capture_default_str();
  sub->add_option("--reflector-subtype", o->subtype, "nav350: the reflector subtype SOPAS lists (foil or mounting)")
      ->check(CLI::Range(0, 65535))
      ->capture_default_str();
  sub->add_option("--size,--reflector-size", o->reflector_size,
                  "nav350: a flat reflector's width or a cylinder's diameter, mm (default 80)")
      ->check(CLI::Range(10.0, 2000.0));
  sub->add_option("--layer", o->layer, "nav350: the layer the reflectors are stored in")
      ->check(CLI::Range(0, 255))
      ->capture_default_str();
  sub->add_option("--revision", o->revision, "svg/pdf: the revision in the title block (default the project's)");
  sub->add_option("--author", o->author, "svg/pdf: the author in the title block (default the project's)");
  sub->add_option("--paper", o->paper, "svg/pdf: A4 or A3 (landscape)")->capture_default_str();
  sub->add_option("--scale", o->scale,
                  "svg/pdf: 1:N; 0 picks the largest at which the site fits one sheet, or, where labels would collide "
                  "there, the largest at which none do (tiled)")
      ->check(CLI::Range(0, 1000000))
      ->capture_default_str();
  sub->add_flag("--fov", o->fov, "svg/pdf/dxf: draw the fields of view");
  sub->add_flag("--save-codes", o->save_codes, "Store the marker code table in the project file");
  add_command(app, sub, [o]() {
    const auto loaded = load_project_reporting(o->path);
    if (o->config_out.empty() == o->format.empty()) throw Error("export: give --config OUT.json or --format F -o OUT");
    if (!o->format.empty()) {
      if (o->out.empty()) throw Error("export: --format needs -o OUT");
      // "-o -": the one file to stdout, through a temporary (a format with companion files needs a path).
      const bool to_stdout = o->out == "-";
      if (to_stdout && exports::writes_companions(exports::parse_export_format(o->format)))
        throw Error("export: --format " + o->format +
                    " writes files beside the one named (nothing goes to stdout); give -o a path instead of -");
      std::optional<TemporaryOutput> tmp;
      if (to_stdout) tmp.emplace(o->format);
      jobs::ExportRequest r;
      r.format = o->format;
      r.out = to_stdout ? tmp->path : std::filesystem::path(o->out);
      r.project_file = o->path;
      r.family = o->family;
      r.marker_size = o->marker_size;
      r.paper = o->paper;
      r.scale = o->scale;
      r.fov = o->fov;
      r.millimetres = o->units == "mm";
      r.excel = o->excel;
      r.decimal_comma = o->decimal_comma;
      r.companions = !to_stdout;
      r.cylindrical = o->reflector_type == "cylindrical";
      r.reflector_size_mm = o->reflector_size;
      r.layer = o->layer;
      r.subtype = o->subtype;
      r.revision = o->revision;
      r.author = o->author;
      r.today = base::today_utc();
      r.reuse_codes = o->reuse_codes;
      r.node_name = o->node_name;
      r.map_frame = o->map_frame;
      const auto rep = jobs::run_export(loaded.project, r);  // its writes refuse the project (an input)
      for (const auto& n : rep.notes) std::cerr << "note: " << n << "\n";
      if (o->save_codes && rep.codes.changed) {
        auto p = loaded.project;
        installation::store_code_table(p, rep.codes);
        base::allow_in_place(o->path);  // --save-codes writes the project in place by design
        project::save_project(p, o->path);
      }
      if (to_stdout) {
        tmp->copy_to(std::cout);
        return exit_ok;
      }
      std::cout << "wrote " << o->out << "\n";
      for (const auto& c : rep.companions) std::cout << "wrote " << c.string() << "\n";
      return exit_ok;
    }
    const auto analysis = estimation::analyze(loaded.project);
    write_json_output(o->config_out,
                      exports::config_export_json(loaded.project, analysis, loaded.project.recorded_montecarlo()));
    return exit_ok;
  });
}

}  // namespace waymark::app
