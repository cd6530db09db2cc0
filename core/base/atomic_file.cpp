#include "core/base/atomic_file.hpp"

#include <fcntl.h>
#include <unistd.h>

#include <atomic>
#include <cerrno>
#include <cstring>

#include "core/base/error.hpp"
#include "core/base/input_files.hpp"

namespace waymark::base {
namespace {

namespace fs = std::filesystem;

// Unique per process and call: two threads exporting beside each other never share a temporary.
fs::path temporary_for(const fs::path& path) {
  static std::atomic<unsigned> counter{0};
  return path.string() + ".tmp-" + std::to_string(::getpid()) + "-" + std::to_string(counter++);
}

[[noreturn]] void fail(const fs::path& path, const fs::path& tmp, const std::string& what) {
  ::unlink(tmp.c_str());
  throw Error(path.string() + ": " + what + "; the old file is untouched");
}

std::string reason() { return std::strerror(errno); }

// Flushes `tmp` to disk and renames it over `path`; the descriptor is closed on every path.
void commit(const fs::path& path, const fs::path& tmp, int fd) {
  if (::fsync(fd) != 0) {
    const std::string why = reason();
    ::close(fd);
    fail(path, tmp, "flush failed (" + why + ")");
  }
  if (::close(fd) != 0) fail(path, tmp, "flush failed (" + reason() + ")");
  if (::rename(tmp.c_str(), path.c_str()) != 0) fail(path, tmp, "rename failed (" + reason() + ")");
}

}  // namespace

void write_file_atomic(const fs::path& path, const std::string& content) {
  check_output(path);
  const fs::path tmp = temporary_for(path);
  const int fd = ::open(tmp.c_str(), O_WRONLY | O_CREAT | O_TRUNC | O_CLOEXEC, 0644);
  if (fd < 0) throw Error(path.string() + ": cannot write (" + reason() + ")");
  size_t done = 0;
  while (done < content.size()) {
    const ssize_t n = ::write(fd, content.data() + done, content.size() - done);
    if (n < 0) {
      if (errno == EINTR) continue;
      const std::string why = reason();
      ::close(fd);
      fail(path, tmp, "write failed (" + why + ")");
    }
    done += static_cast<size_t>(n);
  }
  commit(path, tmp, fd);
}

void write_via_temporary(const fs::path& path, const std::function<void(const fs::path&)>& write) {
  check_output(path);
  const fs::path tmp = temporary_for(path);
  try {
    write(tmp);
  } catch (...) {
    ::unlink(tmp.c_str());
    throw;
  }
  std::error_code ec;
  const auto size = fs::file_size(tmp, ec);
  if (ec) fail(path, tmp, "the export wrote nothing");
  // A library that cannot write (a full disk) often says nothing and leaves an empty file.
  if (size == 0) fail(path, tmp, "the export wrote an empty file (is the disk full?)");
  const int fd = ::open(tmp.c_str(), O_RDONLY | O_CLOEXEC);
  if (fd < 0) fail(path, tmp, "cannot reopen what was written (" + reason() + ")");
  commit(path, tmp, fd);
}

}  // namespace waymark::base
