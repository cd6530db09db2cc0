#pragma once
// Everything one command writes, written as one. The targets are declared first and checked before anything
// is written: none may be an input of the command (unless written in place by design), its stdout, or another
// target. Each file is staged beside its target, every write, flush and close checked; each folder is staged
// as a temporary folder. commit() renames them all into place. A failure, or an OutputSet dropped without
// commit(), removes everything staged, so the targets stay exactly as they were. A target that is a symbolic
// link is written through it (the link stays) and keeps its file's mode.
#include <filesystem>
#include <string>
#include <vector>

namespace waymark::base {

struct OutputTarget {
  std::filesystem::path path;
  std::string role;          // how the user named it ("-o", "--json", "the glTF's buffer"), for a clash
  bool folder = false;       // a folder of files written whole (the world's textures)
  bool in_place_ok = true;   // false: never the project written in place (a report)
};

// Two spellings of one file: the same device and inode where both exist, else the same resolved path.
bool same_file(const std::filesystem::path& a, const std::filesystem::path& b);

// Throws waymark::Error naming both when two targets are one file, or naming the target when it is the
// command's stdout, an input, or not a regular file or folder. Nothing is written either way.
void check_outputs(const std::vector<OutputTarget>& targets);

class OutputSet {
 public:
  explicit OutputSet(std::vector<OutputTarget> targets);  // check_outputs
  ~OutputSet();                                           // removes what was staged and not committed
  OutputSet(const OutputSet&) = delete;
  OutputSet& operator=(const OutputSet&) = delete;

  // Stages `content` for the declared file `target`, in place of anything staged for it before.
  void put(const std::filesystem::path& target, const std::string& content);
  // A temporary beside the declared file `target`, for a writer that only takes a file name (cairo, dxflib,
  // assimp). What it holds at commit() is what lands; it must not be empty.
  std::filesystem::path stage(const std::filesystem::path& target);
  // An empty temporary folder for the declared folder `target`.
  std::filesystem::path stage_folder(const std::filesystem::path& target);
  // Flushes every staged file to disk and renames folders, then files, into place.
  void commit();

 private:
  struct Staged {
    std::filesystem::path target;     // where it lands (a link's file, not the link)
    std::filesystem::path temporary;  // beside it
    bool folder = false;
    bool from_writer = false;         // filled by a library: checked for being there and not empty
  };
  const OutputTarget& declared(const std::filesystem::path& target, bool folder) const;
  std::vector<OutputTarget> targets_;
  std::vector<Staged> staged_;
  bool committed_ = false;
};

}  // namespace waymark::base
