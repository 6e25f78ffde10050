// The HDF5 C library, opened on first use (dlopen) instead of linked into every program.
//
// Why: Debian's HDF5 is the MPI build, and linking it loads about forty shared objects (Open MPI,
// curl, GnuTLS, Kerberos, LDAP) into every process: `anomdiff --version` took 24.0 ms linked
// and takes 13.8 ms without it (perf stat -r 20), a tenth of a 1000 x 500 `anomdiff fit`.
// Only the H5MD reader (stats/h5md_reader.cpp) and writer (dem/h5md_writer.cpp) use HDF5, so
// they reach it through this table, which costs nothing until an H5MD file is read or written.
//
// hdf5.h is included for the types and the plain constants (H5P_DEFAULT, H5S_ALL, ...); its
// identifier macros (H5T_NATIVE_DOUBLE, H5P_DATASET_CREATE, H5F_ACC_RDONLY, ...) expand to
// references to the library's globals and to H5open/H5check, and must not be used: the members
// below stand for them. A program that used one would fail to link (nothing links HDF5), which
// is the check that none slipped in.
#pragma once

#include <hdf5.h>

// The functions used, under their HDF5 names (the versioned ones where hdf5.h maps a name to
// one): one list, for the table's members and for what hdf5() loads into them.
#define ANOMDIFF_HDF5_FUNCTIONS(X) \
  X(H5Aclose)                      \
  X(H5Acreate2)                    \
  X(H5Aexists)                     \
  X(H5Aopen)                       \
  X(H5Aread)                       \
  X(H5Awrite)                      \
  X(H5Dclose)                      \
  X(H5Dcreate2)                    \
  X(H5Dget_space)                  \
  X(H5Dopen2)                      \
  X(H5Dread)                       \
  X(H5Dwrite)                      \
  X(H5Eget_auto2)                  \
  X(H5Eset_auto2)                  \
  X(H5Fclose)                      \
  X(H5Fcreate)                     \
  X(H5Fflush)                      \
  X(H5Fopen)                       \
  X(H5Gclose)                      \
  X(H5Gcreate2)                    \
  X(H5Gget_info)                   \
  X(H5Gopen2)                      \
  X(H5Lcreate_hard)                \
  X(H5Lexists)                     \
  X(H5Lget_name_by_idx)            \
  X(H5Pclose)                      \
  X(H5Pcreate)                     \
  X(H5Pset_chunk)                  \
  X(H5Pset_deflate)                \
  X(H5Pset_fill_value)             \
  X(H5Sclose)                      \
  X(H5Screate)                     \
  X(H5Screate_simple)              \
  X(H5Sget_simple_extent_dims)     \
  X(H5Sget_simple_extent_ndims)    \
  X(H5Sselect_hyperslab)           \
  X(H5Tclose)                      \
  X(H5Tcopy)                       \
  X(H5Tset_size)

namespace anomdiff::core::detail {

struct Hdf5Library {
#define ANOMDIFF_HDF5_MEMBER(name) decltype(&::name) name;
  ANOMDIFF_HDF5_FUNCTIONS(ANOMDIFF_HDF5_MEMBER)
#undef ANOMDIFF_HDF5_MEMBER

  // The library's predefined identifiers, read after H5open (what the macros of the same names
  // in capitals evaluate to).
  hid_t native_double = -1, native_int = -1, native_int64 = -1, native_llong = -1;
  hid_t c_string = -1;              // H5T_C_S1
  hid_t dataset_create_class = -1;  // H5P_DATASET_CREATE
  // H5F_ACC_RDONLY and H5F_ACC_TRUNC without the version check their macros call.
  static constexpr unsigned kReadOnly = 0x0000u, kTruncate = 0x0002u;
};

// The table, the library opened and H5open called on the first call (thread-safe). Throws
// std::runtime_error naming the library and the reason when it cannot be opened or lacks a
// symbol; later calls try again.
const Hdf5Library& hdf5();

}  // namespace anomdiff::core::detail
