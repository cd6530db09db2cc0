// Every installation format read back by an independent reader from Debian's packages, as a CAD user,
// a printer or a spreadsheet would (issue 17): ezdxf for DXF (python3-ezdxf), qpdf and poppler for PDF,
// librsvg for SVG, Python's csv for the list. A test whose reader is missing is skipped with its package
// named; `packaging/setup.sh test` installs them all.
#include <gtest/gtest.h>

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>

#include "cli/cli_run.hpp"
#include "core/installation/installation_list.hpp"
#include "core/installation/marker_codes.hpp"
#include "core/project/project_file.hpp"

using namespace waymark;
using test_cli::example;
using test_cli::have;
using test_cli::python;
using test_cli::run_waymark;
using test_cli::scratch;
using test_cli::shell;
using test_cli::slurp;

namespace {

installation::InstallationList list_of(const project::Project& p) {
  installation::InstallationOptions o;
  o.family = installation::default_marker_family(p);
  return installation::installation_list(p, o);
}

// A text the Python readers print as "h" and its UTF-8 bytes in hex (so that an empty or spaced label stays
// one word), back to the bytes.
std::string from_hex(const std::string& h) {
  std::string s;
  for (size_t k = 1; k + 1 < h.size(); k += 2) s += static_cast<char>(std::stoi(h.substr(k, 2), nullptr, 16));
  return s;
}

}  // namespace

TEST(ExportReaders, DxfThroughEzdxf) {
  if (shell(python + " -c 'import ezdxf'").first != 0) GTEST_SKIP() << "python3-ezdxf is not installed";
  auto p = project::load_project(example("warehouse-60x40.json")).project;
  const auto list = list_of(p);
  for (const std::string units : {"m", "mm"}) {
    const auto dxf = scratch("plan-" + units + ".dxf");
    ASSERT_EQ(run_waymark("export " + example("warehouse-60x40.json") + " --format dxf --units " + units + " -o " +
                          dxf.string())
                  .rc,
              0);
    const auto [rc, out] = shell(python + " " + WAYMARK_SOURCE_DIR + "/tests/readers/check_dxf.py " + dxf.string());
    ASSERT_EQ(rc, 0) << out;
    const double k = units == "mm" ? 1000.0 : 1.0;
    std::istringstream in(out);
    std::map<int, std::vector<std::string>> markers;
    double ext[4] = {}, view[3] = {};
    for (std::string line; std::getline(in, line);) {
      std::istringstream f(line);
      std::string key;
      f >> key;
      if (key == "errors" || key == "fixes") {
        int n = -1;
        f >> n;
        EXPECT_EQ(n, 0) << "ezdxf's audit: " << key;
      } else if (key == "insunits") {
        int u = 0;
        f >> u;
        EXPECT_EQ(u, units == "mm" ? 4 : 6);
      } else if (key == "extmin") {
        f >> ext[0] >> ext[1];
      } else if (key == "extmax") {
        f >> ext[2] >> ext[3];
      } else if (key == "view") {
        f >> view[0] >> view[1] >> view[2];
      } else if (key == "block") {
        std::string b;
        f >> b;
        EXPECT_EQ(b, "True");
      } else if (key == "marker") {
        std::vector<std::string> v;
        std::istringstream fields(line.substr(line.find('\t') + 1));
        for (std::string w; std::getline(fields, w, '\t');) v.push_back(w);
        ASSERT_EQ(v.size(), 10u) << line;
        markers[std::stoi(v[0])] = v;
      }
    }
    // The extents hold the hall and the view looks at it, whole.
    EXPECT_LE(ext[0], k * p.bounds[0] + 1e-6);
    EXPECT_GE(ext[2], k * p.bounds[2] - 1e-6);
    EXPECT_NEAR(view[0], 0.5 * (ext[0] + ext[2]), 1e-6);
    EXPECT_NEAR(view[1], 0.5 * (ext[1] + ext[3]), 1e-6);
    EXPECT_GE(view[2], ext[3] - ext[1]);
    ASSERT_EQ(markers.size(), list.rows.size());
    for (const auto& r : list.rows) {
      const auto& m = markers.at(r.number);
      EXPECT_EQ(m[1], std::to_string(r.code));
      EXPECT_EQ(m[2], r.id);
      EXPECT_NEAR(std::stod(m[3]), k * r.x, 1e-6 * k);
      EXPECT_NEAR(std::stod(m[4]), k * r.y, 1e-6 * k);
      EXPECT_EQ(m[9], list.family);
    }
  }
}

