// cli/field_flags.hpp: module messages name options fields; the command line names flags.
#include "cli/field_flags.hpp"

#include <gtest/gtest.h>

namespace anomdiff::cli {
namespace {

TEST(FieldFlags, NamesTheFlagOfEachFieldWhereverItStands) {
  EXPECT_EQ(with_flag_names("fit: FitOptions.bootstrap = -1 is invalid: must be >= 0"),
            "fit: --bootstrap = -1 is invalid: must be >= 0");
  EXPECT_EQ(with_flag_names("RunSiloOptions.resume d: not a directory"),
            "--resume d: not a directory");
  EXPECT_EQ(with_flag_names("use the track bootstrap (FitOptions.bootstrap)"),
            "use the track bootstrap (--bootstrap)");
  EXPECT_EQ(with_flag_names("RunSiloOptions.out_dir d: already holds a run (config.json); use "
                            "RunSiloOptions.resume d or another directory"),
            "--out d: already holds a run (config.json); use --resume d or another directory");
  EXPECT_EQ(with_flag_names("set ReadOptions.max_jump."), "set --max-jump.");
}

TEST(FieldFlags, LeavesOtherWordsAlone) {
  // A field inside a longer name, or followed by more of a name, is not the field.
  EXPECT_EQ(with_flag_names("MyFitSettings.bootstrap"), "MyFitSettings.bootstrap");
  EXPECT_EQ(with_flag_names("FitOptions.bootstrap_count"), "FitOptions.bootstrap_count");
  EXPECT_EQ(with_flag_names("FitOptions.lags.x"), "FitOptions.lags.x");
  EXPECT_EQ(with_flag_names("a file a.csv: bad value"), "a file a.csv: bad value");
  EXPECT_EQ(with_flag_names(""), "");
}

}  // namespace
}  // namespace anomdiff::cli
