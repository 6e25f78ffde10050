#include "validation/figures/gnuplot_figure.hpp"

#include "core/gnuplot_runner.hpp"

namespace anomdiff::validation {

std::string render(const std::filesystem::path& dir, const GnuplotFigure& figure) {
  core::GnuplotJob job;
  job.script_name = figure.name + ".gp";
  job.script = "set terminal pngcairo enhanced size " + std::to_string(figure.width) + "," +
               std::to_string(figure.height) + " font 'sans,10'\nset output '" + figure.name +
               ".png'\n" + figure.script + "\nunset output\n";
  job.data = figure.data;
  job.outputs = {figure.name + ".png"};
  const core::GnuplotResult result = core::render_gnuplot(dir, job);
  return result.ok ? std::string() : result.error;
}

}  // namespace anomdiff::validation
