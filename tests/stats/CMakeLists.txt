anomdiff_test_suite(stats
  SOURCES
    kolmogorov_smirnov_test.cpp
    line_reader_test.cpp
    trajectory_reader_test.cpp
    input_source_test.cpp
    xyz_reader_test.cpp
    h5md_reader_test.cpp
    msd_test.cpp
    displacement_pdf_test.cpp
    log_lags_test.cpp
    anomalous_exponent_test.cpp
    qgaussian_cdf_table_test.cpp
    likelihood_series_kernel_test.cpp
    qgaussian_fit_test.cpp
    q_gamma_link_test.cpp
    track_bootstrap_test.cpp
    interval_coverage_test.cpp
    one_axis_read_test.cpp
    side_by_side_axes_test.cpp
    streaming_msd_test.cpp
  DEPENDS anomdiff::stats Boost::headers ZLIB::ZLIB
    PkgConfig::ANOMDIFF_HDF5)  # h5md_reader_test writes its files with HDF5 itself

option(ANOMDIFF_FUZZ "Build the libFuzzer targets of the trajectory readers (clang only)" OFF)
if(ANOMDIFF_FUZZ)
  add_subdirectory(fuzz)
endif()
