# The discrete-element silo (issue: dem). Depends on nothing else of ours but core.
anomdiff_module(dem
  SOURCES
    params.cpp
    time_step.cpp
    particles.cpp
    neighbor_list.cpp
    forces.cpp
    integrator.cpp
    system.cpp
    floor.cpp
    silo.cpp
    free_surface.cpp
    reinsertion.cpp
    simulation.cpp
    config_json.cpp
    silo_outputs.cpp
    checkpoint.cpp
    run_silo.cpp
    run_start.cpp
    silo_summary.cpp
    summary_json.cpp
    flow_intermittency.cpp
    pile.cpp
    memory_estimate.cpp
    velocity_field_plot.cpp
    velocity_field_average.cpp
    h5md_writer.cpp
  DEPENDS anomdiff::core OpenMP::OpenMP_CXX nlohmann_json::nlohmann_json PkgConfig::ANOMDIFF_HDF5
  PACKAGES "OpenMP COMPONENTS CXX" "nlohmann_json 3.10" "pkg-config:ANOMDIFF_HDF5:hdf5"
  PC_REQUIRES nlohmann_json hdf5
  PC_CFLAGS -fopenmp
  PC_LIBS -fopenmp)
