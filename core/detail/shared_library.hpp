// A shared library opened at run time (dlopen) rather than linked: what the HDF5 loader
// (core/detail/hdf5_library.hpp) and the campaign's MPI loader
// (validation/campaign/mpi_library.hpp) share.
#pragma once

#include <string>

namespace anomdiff::core::detail {

// dlopen(soname, flags), else dlopen(path, flags): the loader's search path first, as a linked
// library would be found, then the file configure saw (a library outside that path). Throws
// std::runtime_error("cannot load " + what + ": " + both reasons) when neither opens.
[[nodiscard]] void* open_shared_library(const char* soname,
                                        const char* path,
                                        int flags,
                                        const std::string& what);

// dlsym(handle, name); throws std::runtime_error(library + " lacks " + name + ": " + reason).
[[nodiscard]] void* shared_library_symbol(void* handle,
                                          const char* name,
                                          const std::string& library);

}  // namespace anomdiff::core::detail
