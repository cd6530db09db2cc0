#include "core/base/input_files.hpp"

#include <sys/stat.h>

#include <mutex>
#include <set>
#include <string>
#include <utility>

#include "core/base/error.hpp"

namespace waymark::base {
namespace {

using Identity = std::pair<dev_t, ino_t>;

struct Watch {
  std::mutex m;
  bool on = false;
  std::set<Identity> inputs, in_place, written;
};

Watch& watch() {
  static Watch w;
  return w;
}

bool identity(const std::filesystem::path& p, Identity& id, struct stat* st = nullptr) {
  struct stat s {};
  if (::stat(p.c_str(), &s) != 0) return false;
  id = {s.st_dev, s.st_ino};
  if (st) *st = s;
  return true;
}

// stdout when it is a regular file (a redirect to a file), else none.
bool stdout_identity(Identity& id) {
  struct stat s {};
  if (::fstat(1, &s) != 0 || !S_ISREG(s.st_mode)) return false;
  id = {s.st_dev, s.st_ino};
  return true;
}

std::string stdout_clash(const std::filesystem::path& out) {
  return out.string() + ": is also this command's stdout; one would overwrite the other (nothing was written)";
}

}  // namespace

void watch_inputs(bool on) {
  std::lock_guard lock(watch().m);
  watch().on = on;
  watch().inputs.clear();
  watch().in_place.clear();
  watch().written.clear();
}

void note_input(const std::filesystem::path& p) {
  auto& w = watch();
  std::lock_guard lock(w.m);
  Identity id, out;
  if (!w.on || !identity(p, id)) return;
  if (stdout_identity(out) && out == id)
    throw Error(p.string() + ": is also this command's stdout; what it prints would corrupt it (redirect the "
                "output to another file; nothing was written)");
  w.inputs.insert(id);
}

void note_written(const std::filesystem::path& p) {
  auto& w = watch();
  std::lock_guard lock(w.m);
  Identity id;
  if (w.on && identity(p, id)) w.written.insert(id);
}

void allow_in_place(const std::filesystem::path& p) {
  auto& w = watch();
  std::lock_guard lock(w.m);
  Identity id;
  if (identity(p, id)) w.in_place.insert(id);
}

void check_output(const std::filesystem::path& out, bool in_place_ok) {
  Identity id;
  struct stat st {};
  if (!identity(out, id, &st)) return;  // a new path
  if (!S_ISREG(st.st_mode)) {
    const char* what = S_ISDIR(st.st_mode)                          ? "a directory"
                       : S_ISFIFO(st.st_mode)                       ? "a FIFO"
                       : S_ISCHR(st.st_mode) || S_ISBLK(st.st_mode) ? "a device node"
                                                                    : "not a regular file";
    throw Error(out.string() + ": is " + std::string(what) +
                "; an output is written only to a regular file or a new path (nothing was written)");
  }
  check_output_identity(out, in_place_ok);
}

void check_not_stdout(const std::filesystem::path& out) {
  Identity id, so;
  if (identity(out, id) && stdout_identity(so) && so == id) throw Error(stdout_clash(out));
}

void check_output_identity(const std::filesystem::path& out, bool in_place_ok) {
  Identity id, so;
  if (!identity(out, id)) return;  // a new path
  auto& w = watch();
  std::lock_guard lock(w.m);
  if (!w.on) return;
  if (w.inputs.count(id) && !(in_place_ok && w.in_place.count(id)))
    throw Error(out.string() +
                ": is an input of this command; writing it would replace what was read (choose another output "
                "file; nothing was written)");
  if (stdout_identity(so) && so == id) throw Error(stdout_clash(out));
  if (w.written.count(id))
    throw Error(out.string() + ": was written already by this command; a second output to it would lose the "
                "first (give each output its own name)");
}

}  // namespace waymark::base
