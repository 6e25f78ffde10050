# An outside project that uses the installed NLDE solver (docs/consuming.md):
#   cmake -S docs/examples/consumer -B build-consumer -DCMAKE_PREFIX_PATH=<anomdiff prefix>
# The default test package.find_package builds and runs it against a fresh install.
cmake_minimum_required(VERSION 3.25)
project(anomdiff_nlde_consumer LANGUAGES CXX)

find_package(anomdiff 0.1 CONFIG REQUIRED COMPONENTS nlde)  # finds SUNDIALS and Boost.Math only

add_executable(nlde_example ../nlde_example.cpp)
target_link_libraries(nlde_example PRIVATE anomdiff::nlde)  # brings C++20 and the headers
