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

namespace anomdiff::core::detail {

struct Hdf5Library {
  // Functions, under their HDF5 names (the versioned ones where hdf5.h maps a name to one).
  decltype(&::H5Aclose) H5Aclose;
  decltype(&::H5Acreate2) H5Acreate2;
  decltype(&::H5Aexists) H5Aexists;
  decltype(&::H5Aopen) H5Aopen;
  decltype(&::H5Aread) H5Aread;
  decltype(&::H5Awrite) H5Awrite;
  decltype(&::H5Dclose) H5Dclose;
  decltype(&::H5Dcreate2) H5Dcreate2;
  decltype(&::H5Dget_space) H5Dget_space;
  decltype(&::H5Dopen2) H5Dopen2;
  decltype(&::H5Dread) H5Dread;
  decltype(&::H5Dwrite) H5Dwrite;
  decltype(&::H5Eget_auto2) H5Eget_auto2;
  decltype(&::H5Eset_auto2) H5Eset_auto2;
  decltype(&::H5Fclose) H5Fclose;
  decltype(&::H5Fcreate) H5Fcreate;
  decltype(&::H5Fflush) H5Fflush;
  decltype(&::H5Fopen) H5Fopen;
  decltype(&::H5Gclose) H5Gclose;
  decltype(&::H5Gcreate2) H5Gcreate2;
  decltype(&::H5Gget_info) H5Gget_info;
  decltype(&::H5Gopen2) H5Gopen2;
  decltype(&::H5Lcreate_hard) H5Lcreate_hard;
  decltype(&::H5Lexists) H5Lexists;
  decltype(&::H5Lget_name_by_idx) H5Lget_name_by_idx;
  decltype(&::H5Pclose) H5Pclose;
  decltype(&::H5Pcreate) H5Pcreate;
  decltype(&::H5Pset_chunk) H5Pset_chunk;
  decltype(&::H5Pset_deflate) H5Pset_deflate;
  decltype(&::H5Pset_fill_value) H5Pset_fill_value;
  decltype(&::H5Sclose) H5Sclose;
  decltype(&::H5Screate) H5Screate;
  decltype(&::H5Screate_simple) H5Screate_simple;
  decltype(&::H5Sget_simple_extent_dims) H5Sget_simple_extent_dims;
  decltype(&::H5Sget_simple_extent_ndims) H5Sget_simple_extent_ndims;
  decltype(&::H5Sselect_hyperslab) H5Sselect_hyperslab;
  decltype(&::H5Tclose) H5Tclose;
  decltype(&::H5Tcopy) H5Tcopy;
  decltype(&::H5Tset_size) H5Tset_size;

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
