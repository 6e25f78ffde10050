#include "validation/figures/gnuplot_figure.hpp"

#include <cstdlib>
#include <ios>
#include <system_error>

#include "dem/atomic_file.hpp"

namespace anomdiff::validation {

void write_data(const std::filesystem::path& dir,
                const std::string& file,
                const std::string& content) {
  std::filesystem::create_directories(dir);
  dem::write_file_atomically(dir / file, content);
}

bool render(const std::filesystem::path& dir, const GnuplotFigure& figure) {
  const std::string png = figure.name + ".png";
  const std::string tmp = png + ".tmp";
  const std::string script = "set terminal pngcairo enhanced size " + std::to_string(figure.width) +
                             "," + std::to_string(figure.height) + " font 'sans,10'\nset output '" +
                             tmp + "'\n" + figure.script + "\nunset output\n";
  write_data(dir, figure.name + ".gp", script);
  // The directory is ours (created above) and the names are fixed identifiers: no quoting issue.
  const std::string command =
      "cd '" + dir.string() + "' && gnuplot '" + figure.name + ".gp' > /dev/null 2>&1";
  const int status = std::system(command.c_str());
  std::error_code ec;
  // An empty PNG is what gnuplot leaves on a full disk: not a figure.
  if (status != 0 || std::filesystem::file_size(dir / tmp, ec) == 0 || ec) {
    std::filesystem::remove(dir / tmp, ec);
    return false;
  }
  // Only a regular file (or a new name) is replaced: a symlink is written through, a device
  // or a directory in the figure's place is left alone (dem/atomic_file.hpp).
  dem::OutputTarget target;
  try {
    target = dem::resolve_output(dir / png);
  } catch (const std::ios_base::failure&) {
    target.stream = true;
  }
  if (target.stream) {
    std::filesystem::remove(dir / tmp, ec);
    return false;
  }
  std::filesystem::rename(dir / tmp, target.path, ec);
  return !ec;
}

}  // namespace anomdiff::validation
