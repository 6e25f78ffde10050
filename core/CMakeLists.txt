# What every module needs and none owns (docs/architecture.md): the error types the CLI maps to
# exit codes, and the portable random variates. Depends on nothing.
anomdiff_module(core
  SOURCES
    errors.cpp
    portable_random.cpp)
