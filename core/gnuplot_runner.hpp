// The one gnuplot runner of the project (the silo's heat map, the report's figures, the merged
// velocity fields, `nlde --plot`, `fit --plots`), in core beside the atomic writer it delivers
// through: every module that draws links core.
//
// A figure is rendered in a private folder (mkdtemp under the system's temporary directory):
// its data files and script are written there and gnuplot runs there, so nothing half-drawn
// ever appears where the user looks. Then:
//   - rendered: each output (PNG) is copied to its destination by write_file_atomically
//     (a symlink is written through, a device or FIFO streamed, never replaced), and so are the
//     data and the script when the caller keeps them (so that the figure can be redrawn);
//   - not rendered (gnuplot missing, failing, or writing an empty file, as it does on a full
//     disk): the data and the script are still copied beside the requested output, and the one
//     line that says why names where they are; an output left there by an earlier drawing is
//     removed when it is a regular file (not through a symlink), so no stale figure remains.
//
// Which gnuplot: $ANOMDIFF_GNUPLOT when set (a path, or a name looked up on PATH), else
// "gnuplot" on PATH. Missing, the message is "gnuplot not found (looked for ...)".
#pragma once

#include <filesystem>
#include <span>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

namespace anomdiff::core {

// The program gnuplot figures are drawn with.
struct GnuplotProgram {
  std::string looked_for;      // "'gnuplot' on PATH", "ANOMDIFF_GNUPLOT=/opt/gp"
  std::filesystem::path path;  // the executable; empty when none was found
};
[[nodiscard]] GnuplotProgram find_gnuplot();

// A private folder for one rendering, removed (with everything in it) on destruction.
class GnuplotWorkspace {
 public:
  // Throws std::ios_base::failure when the folder cannot be created.
  GnuplotWorkspace();
  GnuplotWorkspace(const GnuplotWorkspace&) = delete;
  GnuplotWorkspace& operator=(const GnuplotWorkspace&) = delete;
  ~GnuplotWorkspace();

  [[nodiscard]] const std::filesystem::path& folder() const { return folder_; }
  // Writes folder()/name whole; throws std::ios_base::failure naming it on any error.
  void write(const std::string& name, std::string_view content) const;
  // Runs gnuplot on folder()/script with folder() as its working directory (the script names
  // its files relative to it). Returns "" when gnuplot exited 0 and wrote every output non-empty,
  // else one line: "gnuplot not found (looked for ...)", "gnuplot failed (exit status 1):
  // <its last message>", "gnuplot wrote no NAME (a full disk?)".
  [[nodiscard]] std::string run(const std::string& script,
                                std::span<const std::string> outputs) const;
  // The content of folder()/name; throws std::ios_base::failure when it cannot be read.
  [[nodiscard]] std::string read(const std::string& name) const;

 private:
  std::filesystem::path folder_;
};

struct GnuplotJob {
  std::string script_name;  // "fig1_velocity_field.gp"
  std::string script;       // the whole script; file names relative to its folder
  std::vector<std::pair<std::string, std::string>> data;  // (file name, content)
  std::vector<std::string> outputs;                       // the files the script writes
};

struct GnuplotResult {
  bool ok = false;
  std::string error;  // when !ok: why, and where the data and the script were kept
};

// Renders `job` in a workspace and delivers into `dir` (created if missing), as the header
// says: on success the outputs, and the data and the script when keep_sources; on failure the
// data and the script. Throws std::ios_base::failure when writing into `dir` fails.
[[nodiscard]] GnuplotResult render_gnuplot(const std::filesystem::path& dir,
                                           const GnuplotJob& job,
                                           bool keep_sources = true);

// Writes the job's data and script into `workspace` and runs gnuplot on it: "" when every
// output was drawn, else the one-line reason (GnuplotWorkspace::run).
[[nodiscard]] std::string render_in(const GnuplotWorkspace& workspace, const GnuplotJob& job);

// Writes the data and the script of `job` into `dir` (created if missing), each atomically, and
// returns the phrase naming them: "the data and the script are in DIR (a.dat, a.gp)". Throws
// std::ios_base::failure (or std::filesystem::filesystem_error) when that fails.
std::string keep_gnuplot_sources(const GnuplotJob& job, const std::filesystem::path& dir);

}  // namespace anomdiff::core
