// A figure of the report: its data file(s) and gnuplot script (terminal pngcairo, enhanced text:
// x_{sub}, 10^{n}) are rendered by the shared runner (core/gnuplot_runner.hpp) in a private
// folder; NAME.png, the data and NAME.gp then appear in the report's directory, each whole
// (core::write_file_atomically). When gnuplot is missing or fails, the data and the script still
// appear, so that the figure can be redrawn by hand, and no PNG does.
#pragma once

#include <filesystem>
#include <string>
#include <utility>
#include <vector>

namespace anomdiff::validation {

struct GnuplotFigure {
  std::string name;  // file stem: NAME.gp, NAME.png
  int width = 1200;  // pixels
  int height = 520;
  std::string script;  // everything after "set terminal ...; set output ..."
  std::vector<std::pair<std::string, std::string>> data;  // (file name, content) it plots
};

// Renders `figure` into `dir` (created if missing). Returns "" when NAME.png was written, else
// the one-line reason (gnuplot not found, failed, ...), which also says where the data and the
// script were kept.
[[nodiscard]] std::string render(const std::filesystem::path& dir, const GnuplotFigure& figure);

}  // namespace anomdiff::validation
