#include "core/base/atomic_file.hpp"

#include "core/base/error.hpp"
#include "core/base/output_set.hpp"

namespace waymark::base {

void write_file_atomic(const std::filesystem::path& path, const std::string& content) {
  OutputSet out({{path, "the output"}});
  out.put(path, content);
  out.commit();
}

void write_via_temporary(const std::filesystem::path& path,
                         const std::function<void(const std::filesystem::path& temporary)>& write) {
  OutputSet out({{path, "the output"}});
  const auto tmp = out.stage(path);
  try {
    write(tmp);
  } catch (const Error& e) {
    // A writer names the file it was given; the user knows the output by its own name.
    const std::string what = e.what(), t = tmp.string();
    if (what.rfind(t, 0) == 0) throw Error(path.string() + what.substr(t.size()));
    throw;
  }
  out.commit();
}

}  // namespace waymark::base
