// The stationary vertical velocity profile against the kinematic model's Gaussian (seed paper
// Eq. 6, Nedderman & Tuzun 1979):  v(x, z) = Q / sqrt(4 pi B z) exp(-x^2 / (4 B z)), z the
// height above the (virtual) point source.
//
// The field is the run-averaged stationary field of the whole silo (y = 0 is the outlet plane,
// rows of 2 d cells up to the free surface), the cells against the walls left out. Every row is
// fitted twice, weighted by the cells' standard errors over the stationary windows of all runs:
//   Gaussian  w = A exp(-x^2 / (2 V)),  Eq. 6 with V = 2 B z;
//   plug      w = (A/2) [erf((L - x) / (sqrt2 s)) + erf((L + x) / (sqrt2 s))]: a flat top of
//             half-width L with shear layers of width s (the middle of a silo; L -> 0 is the
//             Gaussian, so the plug is the natural alternative and nests it).
// The Gaussian holds in a row when its chi^2 is not rejected at kRowGaussianP (each residual over
// its cell's se, an se from n windows, enters as the normal score of its Student-t_{n-1} tail).
// Scanning from the outlet upward, the Gaussian band is the first run of consecutive Gaussian rows
// that starts at or below `near_outlet` (the orifice width); it ends at the first rejected row. B
// comes from the band alone: V(y) = 2 B (y - y0) by weighted linear regression over its rows, so
// the virtual origin y0 is fitted (a finite orifice of width D acts as a point source placed below
// the outlet, y0 ~ -D^2/(24 B) for a uniform exit profile of variance D^2/12); B with y0 = 0 (z
// measured from the outlet plane itself) is reported beside it. Errors of V are scaled by
// sqrt(chi^2/dof) when that exceeds 1 (the Particle Data Group's scale factor), so a misfit
// widens the error of B instead of hiding in it.
#pragma once

#include <limits>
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
[[nodiscard]] std::vector<AveragedCell> average_field(
    std::span<const std::vector<dem::VelocityFieldRow>> runs, double t_from);

// A row's Gaussian is rejected below this chi^2 p-value (the claims' usual 0.001).
inline constexpr double kRowGaussianP = 1e-3;
// The likelihood-ratio threshold of the plug's one extra parameter at p = 0.001: chi^2_1
// quantile 10.83.
inline constexpr double kPlugLikelihoodRatio = 10.828;
// A Gaussian band of fewer rows (10 d) is the exit region, not a profile: the band must hold
// this many rows, which also leaves 3 degrees of freedom to the V(y) line.
inline constexpr int kMinGaussianBandRows = 5;
inline constexpr int kMinRowCells = 4;  // a row with fewer usable cells is not tested

enum class RowShape {
  kUntested,  // fewer than kMinRowCells cells with an error
  kGaussian,  // the Gaussian is not rejected (p >= kRowGaussianP)
  kPlug,      // rejected, and the flat top lowers chi^2 by more than the likelihood-ratio
              // threshold (times the plug's chi^2/dof when above 1)
  kOther,     // rejected, and the plug does not fit markedly better
};

[[nodiscard]] const char* shape_name(RowShape shape);

struct ProfileRow {
  double y = 0.0;  // the row's centre above the outlet plane [d]
  int cells = 0;   // used: |x| <= x_max, >= 2 windows, an error
  RowShape shape = RowShape::kUntested;
  // Gaussian A exp(-x^2 / (2 V)); fitted false: no positive-width fit (counted as rejected).
  bool fitted = false;
  double amplitude = 0.0, amplitude_err = 0.0;
  double variance = 0.0, variance_err = 0.0;  // V = 2 B z [d^2]
  double chi2 = 0.0;                          // sum ((w - fit) / se)^2, what the fit minimises
  double score_chi2 = 0.0;  // the same with each residual's t tail mapped to a normal score
  int dof = 0;
  double p_value = 0.0;  // chi^2_dof survival of score_chi2
  double misfit = 0.0;   // rms of w - fit over the cells, / A: the size of the misfit
  // Plug (A/2) [erf((L - x)/(sqrt2 s)) + erf((L + x)/(sqrt2 s))].
  bool plug_fitted = false;
  double plug_amplitude = 0.0, plug_half_width = 0.0, plug_edge = 0.0;  // A, L, s
  double plug_chi2 = 0.0;
  int plug_dof = 0;
};

// V(y) = 2 B (y - y0) over the rows with y in [y_low, y_high] (every fitted row in the range,
// Gaussian or not).
struct WidthGrowthFit {
  bool ok = false;      // >= 3 fitted rows
  std::string message;  // why not ok
  double y_low = 0.0, y_high = 0.0;
  int rows = 0;
  double B = 0.0, B_err = 0.0;  // <= 0 when the profile does not widen upward
  double y0 = 0.0, y0_err = 0.0;
  double B_origin_at_outlet = 0.0, B_origin_at_outlet_err = 0.0;  // y0 = 0
  double line_chi2 = 0.0;                                         // of V(y) to the line
  int line_dof = 0;
  double chi2 = 0.0;  // the rows' Gaussian score_chi2, summed
  int dof = 0;
  double p_value = 0.0;
};

[[nodiscard]] WidthGrowthFit fit_width_growth(std::span<const ProfileRow> rows,
                                              double y_low,
                                              double y_high);

struct VelocityProfileFit {
  bool ok = false;      // some row was tested
  std::string message;  // why not ok
  double near_outlet = 0.0;
  std::vector<ProfileRow> rows;  // every row of the field, from the outlet plane up
  // The near-outlet Gaussian band (rows' centres); NaN when there is none.
  int band_rows = 0;
  double band_low = std::numeric_limits<double>::quiet_NaN();
  double band_high = std::numeric_limits<double>::quiet_NaN();
  double rejected_above = std::numeric_limits<double>::quiet_NaN();  // first row above the band
  bool band_ok = false;  // band_rows >= kMinGaussianBandRows
  // B over the band when it has >= 3 rows; otherwise over the rows y <= near_outlet, reported
  // for information only (width_from_band false: those rows are not Gaussian).
  bool width_from_band = false;
  WidthGrowthFit width;
  int gaussian_rows = 0, plug_rows = 0, other_rows = 0;        // tested rows by shape, whole silo
  double plug_low = std::numeric_limits<double>::quiet_NaN();  // lowest plug row
};

// Both fits of every row of `cells` (|x| <= x_max), ordered by height.
[[nodiscard]] std::vector<ProfileRow> fit_profile_rows(std::span<const AveragedCell> cells,
                                                       double x_max);

// The rows, the near-outlet Gaussian band and B (see the header comment).
[[nodiscard]] VelocityProfileFit fit_velocity_profile(std::span<const AveragedCell> cells,
                                                      double x_max,
                                                      double near_outlet);

// One line for a report: the band, where the Gaussian is rejected, the plug, B.
[[nodiscard]] std::string describe(const VelocityProfileFit& fit);

}  // namespace anomdiff::validation
