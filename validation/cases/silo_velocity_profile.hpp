// The stationary vertical velocity profile against the kinematic model's Gaussian (seed paper
// Eq. 6, Nedderman & Tuzun 1979):  v(x, z) = Q / sqrt(4 pi B z) exp(-x^2 / (4 B z)).
//
// At each height y the downward speed w = -v_y of the averaged field is fitted with
// A exp(-x^2 / (2 V)) (weighted least squares, weights 1/se^2, se the standard error of the
// cell's mean over the stationary windows of all runs); Eq. 6 says V = 2 B z. The height z is
// counted from a virtual origin y0 fitted with B: V(y) = 2 B (y - y0) by weighted linear
// regression over the rows (a finite orifice of width D acts as a point source placed below
// the outlet, y0 ~ -D^2/(24 B) for a uniform exit profile of variance D^2/12); B with y0 = 0
// (z measured from the orifice plane itself) is reported beside it. Errors of V are scaled by
// sqrt(chi^2/dof) when that exceeds 1 (the Particle Data Group's scale factor), so a misfit
// widens the error of B instead of hiding in it. Gaussianity: the total chi^2 of the rows'
// fits with its p-value.
#pragma once

#include <span>
#include <string>
#include <vector>

#include "validation/cases/silo_run_data.hpp"

namespace anomdiff::validation {

struct AveragedCell {
  double x = 0.0, y = 0.0;
  double vy = 0.0;      // samples-weighted mean over the windows used
  double vy_err = 0.0;  // standard error: sd of the per-window means / sqrt(windows)
  long windows = 0;     // windows (over all runs) with samples in the cell
};

// The cells of windows with t_start >= t_from, of every run, averaged per cell.
[[nodiscard]] std::vector<AveragedCell> average_field(std::span<const std::vector<FieldCell>> runs,
                                                      double t_from);

struct ProfileRow {
  double y = 0.0;
  double amplitude = 0.0, amplitude_err = 0.0;
  double variance = 0.0, variance_err = 0.0;  // V = 2 B z [d^2]
  double chi2 = 0.0;
  int cells = 0;
};

struct VelocityProfileFit {
  bool ok = false;
  std::string message;  // why not ok
  double B = 0.0, B_err = 0.0;
  double y0 = 0.0, y0_err = 0.0;
  double B_origin_at_outlet = 0.0, B_origin_at_outlet_err = 0.0;  // y0 = 0
  double chi2 = 0.0;
  int dof = 0;
  double p_value = 0.0;  // of the Gaussian rows, chi^2_dof survival
  std::vector<ProfileRow> rows;
};

// Rows with y in [y_low, y_high], cells with |x| <= x_max and an error (>= 2 windows).
[[nodiscard]] VelocityProfileFit fit_velocity_profile(std::span<const AveragedCell> cells,
                                                      double y_low,
                                                      double y_high,
                                                      double x_max);

}  // namespace anomdiff::validation
