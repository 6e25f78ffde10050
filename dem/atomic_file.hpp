// Files that appear whole or not at all: the content goes to "<path>.tmp", is flushed to disk
// (fsync) and renamed over <path>, so a crash at any moment leaves either the old or the new
// file. dem has its own (it depends on nothing of ours; cli/atomic_output.hpp is the CLI's).
#pragma once

#include <filesystem>
#include <string_view>

namespace anomdiff::dem {

// Throws std::ios_base::failure naming the path on any error.
void write_file_atomically(const std::filesystem::path& path, std::string_view content);

// Checkpoint rotation: the current <path> (if any) becomes <previous>, then content is written
// atomically to <path>. At every moment at least one complete checkpoint exists.
void write_rotating(const std::filesystem::path& path,
                    const std::filesystem::path& previous,
                    std::string_view content);

}  // namespace anomdiff::dem
