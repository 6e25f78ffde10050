// HDF5 opened on first use (core/detail/hdf5_library.hpp): the table's identifiers are the ones
// the library's own macros give (this test links HDF5 and uses them, the case of a copy-relocated
// variable that a lookup through the library's handle would miss), and its functions work on a
// file.
#include "core/detail/hdf5_library.hpp"

#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <string>

namespace anomdiff::core::detail {
namespace {

TEST(Hdf5Library, IdentifiersAreThoseOfTheLibrarysMacros) {
  const Hdf5Library& h5 = hdf5();
  EXPECT_EQ(h5.native_double, H5T_NATIVE_DOUBLE);
  EXPECT_EQ(h5.native_int, H5T_NATIVE_INT);
  EXPECT_EQ(h5.native_int64, H5T_NATIVE_INT64);
  EXPECT_EQ(h5.native_llong, H5T_NATIVE_LLONG);
  EXPECT_EQ(h5.c_string, H5T_C_S1);
  EXPECT_EQ(h5.dataset_create_class, H5P_DATASET_CREATE);
  EXPECT_EQ(Hdf5Library::kReadOnly, H5F_ACC_RDONLY);
  EXPECT_EQ(Hdf5Library::kTruncate, H5F_ACC_TRUNC);
  EXPECT_EQ(&hdf5(), &h5);  // loaded once
}

TEST(Hdf5Library, WritesAndReadsADatasetThroughTheTable) {
  const Hdf5Library& h5 = hdf5();
  const std::filesystem::path file = std::filesystem::temp_directory_path() /
                                     ("anomdiff-hdf5-library-" + std::to_string(getpid()) + ".h5");
  const double written[3] = {1.5, -2.25, 1e300};
  const hsize_t n = 3;
  const hid_t f = h5.H5Fcreate(file.c_str(), Hdf5Library::kTruncate, H5P_DEFAULT, H5P_DEFAULT);
  ASSERT_GE(f, 0);
  const hid_t space = h5.H5Screate_simple(1, &n, nullptr);
  const hid_t set =
      h5.H5Dcreate2(f, "v", h5.native_double, space, H5P_DEFAULT, H5P_DEFAULT, H5P_DEFAULT);
  ASSERT_GE(set, 0);
  EXPECT_GE(h5.H5Dwrite(set, h5.native_double, H5S_ALL, H5S_ALL, H5P_DEFAULT, written), 0);
  h5.H5Dclose(set);
  h5.H5Sclose(space);
  h5.H5Fclose(f);

  const hid_t g = h5.H5Fopen(file.c_str(), Hdf5Library::kReadOnly, H5P_DEFAULT);
  ASSERT_GE(g, 0);
  const hid_t again = h5.H5Dopen2(g, "v", H5P_DEFAULT);
  double read[3] = {0, 0, 0};
  EXPECT_GE(h5.H5Dread(again, h5.native_double, H5S_ALL, H5S_ALL, H5P_DEFAULT, read), 0);
  h5.H5Dclose(again);
  h5.H5Fclose(g);
  std::filesystem::remove(file);
  for (int i = 0; i < 3; ++i) EXPECT_EQ(read[i], written[i]);
}

}  // namespace
}  // namespace anomdiff::core::detail
