# FFTW through pkg-config: Debian's FFTW3Config.cmake refers to files it does not ship.
find_package(PkgConfig REQUIRED)
pkg_check_modules(FFTW3 REQUIRED IMPORTED_TARGET fftw3)

anomdiff_module(stats
  SOURCES
    kolmogorov_smirnov.cpp
    log_lags.cpp
    input_error.cpp
    line_reader.cpp
    input_source.cpp
    number_parsing.cpp
    sample_collector.cpp
    csv_reader.cpp
    lammps_reader.cpp
    xyz_reader.cpp
    h5md_reader.cpp
    trajectory_reader.cpp
    fft_autocorrelation.cpp
    msd.cpp
    streaming_msd.cpp
    synthetic_tracks.cpp
    drift.cpp
    anomalous_exponent.cpp
    anderson_darling.cpp
    displacement_pdf.cpp
    qgaussian_cdf_table.cpp
    likelihood_series_kernel.cpp
    qgaussian_fit.cpp
    q_gamma_link.cpp
    track_bootstrap.cpp
    fit_analysis.cpp
    interval_coverage.cpp
  DEPENDS anomdiff::core anomdiff::nlde Eigen3::Eigen Boost::headers GSL::gsl PkgConfig::FFTW3 Threads::Threads
    ZLIB::ZLIB hwy::hwy
  PACKAGES "Eigen3 3.4 CONFIG" "Boost 1.74" "GSL" "pkg-config:FFTW3:fftw3" "Threads" "ZLIB" "hwy"
  PC_REQUIRES eigen3 gsl fftw3 zlib libhwy
  PC_CFLAGS -pthread
  PC_LIBS -pthread)

# The H5MD reader reaches HDF5 through core's loader (core/detail/hdf5_library.hpp): its headers
# only, no link.
target_include_directories(anomdiff_stats SYSTEM PRIVATE ${ANOMDIFF_HDF5_INCLUDE_DIRS})

# The likelihood's series kernel runs on every Highway target (likelihood_series_kernel.hpp): the
# one-point code's digits on each need the same IEEE operations per lane, so no fused
# multiply-adds, in the kernel nor in the one-point code it must equal. (-Wno-psabi: GCC's note on
# how 32- and 64-byte vectors are passed concerns no interface here.)
set_source_files_properties(likelihood_series_kernel.cpp qgaussian_fit.cpp PROPERTIES
  COMPILE_OPTIONS "-ffp-contract=off;-Wno-psabi")
