// A figure of the report: its data file(s) and gnuplot script are written into a directory and
// gnuplot (terminal pngcairo, enhanced text: x_{sub}, 10^{n}) renders NAME.png there. Every file
// appears whole or not at all: data and script by dem::write_file_atomically, the PNG by rendering
// to NAME.png.tmp and renaming it.
#pragma once

#include <filesystem>
#include <string>

namespace anomdiff::validation {

struct GnuplotFigure {
  std::string name;  // file stem: NAME.gp, NAME.png
  int width = 1200;  // pixels
  int height = 520;
  std::string script;  // everything after "set terminal ...; set output ..."
};

// Writes NAME.gp and runs gnuplot in `dir`. Returns false (leaving no PNG) when gnuplot is
// missing or fails; the data and script stay, so the figure can be redrawn by hand.
bool render(const std::filesystem::path& dir, const GnuplotFigure& figure);

// Writes a data file atomically (creating `dir`).
void write_data(const std::filesystem::path& dir,
                const std::string& file,
                const std::string& content);

}  // namespace anomdiff::validation
