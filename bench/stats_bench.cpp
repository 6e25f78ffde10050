// Benchmark driver for stats (run by bench/stats_bench.sh beside the Python peers in
// bench/peers/stats_peers.py, on the same files):
//   stats_bench msd-generate FILE N T SEED   Brownian tracks (D = 1/2, dt = 1) as raw float64,
//                                            layout [track][frame][x, y]
//   stats_bench msd FILE N T OUT [N_USE T_USE] time-averaged MSD_x + MSD_y (FFT) of the first
//                                            N_USE tracks x T_USE frames, lags 1..T_USE-1 -> OUT
//   stats_bench q-generate FILE N Q SEED     N q-Gaussian samples (location 0, scale 1)
//   stats_bench qfit FILE                    maximum-likelihood q fit
//   stats_bench likelihood N Q               one pass of the q likelihood (value, gradient, with
//                                            and without the Hessian, one thread) over N
//                                            standard normal points at q = Q, s = 1.4 (a fit's
//                                            normalised displacements): ns a point, best of 30,
//                                            on every Highway target of the series kernel
//   stats_bench fit FILE KIND [THREADS]       the whole fit (stats::analyse_trajectories, what
//                                            `anomdiff fit` runs) with the MSD KIND (aging or
//                                            time-averaged): gamma and q per axis
//   stats_bench fit-generate FILE N T SEED FORMAT [PRECISION]
//                                            N particles x T frames, frame-major, as our CSV
//                                            (FORMAT csv) or a LAMMPS dump (lammps, columns
//                                            id type xu yu zu, rows in reverse id order):
//                                            Brownian steps N(0, 0.1^2) per axis plus a drift
//                                            of -0.02 per frame in y (the silo's flow); numbers
//                                            with PRECISION significant digits (default: the
//                                            shortest round trip), streamed frame by frame
// Each prints its wall time and the process's peak resident memory (getrusage ru_maxrss).
#include <sys/resource.h>

#include <algorithm>
#include <charconv>
#include <chrono>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <random>
#include <stdexcept>
#include <string>
#include <vector>

#include "core/portable_random.hpp"
#include "nlde/qgaussian.hpp"
#include "nlde/qgaussian_sampling.hpp"
#include "stats/fit_analysis.hpp"
#include "stats/likelihood_series_kernel.hpp"
#include "stats/msd.hpp"
#include "stats/qgaussian_fit.hpp"
#include "stats/synthetic_tracks.hpp"