TEST(ExportReaders, PdfThroughQpdfAndPoppler) {
  if (!have("qpdf") || !have("pdftotext")) GTEST_SKIP() << "qpdf or poppler-utils is not installed";
  const auto p = project::load_project(example("t5-pick-place-range.json")).project;
  const auto list = list_of(p);
  const auto pdf = scratch("plan.pdf");
  ASSERT_EQ(run_waymark("export " + example("t5-pick-place-range.json") +
                        " --format pdf --revision B --author 'J. Ng' -o " + pdf.string())
                .rc,
            0);
  const auto [qrc, qout] = shell("qpdf --check " + pdf.string());
  EXPECT_EQ(qrc, 0) << qout;
  EXPECT_NE(qout.find("No syntax or stream encoding errors"), std::string::npos) << qout;
  const auto [rc, text] = shell("pdftotext -layout " + pdf.string() + " -");
  ASSERT_EQ(rc, 0);
  for (const auto& r : list.rows)
    EXPECT_NE(text.find(std::to_string(r.number) + " #" + std::to_string(r.code)), std::string::npos) << r.number;
  for (const char* s : {"Legend", "x (m)", "y (m)", "Revision B", "Drawn by J. Ng", "Sheet 1 of 1", "deposit zone"})
    EXPECT_NE(text.find(s), std::string::npos) << s << "\n" << text;
  // At 1:50 the hall is tiled: every sheet numbered, and the marker labels all come through somewhere.
  const auto tiled = scratch("tiled.pdf");
  ASSERT_EQ(
      run_waymark("export " + example("t5-pick-place-range.json") + " --format pdf --scale 50 -o " + tiled.string()).rc,
      0);
  const auto [prc, info] = shell("pdfinfo " + tiled.string());
  const auto at = info.find("Pages:");
  ASSERT_NE(at, std::string::npos);
  const int pages = std::stoi(info.substr(at + 6));
  EXPECT_GE(pages, 3);
  const auto [trc, all] = shell("pdftotext -layout " + tiled.string() + " -");
  for (int i = 1; i <= pages; ++i)
    EXPECT_NE(all.find("Sheet " + std::to_string(i) + " of " + std::to_string(pages)), std::string::npos) << i;
  for (const auto& r : list.rows)
    EXPECT_NE(all.find(std::to_string(r.number) + " #" + std::to_string(r.code)), std::string::npos) << r.number;
}

TEST(ExportReaders, SvgThroughLibrsvg) {
  if (!have("rsvg-convert")) GTEST_SKIP() << "librsvg2-bin is not installed";
  const auto svg = scratch("plan.svg"), png = scratch("plan.png");
  ASSERT_EQ(run_waymark("export " + example("t1-figure-eight-range.json") + " --format svg -o " + svg.string()).rc, 0);
  const auto [rc, out] = shell("rsvg-convert " + svg.string() + " -o " + png.string());
  EXPECT_EQ(rc, 0) << out;
  EXPECT_GT(slurp(png).size(), 10000u);
}

// Issue 46 point 5: the DXF names its code page, so ezdxf and AutoCAD read a German label as written, and
// a label in a script the page lacks (Chinese) as \U+XXXX escapes, which ezdxf's recover reader and its
// decode_dxf_unicode turn back into the label; quotes and a backslash before "U+" survive too.
TEST(ExportReaders, DxfLabelsInAnyLanguageThroughEzdxf) {
  if (shell(python + " -c 'import ezdxf'").first != 0) GTEST_SKIP() << "python3-ezdxf is not installed";
  auto p = project::load_project(example("t2-square-range.json")).project;
  const std::vector<std::string> labels = {"S\xC3\xA4ule 3", "\xE4\xB8\xAD\xE5\xA4\xAE\xE9\x80\x9A\xE9\x81\x93 7",
                                           "Tor \"Nord\" 2", "C:\\U+0041", "\xE2\x82\xAC 5"};
  ASSERT_GE(p.landmarks.size(), labels.size());
  for (size_t k = 0; k < labels.size(); ++k) p.landmarks[k].label = labels[k];
  const auto project_file = scratch("labels.json");
  project::save_project(p, project_file);
  const auto dxf = scratch("labels.dxf");
  ASSERT_EQ(run_waymark("export " + project_file.string() + " --format dxf -o " + dxf.string()).rc, 0);
  const std::string script =
      "import sys, ezdxf, ezdxf.recover\n"
      "plain = ezdxf.readfile(sys.argv[1])\n"
      "print('encoding', plain.encoding)\n"
      "recovered, auditor = ezdxf.recover.readfile(sys.argv[1])\n"
      "for how, doc in (('plain', plain), ('recover', recovered)):\n"
      "    for insert in doc.modelspace().query('INSERT[name==\"MARKER\"]'):\n"
      "        a = {t.dxf.tag: t.dxf.text for t in insert.attribs}\n"
      "        label = a.get('LABEL', '')\n"
      "        if how == 'plain':\n"
      "            label = ezdxf.decode_dxf_unicode(label)\n"
      "        print(how, a['NAME'], 'h' + label.encode('utf-8').hex())\n";
  const auto py = scratch("labels.py");
  std::ofstream(py) << script;
  const auto [rc, out] = shell(python + " " + py.string() + " " + dxf.string());
  ASSERT_EQ(rc, 0) << out;
  EXPECT_NE(out.find("encoding cp1252"), std::string::npos) << out;
  std::map<std::string, std::map<std::string, std::string>> read;  // how -> id -> label
  std::istringstream in(out);
  for (std::string how, id, hex; in >> how;) {
    if (how == "encoding") {
      in >> id;
      continue;
    }
    in >> id >> hex;
    read[how][id] = from_hex(hex);
  }
  for (const std::string how : {"plain", "recover"})
    for (const auto& l : p.landmarks) EXPECT_EQ(read[how][l.id], l.label) << how << " " << l.id;
  // The German label is in the code page itself: a reader that decodes no escape reads it too.
  const std::string text = slurp(dxf);
  EXPECT_NE(text.find("S\xE4ule 3"), std::string::npos);
  EXPECT_NE(text.find("\\U+4E2D\\U+592E"), std::string::npos);
}

