#pragma once
// One file written as an OutputSet of one (core/base/output_set.hpp): beside the target, flushed to disk,
// renamed over it. A failure at any step (a full disk, a vanished folder) throws and leaves the old file
// exactly as it was.
#include <filesystem>
#include <functional>
#include <string>

namespace waymark::base {

// Throws waymark::Error "<path>: write failed (No space left on device); the old file is untouched".
void write_file_atomic(const std::filesystem::path& path, const std::string& content);

// For writers that only take a file name (cairo, dxflib, assimp): `write` fills the temporary it is given;
// what it wrote must be there and not empty, and is then flushed and renamed over `path`.
void write_via_temporary(const std::filesystem::path& path,
                         const std::function<void(const std::filesystem::path& temporary)>& write);

}  // namespace waymark::base
