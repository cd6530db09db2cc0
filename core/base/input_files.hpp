#pragma once
// An output never replaces an input. The command line watches the files a command reads (by identity:
// device and inode, not by spelling), and every atomic write refuses to replace one, unless the command
// writes that file in place by design (place -o on its own project, renumber, asbuilt -o). Whether
// watched or not, an output is written only to a regular file or a new path: never over a device node,
// a FIFO or a directory.
#include <filesystem>

namespace waymark::base {

// The command line turns this on before it runs a command; the editor, which saves what it opened, does not.
void watch_inputs(bool on);
// A file the command reads (nothing happens while not watching, or when it does not exist). Throws when it
// is the command's stdout (`waymark export P -o - >> P`): what the command prints would corrupt it.
void note_input(const std::filesystem::path& p);
// The command writes this input in place by design.
void allow_in_place(const std::filesystem::path& p);
// Throws waymark::Error naming `out` when it is a watched input not allowed in place, the command's stdout,
// a file this command wrote already, or exists and is not a regular file. `in_place_ok`: false for outputs
// that are never the project written in place (a report).
void check_output(const std::filesystem::path& out, bool in_place_ok = true);
// The same checks but the file type's (a folder of outputs).
void check_output_identity(const std::filesystem::path& out, bool in_place_ok = true);
// Throws waymark::Error naming `out` when it is the file the command's stdout goes to.
void check_not_stdout(const std::filesystem::path& out);
// A file this command has written: a second output to it would lose the first.
void note_written(const std::filesystem::path& p);

}  // namespace waymark::base