// Issue 46 point 6: the header is the first line, so Python's DictReader and pandas read the list as they
// read any CSV (nothing skipped, nothing told), a label with the delimiter in it included; the notes are
// in the companion STEM_notes.txt.
TEST(ExportReaders, CsvThroughPythonAndPandas) {
  if (!have(python)) GTEST_SKIP() << "python3 is not installed";
  auto p = project::load_project(example("t2-square-range.json")).project;
  p.landmarks[0].label = "S\xC3\xA4ule 3; Halle \"2\"";
  const auto project_file = scratch("labelled.json");
  project::save_project(p, project_file);
  const auto list = list_of(p);
  const bool pandas = shell(python + " -c 'import pandas'").first == 0;
  for (const std::string flags : {"", "--excel", "--decimal-comma"}) {
    const auto csv = scratch("list.csv");
    const auto notes = scratch("list_notes.txt");
    std::filesystem::remove(notes);
    ASSERT_EQ(run_waymark("export " + project_file.string() + " --format csv " + flags + " -o " + csv.string()).rc, 0);
    // What a spreadsheet user's script does: utf-8-sig drops Excel's byte order mark, and nothing else.
    const std::string script =
        "import csv,sys\n"
        "dc = sys.argv[2] == '--decimal-comma'\n"
        "d = ';' if dc else ','\n"
        "def show(n, c, x, y, label):\n"
        "    print(sys.argv[3], n, c, str(x).replace(',', '.'), str(y).replace(',', '.'), 'h' + label.encode().hex())\n"
        "if sys.argv[3] == 'csv':\n"
        "    for r in csv.DictReader(open(sys.argv[1], encoding='utf-8-sig', newline=''), delimiter=d):\n"
        "        show(r['number'], r['code'], r['x_m'], r['y_m'], r['label'])\n"
        "else:\n"
        "    import pandas\n"
        "    f = pandas.read_csv(sys.argv[1], sep=d, decimal=',' if dc else '.', encoding='utf-8-sig',\n"
        "                        keep_default_na=False)\n"
        "    for _, r in f.iterrows():\n"
        "        show(int(r['number']), int(r['code']), float(r['x_m']), float(r['y_m']), str(r['label']))\n";
    const auto py = scratch("read.py");
    std::ofstream(py) << script;
    for (const std::string reader : {"csv", "pandas"}) {
      if (reader == "pandas" && !pandas) {
        ADD_FAILURE() << "python3-pandas is not installed (packaging/setup.sh test installs it)";
        continue;
      }
      const auto [rc, out] = shell(python + " " + py.string() + " " + csv.string() + " '" + flags + "' " + reader);
      ASSERT_EQ(rc, 0) << out;
      std::istringstream in(out);
      for (const auto& r : list.rows) {
        std::string who, hex;
        int number = 0, code = 0;
        double x = 0, y = 0;
        ASSERT_TRUE(in >> who >> number >> code >> x >> y >> hex) << reader << " " << flags << "\n" << out;
        EXPECT_EQ(number, r.number) << reader << " " << flags;
        EXPECT_EQ(code, r.code) << reader << " " << flags;
        EXPECT_NEAR(x, r.x, 5e-4) << reader << " " << flags;
        EXPECT_NEAR(y, r.y, 5e-4) << reader << " " << flags;
        EXPECT_EQ(from_hex(hex), r.label) << reader << " " << flags;
      }
      std::string extra;
      EXPECT_FALSE(in >> extra) << reader << " reads rows that are no marker: " << extra;
    }
    const std::string text = slurp(csv);
    EXPECT_EQ(text.substr(0, flags.empty() ? 6 : 9), (flags.empty() ? "" : "\xEF\xBB\xBF") + std::string("number"));
    ASSERT_TRUE(std::filesystem::exists(notes)) << flags;
    EXPECT_NE(slurp(notes).find("reference points: A at x"), std::string::npos) << slurp(notes);
  }
}

