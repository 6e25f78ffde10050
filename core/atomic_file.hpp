// Files that appear whole or not at all: the content goes to "<path>.tmp", is flushed to disk
// (fsync) and renamed over <path>, so a crash at any moment leaves either the old or the new
// file. Every writer of the project delivers through it (dem's run files and checkpoints,
// validation's report and campaign, the gnuplot runner); cli/atomic_output.hpp uses
// resolve_output() below, so that both treat a target the same way.
//
// Only a regular file (or a new path) is replaced by a rename. A symlink is followed and the
// file it names is written (the link stays); a character device or a FIFO (/dev/null, a pipe,
// /dev/stdout) is written directly as a stream; a directory, a block device or a socket is
// refused. A device node is never replaced.
#pragma once

#include <filesystem>
#include <string_view>

namespace anomdiff::core {

struct OutputTarget {
  std::filesystem::path path;  // the regular file (or new path) to replace, or the stream
  bool stream = false;         // true: a character device or FIFO, opened and written as is
};

// Where output named `path` goes (symlinks followed, also dangling ones). Throws
// std::ios_base::failure naming the path for a directory, a block device or a socket.
[[nodiscard]] OutputTarget resolve_output(const std::filesystem::path& path);

// Before the work: throws std::ios_base::failure naming `path` and the system's reason unless
// output to `path` can be created (a probe file is created beside it and removed again; a
// stream target must be writable). Leaves nothing behind.
void check_writable(const std::filesystem::path& path);
// The same for an output folder that may not exist yet: the nearest existing ancestor must be
// a folder in which a file can be created (or `dir` itself, when it exists).
void check_writable_directory(const std::filesystem::path& dir);

// Throws std::ios_base::failure naming the path on any error.
void write_file_atomically(const std::filesystem::path& path, std::string_view content);

// Creates `path` whole with `content` only if it does not exist yet, atomically: the content
// goes to "<path>.tmp.<pid>", is flushed, and is linked to `path` (link(2) fails if the name
// exists, where rename would replace it). Returns false, leaving nothing behind, when `path`
// exists: of two processes creating it at once exactly one gets true. Throws
// std::ios_base::failure naming the path on any other error.
[[nodiscard]] bool create_file_exclusively(const std::filesystem::path& path,
                                           std::string_view content);

// Checkpoint rotation: the current <path> (if any) becomes <previous>, then content is written
// atomically to <path>. At every moment at least one complete checkpoint exists.
void write_rotating(const std::filesystem::path& path,
                    const std::filesystem::path& previous,
                    std::string_view content);

}  // namespace anomdiff::core
