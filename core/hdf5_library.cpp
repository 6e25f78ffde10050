#include "core/detail/hdf5_library.hpp"

#include <dlfcn.h>

#include <stdexcept>
#include <string>

#include "core/detail/shared_library.hpp"

// Set by core/CMakeLists.txt from the library pkg-config found at configure time.
#ifndef ANOMDIFF_HDF5_SONAME
#error "ANOMDIFF_HDF5_SONAME (the HDF5 library's soname) is not defined"
#endif
#ifndef ANOMDIFF_HDF5_PATH
#error "ANOMDIFF_HDF5_PATH (the HDF5 library's file) is not defined"
#endif

namespace anomdiff::core::detail {

namespace {

void* open_library() {
  return open_shared_library(ANOMDIFF_HDF5_SONAME, ANOMDIFF_HDF5_PATH, RTLD_NOW | RTLD_LOCAL,
                             "the HDF5 library (needed for H5MD files)");
}

class Loader {
 public:
  explicit Loader(void* handle) : handle_(handle) {}

  template <class Pointer>
  void function(Pointer& slot, const char* name) {
    slot = reinterpret_cast<Pointer>(symbol(name));
  }
  // A variable is looked up among the process's global symbols first: a program linked with
  // HDF5 that uses one of its macros (our tests do) holds a copy-relocated instance of the
  // variable, which the library itself then uses, while the handle's lookup would give the
  // library's own, never initialised, instance.
  hid_t identifier(const char* name) {
    if (const void* global = dlsym(RTLD_DEFAULT, name)) return *static_cast<const hid_t*>(global);
    return *static_cast<const hid_t*>(symbol(name));
  }

 private:
  void* symbol(const char* name) {
    return shared_library_symbol(handle_, name,
                                 std::string("the HDF5 library ") + ANOMDIFF_HDF5_SONAME);
  }

  void* handle_;
};

Hdf5Library load() {
  // Never closed: HDF5 keeps its state until the process ends (its own atexit handler).
  Loader in(open_library());
  Hdf5Library h;
#define ANOMDIFF_HDF5_LOAD(name) in.function(h.name, #name);
  ANOMDIFF_HDF5_FUNCTIONS(ANOMDIFF_HDF5_LOAD)
#undef ANOMDIFF_HDF5_LOAD
  // The identifiers are set by H5open (the macros call it before every use for that reason).
  decltype(&::H5open) open = nullptr;
  in.function(open, "H5open");
  if (open() < 0) throw std::runtime_error("H5open failed");
  // What the macros' H5check does, as an error instead of an abort: the structures and
  // constants of hdf5.h must be those of the library loaded.
  decltype(&::H5get_libversion) version = nullptr;
  in.function(version, "H5get_libversion");
  unsigned major = 0, minor = 0, release = 0;
  version(&major, &minor, &release);
  if (major != H5_VERS_MAJOR || minor != H5_VERS_MINOR) {
    throw std::runtime_error("the HDF5 library loaded is " + std::to_string(major) + "." +
                             std::to_string(minor) + "." + std::to_string(release) +
                             ", built against the headers of " H5_VERS_INFO);
  }
  h.native_double = in.identifier("H5T_NATIVE_DOUBLE_g");
  h.native_int = in.identifier("H5T_NATIVE_INT_g");
  h.native_int64 = in.identifier("H5T_NATIVE_INT64_g");
  h.native_llong = in.identifier("H5T_NATIVE_LLONG_g");
  h.c_string = in.identifier("H5T_C_S1_g");
  h.dataset_create_class = in.identifier("H5P_CLS_DATASET_CREATE_ID_g");
  return h;
}

}  // namespace

const Hdf5Library& hdf5() {
  static const Hdf5Library library = load();
  return library;
}

}  // namespace anomdiff::core::detail
