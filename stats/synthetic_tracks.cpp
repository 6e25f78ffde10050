#include "stats/synthetic_tracks.hpp"

#include <fftw3.h>

#include <cmath>
#include <mutex>

#include "core/errors.hpp"
#include "core/portable_random.hpp"
#include "nlde/barenblatt.hpp"
#include "nlde/q_maps.hpp"
#include "nlde/qgaussian.hpp"
#include "nlde/qgaussian_sampling.hpp"
#include "stats/fft_autocorrelation.hpp"

namespace anomdiff::stats {

namespace {

void check_sizes(const char* where, long n_tracks, long n_frames, double dt) {
  if (n_tracks < 1)
    throw InvalidParameter(where, "n_tracks", static_cast<double>(n_tracks), "must be >= 1");
  if (n_frames < 2)
    throw InvalidParameter(where, "n_frames", static_cast<double>(n_frames), "must be >= 2");
  if (!(dt > 0.0)) throw InvalidParameter(where, "dt", dt, "must be > 0");
}

TrackSet empty_set(long n_frames, double dt) {
  TrackSet s;
  s.t0 = 0.0;
  s.frame_dt = dt;
  s.n_frames = n_frames;
  s.source = "synthetic";
  return s;
}

Track start_track(long id, long n_frames, std::mt19937_64& rng) {
  Track t;
  t.id = id;
  t.first_frame = 0;
  t.x.assign(static_cast<std::size_t>(n_frames), 0.0);
  t.y.assign(static_cast<std::size_t>(n_frames), 0.0);
  constexpr double kBoxSize = 100.0;  // a start offset exercises the MSD's shift invariance
  t.x[0] = kBoxSize * core::uniform_open01(rng);
  t.y[0] = kBoxSize * core::uniform_open01(rng);
  return t;
}

// n_tracks tracks from rng(seed), each started by start_track and continued by walk(t, rng),
// which fills frames 1.. of t; the draws are in track order, so a seed fixes the set.
template <class Walk>
TrackSet independent_tracks(
    long n_tracks, long n_frames, double dt, std::uint64_t seed, Walk walk) {
  std::mt19937_64 rng(seed);
  TrackSet s = empty_set(n_frames, dt);
  for (long i = 0; i < n_tracks; ++i) {
    Track t = start_track(i, n_frames, rng);
    walk(t, rng);
    s.tracks.push_back(std::move(t));
  }
  return s;
}

}  // namespace

TrackSet brownian_tracks(
    long n_tracks, long n_frames, double diffusion, double dt, std::uint64_t seed) {
  check_sizes("brownian_tracks", n_tracks, n_frames, dt);
  if (!(diffusion > 0.0))
    throw InvalidParameter("brownian_tracks", "diffusion", diffusion, "must be > 0");
  const double step = std::sqrt(2.0 * diffusion * dt);
  return independent_tracks(n_tracks, n_frames, dt, seed, [&](Track& t, std::mt19937_64& rng) {
    for (std::size_t k = 1; k < t.x.size(); ++k) {
      t.x[k] = t.x[k - 1] + step * core::standard_normal(rng);
      t.y[k] = t.y[k - 1] + step * core::standard_normal(rng);
    }
  });
}

TrackSet ballistic_tracks(
    long n_tracks, long n_frames, double speed_sd, double dt, std::uint64_t seed) {
  check_sizes("ballistic_tracks", n_tracks, n_frames, dt);
  if (!(speed_sd > 0.0))
    throw InvalidParameter("ballistic_tracks", "speed_sd", speed_sd, "must be > 0");
  return independent_tracks(n_tracks, n_frames, dt, seed, [&](Track& t, std::mt19937_64& rng) {
    const double vx = speed_sd * core::standard_normal(rng);
    const double vy = speed_sd * core::standard_normal(rng);
    for (std::size_t k = 1; k < t.x.size(); ++k) {
      t.x[k] = t.x[0] + vx * dt * static_cast<double>(k);
      t.y[k] = t.y[0] + vy * dt * static_cast<double>(k);
    }
  });
}

TrackSet student_t_walk_tracks(
    long n_tracks, long n_frames, double dof, double dt, std::uint64_t seed) {
  check_sizes("student_t_walk_tracks", n_tracks, n_frames, dt);
  if (!(dof > 2.0 && std::isfinite(dof)))
    throw InvalidParameter("student_t_walk_tracks", "dof", dof, "must be > 2 and finite");
  // t = Z / sqrt(G/dof), G ~ chi^2_dof = 2 Gamma(dof/2).
  auto step = [dof](std::mt19937_64& rng) {
    const double z = core::standard_normal(rng);
    return z / std::sqrt(2.0 * core::gamma_variate(0.5 * dof, rng) / dof);
  };
  return independent_tracks(n_tracks, n_frames, dt, seed, [&](Track& t, std::mt19937_64& rng) {
    for (std::size_t k = 1; k < t.x.size(); ++k) {
      t.x[k] = t.x[k - 1] + step(rng);
      t.y[k] = t.y[k - 1] + step(rng);
    }
  });
}

TrackSet nlde_process_tracks(
    long n_tracks, long n_frames, double q, double dt, int substeps, std::uint64_t seed) {
  check_sizes("nlde_process_tracks", n_tracks, n_frames, dt);
  if (!(q >= 1.0 && q < 5.0 / 3.0))
    throw InvalidParameter("nlde_process_tracks", "q", q, "must be in [1, 5/3)");
  if (substeps < 1)
    throw InvalidParameter("nlde_process_tracks", "substeps", substeps, "must be >= 1");
  const nlde::Barenblatt source(nlde::nu_from_q(q));
  const nlde::QGaussian first = nlde::profile(source, dt);
  std::mt19937_64 rng(seed);
  TrackSet s = empty_set(n_frames, dt);
  std::vector<double> x(static_cast<std::size_t>(n_tracks)), y(x.size());
  for (long i = 0; i < n_tracks; ++i) {
    s.tracks.push_back(start_track(i, n_frames, rng));
    x[static_cast<std::size_t>(i)] = nlde::sample(first, rng);
    y[static_cast<std::size_t>(i)] = nlde::sample(first, rng);
  }
  // p^(nu-1) = p^(1-q) = (C_q sigma)^(q-1) (1 + (q-1) u^2), u = x/sigma: no power per particle.
  const double log_c = nlde::log_normalisation(q);
  auto store = [&](std::size_t k) {
    for (std::size_t i = 0; i < x.size(); ++i) {
      Track& t = s.tracks[i];
      t.x[k] = t.x[0] + x[i];
      t.y[k] = t.y[0] + y[i];
    }
  };
  for (std::size_t k = 1; k < static_cast<std::size_t>(n_frames); ++k) {
    if (k > 1) {
      const long steps = (substeps + static_cast<long>(k) - 2) / static_cast<long>(k - 1);
      const double h = dt / static_cast<double>(steps);
      for (long j = 0; j < steps; ++j) {
        const double t = dt * static_cast<double>(k - 1) + h * static_cast<double>(j);
        const double sigma = nlde::scale(source, t);
        const double base = 2.0 * std::exp((q - 1.0) * (log_c + std::log(sigma)));
        const double inv_s2 = 1.0 / (sigma * sigma);
        for (std::size_t i = 0; i < x.size(); ++i) {
          const double dx = base * (1.0 + (q - 1.0) * x[i] * x[i] * inv_s2);
          const double dy = base * (1.0 + (q - 1.0) * y[i] * y[i] * inv_s2);
          x[i] += std::sqrt(dx * h) * core::standard_normal(rng);
          y[i] += std::sqrt(dy * h) * core::standard_normal(rng);
        }
      }
    }
    store(k);
  }
  return s;
}

std::vector<double> fractional_gaussian_noise(long n, double hurst, std::mt19937_64& rng) {
  if (n < 1)
    throw InvalidParameter("fractional_gaussian_noise", "n", static_cast<double>(n),
                           "must be >= 1");
  if (!(hurst > 0.0 && hurst < 1.0)) {
    throw InvalidParameter("fractional_gaussian_noise", "hurst", hurst, "must be in (0, 1)");
  }
  const auto un = static_cast<std::size_t>(n);
  const std::size_t m = 2 * un;
  auto cov = [hurst](double k) {
    const double h2 = 2.0 * hurst;
    return 0.5 * (std::pow(std::abs(k + 1.0), h2) - 2.0 * std::pow(std::abs(k), h2) +
                  std::pow(std::abs(k - 1.0), h2));
  };
  double* row = fftw_alloc_real(m);
  fftw_complex* spectrum = fftw_alloc_complex(un + 1);
  double* out = fftw_alloc_real(m);
  fftw_plan forward, inverse;
  {
    const std::lock_guard<std::mutex> lock(detail::fftw_planner_mutex());
    forward = fftw_plan_dft_r2c_1d(static_cast<int>(m), row, spectrum, FFTW_ESTIMATE);
    inverse = fftw_plan_dft_c2r_1d(static_cast<int>(m), spectrum, out, FFTW_ESTIMATE);
  }
  // First row of the circulant: c(0), c(1), ..., c(n), c(n-1), ..., c(1).
  for (std::size_t k = 0; k <= un; ++k) row[k] = cov(static_cast<double>(k));
  for (std::size_t k = un + 1; k < m; ++k) row[k] = cov(static_cast<double>(m - k));
  fftw_execute(forward);
  const double md = static_cast<double>(m);
  for (std::size_t k = 0; k <= un; ++k) {
    // lambda_k is real and >= 0 up to rounding; clip a tiny negative rounding residue.
    const double lambda = std::max(spectrum[k][0], 0.0);
    if (k == 0 || k == un) {
      spectrum[k][0] = std::sqrt(lambda / md) * core::standard_normal(rng);
      spectrum[k][1] = 0.0;
    } else {
      const double a = std::sqrt(lambda / (2.0 * md));
      spectrum[k][0] = a * core::standard_normal(rng);
      spectrum[k][1] = a * core::standard_normal(rng);
    }
  }
  fftw_execute(inverse);  // x_j = sum_k W_k e^{2 pi i jk/M}, Hermitian W: real, cov c(|j-l|)
  std::vector<double> noise(out, out + un);
  {
    const std::lock_guard<std::mutex> lock(detail::fftw_planner_mutex());
    fftw_destroy_plan(forward);
    fftw_destroy_plan(inverse);
  }
  fftw_free(row);
  fftw_free(spectrum);
  fftw_free(out);
  return noise;
}

TrackSet fbm_tracks(
    long n_tracks, long n_frames, double hurst, double sigma, double dt, std::uint64_t seed) {
  check_sizes("fbm_tracks", n_tracks, n_frames, dt);
  if (!(sigma > 0.0)) throw InvalidParameter("fbm_tracks", "sigma", sigma, "must be > 0");
  std::mt19937_64 rng(seed);
  TrackSet s = empty_set(n_frames, dt);
  for (long i = 0; i < n_tracks; ++i) {
    Track t = start_track(i, n_frames, rng);
    const std::vector<double> gx = fractional_gaussian_noise(n_frames - 1, hurst, rng);
    const std::vector<double> gy = fractional_gaussian_noise(n_frames - 1, hurst, rng);
    for (std::size_t k = 1; k < t.x.size(); ++k) {
      t.x[k] = t.x[k - 1] + sigma * gx[k - 1];
      t.y[k] = t.y[k - 1] + sigma * gy[k - 1];
    }
    s.tracks.push_back(std::move(t));
  }
  return s;
}

}  // namespace anomdiff::stats
