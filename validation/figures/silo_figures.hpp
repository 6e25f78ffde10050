// Figures 1-6 of the seed paper, redrawn from our runs (plus the window-velocity series behind
// claim 13), into one directory: PNG (gnuplot pngcairo) with the .dat and .gp behind each.
//   fig1_velocity_field      run-averaged v_y per time window, 11 d and 3.8 d (the paper's),
//                            then 16 d; colours symmetric about v_y = 0
//   fig2_pdf_short           stationary PDFs, mean displacement 0.1 d, x (a) and z (b)
//   fig3_pdf_long            stationary PDFs, mean displacement 2 d
//   fig4_msd_vs_displacement stationary MSD against the mean displacement, 16 d (a), 3.8 d (b)
//   fig5_pdf_early           PDFs from the opening to a mean displacement of 2 d, with
//                            (2/pi)/(1+u^2)^2 and the Gaussian
//   fig6_early_msd           aging MSD from the opening, all orifices, x (a) and z (b)
//   fig_velocity_series      mean v_y of the tracked grains against time, with t_stat
#pragma once

#include <filesystem>
#include <span>
#include <string>
#include <vector>

#include "validation/cases/silo_evidence.hpp"

namespace anomdiff::validation {

struct SiloFigures {
  std::vector<std::string> written;    // the PNG files written (names relative to `dir`)
  std::vector<std::string> not_drawn;  // "NAME.png: why (and where its data and script are)"
};

// A figure whose orifices are missing from `evidence` is skipped (in neither list).
SiloFigures write_silo_figures(std::span<const OrificeEvidence> evidence,
                               const std::filesystem::path& dir);

}  // namespace anomdiff::validation
