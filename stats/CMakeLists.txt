# FFTW through pkg-config: Debian's FFTW3Config.cmake refers to files it does not ship.
find_package(PkgConfig REQUIRED)
pkg_check_modules(FFTW3 REQUIRED IMPORTED_TARGET fftw3)

anomdiff_module(stats
  SOURCES
    kolmogorov_smirnov.cpp
    input_error.cpp
    line_reader.cpp
    number_parsing.cpp
    sample_collector.cpp
    csv_reader.cpp
    lammps_reader.cpp
    trajectory_reader.cpp
    fft_autocorrelation.cpp
    msd.cpp
    synthetic_tracks.cpp
    drift.cpp
    anomalous_exponent.cpp
    anderson_darling.cpp
    displacement_pdf.cpp
    qgaussian_cdf_table.cpp
    qgaussian_fit.cpp
    q_gamma_link.cpp
    track_bootstrap.cpp
    fit_analysis.cpp
    interval_coverage.cpp
  DEPENDS anomdiff::nlde Eigen3::Eigen Boost::headers GSL::gsl PkgConfig::FFTW3 Threads::Threads)
