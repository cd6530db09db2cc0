#include "core/base/output_set.hpp"

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <atomic>
#include <cerrno>
#include <cstring>

#include "core/base/error.hpp"
#include "core/base/input_files.hpp"

namespace waymark::base {
namespace {

namespace fs = std::filesystem;

std::string reason() { return std::strerror(errno); }

// The file a write lands in: a symbolic link's target (followed to its end), else the path itself.
fs::path landing(const fs::path& p) {
  std::error_code ec;
  if (!fs::is_symlink(p, ec)) return p;
  fs::path at = p;
  for (int hops = 0; hops < 40 && fs::is_symlink(at, ec); ++hops) {
    const fs::path to = fs::read_symlink(at, ec);
    if (ec) break;
    at = to.is_absolute() ? to : at.parent_path() / to;
  }
  return at.lexically_normal();
}

// Unique per process and call: two threads exporting beside each other never share a temporary.
fs::path temporary_beside(const fs::path& target) {
  static std::atomic<unsigned> counter{0};
  return target.string() + ".tmp-" + std::to_string(::getpid()) + "-" + std::to_string(counter++);
}


[[noreturn]] void fail(const fs::path& path, const std::string& what) {
  throw Error(path.string() + ": " + what + "; the old file is untouched");
}

// The mode a replaced file keeps; a new file gets what the umask leaves of 0666, as any tool's.
void keep_mode(int fd, const fs::path& target) {
  struct stat st {};
  if (::stat(target.c_str(), &st) == 0) ::fchmod(fd, st.st_mode & 07777);
}

void flush_and_close(const fs::path& shown, int fd) {
  if (::fsync(fd) != 0) {
    const std::string why = reason();
    ::close(fd);
    fail(shown, "flush failed (" + why + ")");
  }
  if (::close(fd) != 0) fail(shown, "flush failed (" + reason() + ")");
}

}  // namespace

bool same_file(const fs::path& a, const fs::path& b) {
  std::error_code ec;
  if (fs::exists(a, ec) && fs::exists(b, ec)) return fs::equivalent(a, b, ec);
  return fs::weakly_canonical(landing(a), ec) == fs::weakly_canonical(landing(b), ec);
}

void check_outputs(const std::vector<OutputTarget>& targets) {
  for (size_t i = 0; i < targets.size(); ++i) {
    const auto& t = targets[i];
    if (t.folder) {
      std::error_code ec;
      if (fs::exists(t.path, ec) && !fs::is_directory(t.path, ec))
        throw Error(t.path.string() + ": " + t.role + " is a folder of files here, and this is not a folder "
                    "(nothing was written)");
      check_output_identity(t.path, t.in_place_ok);
    } else {
      check_output(landing(t.path), t.in_place_ok);
      if (landing(t.path) != t.path) check_output(t.path, t.in_place_ok);
    }
    for (size_t k = 0; k < i; ++k)
      if (same_file(t.path, targets[k].path))
        throw Error(t.path.string() + ": both " + targets[k].role + " and " + t.role +
                    " would be written to this one file; give them different names (nothing was written)");
  }
}

OutputSet::OutputSet(std::vector<OutputTarget> targets) : targets_(std::move(targets)) { check_outputs(targets_); }

OutputSet::~OutputSet() {
  if (committed_) return;
  std::error_code ec;
  for (const auto& s : staged_) fs::remove_all(s.temporary, ec);
}

const OutputTarget& OutputSet::declared(const fs::path& target, bool folder) const {
  for (const auto& t : targets_)
    if (t.path == target && t.folder == folder) return t;
  throw Error(target.string() + ": internal error: written but not declared as an output");
}

void OutputSet::put(const fs::path& target, const std::string& content) {
  declared(target, false);
  const fs::path land = landing(target), tmp = temporary_beside(land);
  // What a library staged for it first (and this rewrites) goes.
  for (auto it = staged_.begin(); it != staged_.end();)
    if (!it->folder && it->target == land) {
      std::error_code ec;
      fs::remove(it->temporary, ec);
      it = staged_.erase(it);
    } else {
      ++it;
    }
  const int fd = ::open(tmp.c_str(), O_WRONLY | O_CREAT | O_EXCL | O_CLOEXEC, 0666);
  if (fd < 0) throw Error(target.string() + ": cannot write (" + reason() + ")");
  staged_.push_back({land, tmp, false, false});
  keep_mode(fd, land);
  size_t done = 0;
  while (done < content.size()) {
    const ssize_t n = ::write(fd, content.data() + done, content.size() - done);
    if (n < 0) {
      if (errno == EINTR) continue;
      const std::string why = reason();
      ::close(fd);
      fail(target, "write failed (" + why + ")");
    }
    done += static_cast<size_t>(n);
  }
  flush_and_close(target, fd);
}

fs::path OutputSet::stage(const fs::path& target) {
  declared(target, false);
  const fs::path land = landing(target), tmp = temporary_beside(land);
  staged_.push_back({land, tmp, false, true});
  return tmp;
}

fs::path OutputSet::stage_folder(const fs::path& target) {
  declared(target, true);
  const fs::path tmp = temporary_beside(target);
  std::error_code ec;
  fs::create_directories(tmp, ec);
  if (ec) throw Error(target.string() + ": cannot make the folder (" + ec.message() + "); nothing was written");
  staged_.push_back({target, tmp, true, false});
  return tmp;
}

void OutputSet::commit() {
  // A library's file: there, not empty (a library that cannot write often says nothing), flushed.
  for (const auto& s : staged_) {
    if (!s.from_writer) continue;
    std::error_code ec;
    const auto size = fs::file_size(s.temporary, ec);
    if (ec) fail(s.target, "the export wrote nothing");
    if (size == 0) fail(s.target, "the export wrote an empty file (is the disk full?)");
    const int fd = ::open(s.temporary.c_str(), O_RDWR | O_CLOEXEC);
    if (fd < 0) fail(s.target, "cannot reopen what was written (" + reason() + ")");
    keep_mode(fd, s.target);
    flush_and_close(s.target, fd);
  }
  // Folders first, so that a file naming a folder's contents never lands before them.
  for (const auto& s : staged_) {
    if (!s.folder) continue;
    std::error_code ec;
    const fs::path old = temporary_beside(s.target);
    const bool had = fs::exists(s.target, ec);
    if (had) fs::rename(s.target, old, ec);
    if (!ec) fs::rename(s.temporary, s.target, ec);
    if (ec) {
      if (had) fs::rename(old, s.target, ec);
      throw Error(s.target.string() + ": cannot put the folder in place (" + ec.message() +
                  "); the old folder is untouched");
    }
    if (had) fs::remove_all(old, ec);
  }
  for (const auto& s : staged_) {
    if (s.folder) continue;
    if (::rename(s.temporary.c_str(), s.target.c_str()) != 0) fail(s.target, "rename failed (" + reason() + ")");
    note_written(s.target);
  }
  committed_ = true;
}

}  // namespace waymark::base
