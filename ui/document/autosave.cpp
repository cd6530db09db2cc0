#include "ui/document/autosave.hpp"

#include <ctime>
#include <fstream>

#include "core/base/atomic_file.hpp"
#include "core/base/json_reader.hpp"
#include "core/project/project_file.hpp"
#include "ui/document/settings.hpp"

namespace waymark::document {

std::filesystem::path default_recovery_path() { return config_directory() / "recovery.json"; }

bool Autosave::tick(double now_s, const Document& doc) {
  if (last_write_s_ < 0) last_write_s_ = now_s;  // the first interval starts with the session
  if (!doc.dirty() || doc.revision() == written_revision_ || now_s - last_write_s_ < interval_s_) return false;
  last_write_s_ = now_s;
  written_revision_ = doc.revision();
  try {
    char stamp[32] = {};
    const std::time_t t = std::time(nullptr);
    std::tm tm{};
    localtime_r(&t, &tm);
    std::strftime(stamp, sizeof stamp, "%Y-%m-%d %H:%M:%S", &tm);
    nlohmann::json j;
    j["waymark_recovery"] = 1;
    j["original_path"] = doc.path().string();
    j["saved_at"] = stamp;
    j["project"] = project::to_json(doc.project());
    std::error_code ec;
    std::filesystem::create_directories(file_.parent_path(), ec);
    base::write_file_atomic(file_, j.dump() + "\n");
    error_.clear();
    return true;
  } catch (const std::exception& e) {
    error_ = std::string("autosave failed: ") + e.what();
    return false;
  }
}

void Autosave::clear() {
  std::error_code ec;
  std::filesystem::remove(file_, ec);
  written_revision_ = 0;
}

std::optional<Recovery> Autosave::find(const std::filesystem::path& file) {
  std::ifstream f(file);
  if (!f) return std::nullopt;
  try {
    const nlohmann::json j = base::parse_json(f, file.string());
    Recovery r;
    r.project = project::from_json(j.at("project"), file.string()).project;
    r.original_path = j.value("original_path", std::string());
    r.saved_at = j.value("saved_at", std::string());
    return r;
  } catch (const std::exception&) {
    return std::nullopt;  // a broken recovery file is not worth a prompt
  }
}

}  // namespace waymark::document
