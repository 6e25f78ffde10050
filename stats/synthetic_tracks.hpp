// Synthetic trajectories with exactly known MSD, the ground truth of the tests and benchmarks.
// All draws come from core/portable_random.hpp, so a seed fixes the data on every platform.
//
//   Brownian:   x_{k+1} = x_k + sqrt(2 D dt) Z          MSD(tau) = 2 D tau       (gamma = 1)
//   ballistic:  x_k = x_0 + v k dt, v ~ N(0, s_v^2)      MSD(tau) = s_v^2 tau^2   (gamma = 2)
//   fractional Brownian motion with Hurst index H, by the exact circulant embedding of
//   Davies & Harte (Biometrika 74, 95, 1987; Dietrich & Newsam, SIAM J. Sci. Comput. 18, 1088,
//   1997): MSD(tau) = sigma^2 (tau/dt)^(2H)  (gamma = 2H), Gaussian increments at every lag.
// Each track starts at a random position in [0, 100)^2 and covers frames 0 .. n_frames-1.
#pragma once

#include <cstdint>
#include <random>
#include <vector>

#include "stats/trajectory.hpp"

namespace anomdiff::stats {

[[nodiscard]] TrackSet brownian_tracks(
    long n_tracks, long n_frames, double diffusion, double dt, std::uint64_t seed);
[[nodiscard]] TrackSet ballistic_tracks(
    long n_tracks, long n_frames, double speed_sd, double dt, std::uint64_t seed);
// sigma: the standard deviation of one increment (lag dt).
[[nodiscard]] TrackSet fbm_tracks(
    long n_tracks, long n_frames, double hurst, double sigma, double dt, std::uint64_t seed);
// Random walks with Student-t(dof) steps of unit scale (dof > 2): MSD(tau) = dof/(dof - 2) tau/dt
// (gamma = 1), with heavy-tailed displacements: the squared displacements have infinite
// variance for dof <= 4 (tail index dof/2), the regime of the paper's q ~ 3/2 (dof 3).
[[nodiscard]] TrackSet student_t_walk_tracks(
    long n_tracks, long n_frames, double dof, double dt, std::uint64_t seed);
// Borland's Ito process of the NLDE (Phys. Rev. E 57, 6634, 1998): dx = sqrt(2 D p^(nu-1)) dW,
// p the exact source solution (nlde/barenblatt.hpp, nu = 2 - q) evaluated at the particle,
// so that the one-time marginals are p(., t) itself and x(t) - x(0) is q-Gaussian of scale
// ~ t^(1/(3-q)) at every t: gamma = 2/(3 - q) and the link holds exactly. Each axis is an
// independent such process; frame 0 (t = 0) is the point source, frame 1 (t = dt) an exact
// draw from p(., dt), later frames Euler-Maruyama with ceil(substeps/k) steps from frame k to
// k + 1 (the relative step is then at most 1/substeps of t: the weak error, O(step/t), stays
// below 1/substeps). Requires 1 <= q < 5/3 (finite variance).
[[nodiscard]] TrackSet nlde_process_tracks(
    long n_tracks, long n_frames, double q, double dt, int substeps, std::uint64_t seed);

// n values of unit-variance fractional Gaussian noise, autocovariance
// c(k) = (|k+1|^2H - 2|k|^2H + |k-1|^2H)/2, by Davies-Harte: embed c in a circulant of size
// M = 2n, whose eigenvalues lambda = FFT(c) are >= 0 for 0 < H < 1, and colour white noise
// with sqrt(lambda / M). Throws InvalidParameter for H outside (0, 1) or n < 1.
[[nodiscard]] std::vector<double> fractional_gaussian_noise(long n,
                                                            double hurst,
                                                            std::mt19937_64& rng);

}  // namespace anomdiff::stats