namespace {

using Clock = std::chrono::steady_clock;

double peak_mib() {
  rusage u{};
  getrusage(RUSAGE_SELF, &u);
  return static_cast<double>(u.ru_maxrss) / 1024.0;  // Linux: kilobytes
}

void write_raw(const std::string& path, const std::vector<double>& v) {
  std::ofstream f(path, std::ios::binary);
  f.write(reinterpret_cast<const char*>(v.data()),
          static_cast<std::streamsize>(v.size() * sizeof(double)));
  if (!f) throw std::runtime_error("cannot write " + path);
}

std::vector<double> read_raw(const std::string& path) {
  std::ifstream f(path, std::ios::binary | std::ios::ate);
  if (!f) throw std::runtime_error("cannot read " + path);
  const auto bytes = static_cast<std::size_t>(f.tellg());
  std::vector<double> v(bytes / sizeof(double));
  f.seekg(0);
  f.read(reinterpret_cast<char*>(v.data()),
         static_cast<std::streamsize>(v.size() * sizeof(double)));
  return v;
}

int msd_generate(const std::string& file, long n, long t, std::uint64_t seed) {
  std::ofstream f(file, std::ios::binary);
  // In blocks of tracks so that generating does not hold the whole set twice.
  constexpr long kBlock = 250;
  for (long first = 0; first < n; first += kBlock) {
    const long count = std::min(kBlock, n - first);
    const anomdiff::stats::TrackSet s = anomdiff::stats::brownian_tracks(
        count, t, 0.5, 1.0, seed + static_cast<std::uint64_t>(first));
    std::vector<double> buf(static_cast<std::size_t>(2 * t));
    for (const auto& track : s.tracks) {
      for (long k = 0; k < t; ++k) {
        buf[static_cast<std::size_t>(2 * k)] = track.x[static_cast<std::size_t>(k)];
        buf[static_cast<std::size_t>(2 * k + 1)] = track.y[static_cast<std::size_t>(k)];
      }
      f.write(reinterpret_cast<const char*>(buf.data()),
              static_cast<std::streamsize>(buf.size() * sizeof(double)));
    }
  }
  if (!f) throw std::runtime_error("cannot write " + file);
  return 0;
}

int msd(const std::string& file, long n, long t, const std::string& out, long n_use, long t_use) {
  std::ifstream f(file, std::ios::binary);
  if (!f) throw std::runtime_error("cannot read " + file);
  anomdiff::stats::TrackSet s;
  s.frame_dt = 1.0;
  s.n_frames = t_use;
  std::vector<double> buf(static_cast<std::size_t>(2 * t));
  for (long i = 0; i < n_use; ++i) {
    f.read(reinterpret_cast<char*>(buf.data()),
           static_cast<std::streamsize>(buf.size() * sizeof(double)));
    anomdiff::stats::Track tr;
    tr.id = i;
    for (long k = 0; k < t_use; ++k) {
      tr.x.push_back(buf[static_cast<std::size_t>(2 * k)]);
      tr.y.push_back(buf[static_cast<std::size_t>(2 * k + 1)]);
    }
    s.tracks.push_back(std::move(tr));
  }
  if (!f) throw std::runtime_error("short file " + file);
  (void)n;
  anomdiff::stats::MsdOptions o;
  o.kind = anomdiff::stats::MsdKind::kTimeAveraged;
  const auto start = Clock::now();
  const auto mx = anomdiff::stats::compute_msd(s, anomdiff::stats::Axis::kX, o);
  const auto my = anomdiff::stats::compute_msd(s, anomdiff::stats::Axis::kY, o);
  const double seconds = std::chrono::duration<double>(Clock::now() - start).count();
  std::vector<double> sum(mx.msd.size());
  for (std::size_t i = 0; i < sum.size(); ++i) sum[i] = mx.msd[i] + my.msd[i];
  write_raw(out, sum);
  std::printf("ours msd %ld tracks x %ld frames: %.3f s, peak memory %.0f MiB\n", n_use, t_use,
              seconds, peak_mib());
  return 0;
}

int likelihood(long n, double q) {
  std::mt19937_64 rng(3);
  std::vector<double> x(static_cast<std::size_t>(n));
  for (double& v : x) v = anomdiff::core::standard_normal(rng);
  const Eigen::Vector3d theta(q, 0.0, 0.34);  // s = 1.4
  namespace detail = anomdiff::stats::detail;
  for (const std::int64_t target : detail::series_kernel_targets()) {
    detail::force_series_kernel_target(target);
    std::printf("likelihood of %ld points at q = %g, %s:", n, q,
                detail::series_kernel_target().c_str());
    for (const bool hessian : {false, true}) {
      Eigen::Vector3d g;
      Eigen::Matrix3d H;
      double best = 1e300;
      for (int rep = 0; rep < 30; ++rep) {
        const auto start = Clock::now();
        (void)anomdiff::stats::qgaussian_negative_log_likelihood(x, theta, &g, 1,
                                                                 hessian ? &H : nullptr);
        best = std::min(best, std::chrono::duration<double>(Clock::now() - start).count());
      }
      std::printf(" %.2f ns a point %s the Hessian%s", best * 1e9 / static_cast<double>(n),
                  hessian ? "with" : "without", hessian ? "\n" : ";");
    }
  }
  detail::force_series_kernel_target(0);
  return 0;
}

int q_generate(const std::string& file, long n, double q, std::uint64_t seed) {
  std::mt19937_64 rng(seed);
  write_raw(file, anomdiff::nlde::sample(anomdiff::nlde::QGaussian(q, 0.0, 1.0), rng,
                                         static_cast<std::size_t>(n)));
  return 0;
}

int qfit(const std::string& file) {
  const std::vector<double> x = read_raw(file);
  anomdiff::stats::QFitOptions o;
  o.goodness_of_fit = false;  // the peers fit only
  const auto start = Clock::now();
  const anomdiff::stats::QGaussianFit f = anomdiff::stats::fit_qgaussian_ml(x, o);
  const double seconds = std::chrono::duration<double>(Clock::now() - start).count();
  std::printf(
      "ours qfit %zu samples: q = %.10f +- %.2e, location = %.10f, scale = %.10f, log L = %.10f "
      "(%s), "
      "%.3f s, peak memory %.0f MiB\n",
      x.size(), f.q, f.q_err, f.location, f.scale, f.log_likelihood, f.message.c_str(), seconds,
      peak_mib());
  return 0;
}

int fit(const std::string& file, const std::string& kind, int threads) {
  anomdiff::stats::FitOptions settings;
  settings.kind =
      kind == "aging" ? anomdiff::stats::MsdKind::kAging : anomdiff::stats::MsdKind::kTimeAveraged;
  settings.threads = threads;
  settings.read.threads = threads;
  const auto start = Clock::now();
  anomdiff::stats::ReadSummary summary;
  anomdiff::stats::TrackSet tracks =
      anomdiff::stats::read_trajectories(file, settings.read, &summary);
  const double read_seconds = std::chrono::duration<double>(Clock::now() - start).count();
  const anomdiff::stats::FitAnalysis a =
      anomdiff::stats::analyse_tracks(std::move(tracks), settings);
  const double seconds = std::chrono::duration<double>(Clock::now() - start).count();
  std::printf("ours fit %s (%s, read %.3f s): ", file.c_str(), kind.c_str(), read_seconds);
  for (const auto& r : a.axes) {
    std::printf("%s: gamma = %.15g, q = %.15g, q_err = %.6g, KS p = %.15g; ",
                anomdiff::stats::axis_name(r.axis), r.exponent.gamma, r.q_fit.q, r.q_fit.q_err,
                r.q_fit.ks.p_value);
  }
  std::printf("%.3f s, peak memory %.0f MiB\n", seconds, peak_mib());
  return 0;
}

// One frame at a time: memory is O(N) however many frames are written.
int fit_generate(const std::string& file,
                 long n,
                 long t,
                 std::uint64_t seed,
                 const std::string& format,
                 int precision) {
  const bool lammps = format == "lammps";
  if (!lammps && format != "csv") throw std::invalid_argument("FORMAT must be csv or lammps");
  std::FILE* f = std::fopen(file.c_str(), "wb");
  if (f == nullptr) throw std::runtime_error("cannot write " + file);
  std::mt19937_64 rng(seed);
  constexpr double kStep = 0.1;     // sd of one step per axis
  constexpr double kDrift = -0.02;  // mean y step per frame
  constexpr double kBox = 100.0;
  std::vector<double> x(static_cast<std::size_t>(n)), y(static_cast<std::size_t>(n));
  for (long i = 0; i < n; ++i) {
    x[static_cast<std::size_t>(i)] = kBox * anomdiff::core::uniform_open01(rng);
    y[static_cast<std::size_t>(i)] = kBox * anomdiff::core::uniform_open01(rng);
  }
  std::string out;
  char num[64];
  auto put = [&](double v) {
    const auto r = precision > 0 ? std::to_chars(num, num + sizeof num, v,
                                                 std::chars_format::general, precision)
                                 : std::to_chars(num, num + sizeof num, v);
    out.append(num, r.ptr);
  };
  if (!lammps) out += "id,t,x,y\n";
  for (long k = 0; k < t; ++k) {
    if (k > 0) {
      for (long i = 0; i < n; ++i) {
        x[static_cast<std::size_t>(i)] += kStep * anomdiff::core::standard_normal(rng);
        y[static_cast<std::size_t>(i)] += kDrift + kStep * anomdiff::core::standard_normal(rng);
      }
    }
    if (lammps) {
      out += "ITEM: TIMESTEP\n" + std::to_string(k) + "\nITEM: NUMBER OF ATOMS\n" +
             std::to_string(n) + "\nITEM: BOX BOUNDS ff ff pp\n-1000 1000\n-1000 1000\n-0.5 0.5\n" +
             "ITEM: ATOMS id type xu yu zu\n";
    }
    for (long j = 0; j < n; ++j) {
      const long i = lammps ? n - 1 - j : j;
      if (lammps) {
        out += std::to_string(i + 1) + " 1 ";
        put(x[static_cast<std::size_t>(i)]);
        out += ' ';
        put(y[static_cast<std::size_t>(i)]);
        out += " 0\n";
      } else {
        out += std::to_string(i + 1) + ',' + std::to_string(k) + ',';
        put(x[static_cast<std::size_t>(i)]);
        out += ',';
        put(y[static_cast<std::size_t>(i)]);
        out += '\n';
      }
      if (out.size() > (std::size_t{1} << 20)) {
        std::fwrite(out.data(), 1, out.size(), f);
        out.clear();
      }
    }
  }
  std::fwrite(out.data(), 1, out.size(), f);
  if (std::fclose(f) != 0) throw std::runtime_error("cannot write " + file);
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  try {
    const std::vector<std::string> a(argv + 1, argv + argc);
    if (a.size() == 5 && a[0] == "msd-generate")
      return msd_generate(a[1], std::stol(a[2]), std::stol(a[3]), std::stoull(a[4]));
    if ((a.size() == 5 || a.size() == 7) && a[0] == "msd") {
      const long n = std::stol(a[2]), t = std::stol(a[3]);
      return msd(a[1], n, t, a[4], a.size() == 7 ? std::stol(a[5]) : n,
                 a.size() == 7 ? std::stol(a[6]) : t);
    }
    if (a.size() == 5 && a[0] == "q-generate")
      return q_generate(a[1], std::stol(a[2]), std::stod(a[3]), std::stoull(a[4]));
    if (a.size() == 2 && a[0] == "qfit") return qfit(a[1]);
    if (a.size() == 3 && a[0] == "likelihood") return likelihood(std::stol(a[1]), std::stod(a[2]));
    if ((a.size() == 3 || a.size() == 4) && a[0] == "fit")
      return fit(a[1], a[2], a.size() == 4 ? std::stoi(a[3]) : 0);
    if ((a.size() == 6 || a.size() == 7) && a[0] == "fit-generate")
      return fit_generate(a[1], std::stol(a[2]), std::stol(a[3]), std::stoull(a[4]), a[5],
                          a.size() == 7 ? std::stoi(a[6]) : 0);
    std::fprintf(stderr, "usage: see the header of bench/stats_bench.cpp\n");
    return 2;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "stats_bench: %s\n", e.what());
    return 1;
  }
}