// The as-built check's exit statuses, one per identity problem (asbuilt --help states them).
TEST(ExportReaders, AsBuiltExitStatusesNameTheProblem) {
  const auto p = project::load_project(example("t4-sweep-range-bearing.json")).project;
  const auto list = list_of(p);
  auto survey = [&](auto edit) {
    std::vector<std::vector<std::string>> rows;
    for (const auto& r : list.rows)
      rows.push_back({r.id, std::to_string(r.code), std::to_string(r.x), std::to_string(r.y)});
    edit(rows);
    std::string s = "marker_id,code,x_m,y_m\n";
    for (const auto& r : rows) s += r[0] + "," + r[1] + "," + r[2] + "," + r[3] + "\n";
    const auto f = scratch("survey.csv");
    std::ofstream(f) << s;
    return run_waymark("asbuilt " + example("t4-sweep-range-bearing.json") + " " + f.string());
  };
  EXPECT_EQ(survey([](auto&) {}).rc, 0);
  const auto swapped = survey([](auto& rows) { std::swap(rows[0][1], rows[1][1]); });
  EXPECT_EQ(swapped.rc, 6) << swapped.out;
  EXPECT_NE(swapped.out.find("SWAPPED with " + list.rows[1].id), std::string::npos) << swapped.out;
  const auto dup = survey([](auto& rows) { rows.push_back({"", rows[0][1], "1.0", "1.0"}); });
  EXPECT_EQ(dup.rc, 7) << dup.out;
  EXPECT_NE(dup.out.find("DUPLICATE"), std::string::npos) << dup.out;
  EXPECT_NE(dup.out.find("STRAY"), std::string::npos) << dup.out;
  // Marker 1 surveyed without its code, and a marker not in the plan that carries that code.
  const auto planned_code = survey([](auto& rows) {
    rows.push_back({"", rows[0][1], "2.0", "2.0"});
    rows[0][1] = "";
  });
  EXPECT_EQ(planned_code.rc, 8) << planned_code.out;
  EXPECT_NE(planned_code.out.find("STRAY at 2.000, 2.000 carries code " + std::to_string(list.rows[0].code) +
                                  ", planned for " + list.rows[0].id),
            std::string::npos)
      << planned_code.out;
  const auto stray = survey([](auto& rows) {
    rows[0][0] = "X9";  // the crew wrote a wrong id on marker 1's row; its code finds it
  });
  EXPECT_EQ(stray.rc, 0) << stray.out;
  EXPECT_NE(stray.out.find("found by its code"), std::string::npos) << stray.out;
}

// A DXF's layers listed with their entity counts (no -o needed), and -o required for an import.
TEST(ExportReaders, ImportListsTheLayersOfADxf) {
  const auto dxf = scratch("plan.dxf");
  ASSERT_EQ(run_waymark("export " + example("t5-pick-place-range.json") + " --format dxf -o " + dxf.string()).rc, 0);
  const auto p = project::load_project(example("t5-pick-place-range.json")).project;
  const auto r =
      run_waymark("import-floorplan " + example("t5-pick-place-range.json") + " " + dxf.string() + " --list-layers");
  EXPECT_EQ(r.rc, 0) << r.err;
  EXPECT_NE(r.out.find("MARKERS\t" + std::to_string(p.landmarks.size()) + "\n"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("FLOORPLAN\t1\n"), std::string::npos) << r.out;
  EXPECT_EQ(run_waymark("import-floorplan " + example("t5-pick-place-range.json") + " " + dxf.string()).rc, 2);
  // A truncated drawing is not listed as if it were whole.
  const std::string text = slurp(dxf);
  const auto cut = scratch("cut.dxf");
  std::ofstream(cut) << text.substr(0, text.size() / 2);
  const auto t =
      run_waymark("import-floorplan " + example("t5-pick-place-range.json") + " " + cut.string() + " --list-layers");
  EXPECT_EQ(t.rc, 1);
  EXPECT_NE(t.err.find("the DXF is truncated"), std::string::npos) << t.err;
}
