# What every module needs and none owns (docs/architecture.md): the error types the CLI maps to
# exit codes, the portable random variates, the SIGINT/SIGTERM scopes, the atomic file writer,
# the one gnuplot runner, locale-independent number parsing, the thread count. Depends on
# nothing.
anomdiff_module(core
  SOURCES
    errors.cpp
    portable_random.cpp
    stop_signals.cpp
    atomic_file.cpp
    gnuplot_runner.cpp
    number_parsing.cpp)
