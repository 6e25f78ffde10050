#include "core/detail/shared_library.hpp"

#include <dlfcn.h>

#include <stdexcept>

namespace anomdiff::core::detail {

namespace {

std::string last_dl_error() {
  const char* e = dlerror();
  return e != nullptr ? e : "unknown reason";
}

}  // namespace

void* open_shared_library(const char* soname,
                          const char* path,
                          int flags,
                          const std::string& what) {
  if (void* h = dlopen(soname, flags)) return h;
  const std::string by_name = last_dl_error();
  if (void* h = dlopen(path, flags)) return h;
  throw std::runtime_error("cannot load " + what + ": " + by_name + "; " + last_dl_error());
}

void* shared_library_symbol(void* handle, const char* name, const std::string& library) {
  dlerror();
  void* s = dlsym(handle, name);
  if (s == nullptr) throw std::runtime_error(library + " lacks " + name + ": " + last_dl_error());
  return s;
}

}  // namespace anomdiff::core::detail
