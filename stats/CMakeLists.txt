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
    qgaussian_fit.cpp
    q_gamma_link.cpp
    track_bootstrap.cpp
    fit_analysis.cpp
    interval_coverage.cpp
  DEPENDS anomdiff::core anomdiff::nlde Eigen3::Eigen Boost::headers GSL::gsl PkgConfig::FFTW3 Threads::Threads
    ZLIB::ZLIB
  PACKAGES "Eigen3 3.4 CONFIG" "Boost 1.74" "GSL" "pkg-config:FFTW3:fftw3" "Threads" "ZLIB"
  PC_REQUIRES eigen3 gsl fftw3 zlib
  PC_CFLAGS -pthread
  PC_LIBS -pthread)

# The H5MD reader reaches HDF5 through core's loader (core/detail/hdf5_library.hpp): its headers
# only, no link.
target_include_directories(anomdiff_stats SYSTEM PRIVATE ${ANOMDIFF_HDF5_INCLUDE_DIRS})
