// A LAMMPS-made silo run (validation/cases/lammps_run_data.hpp) read into the data an anomdiff
// run gives, on a hand-made deck directory whose every derived number is worked out here: the
// window centred at the grains' mean height at the opening, the velocity field binned and
// windowed as SiloOutputs does it (the opening's sample in window 0, the sample at a window's
// end in that window), the exits binned per flow_bin; and refusals of a truncated dump, of
// frames not sample_dt apart and of a dump without ITEM: TIME. find_silo_runs finds the run, and
// passes it by while its log does not say the discharge is done.
#include "validation/cases/lammps_run_data.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <fstream>
#include <stdexcept>
#include <string>

#include "dem/config_json.hpp"
#include "dem/flow_intermittency.hpp"
#include "dem/run_silo.hpp"
#include "dem/silo.hpp"
#include "tests/testing/temp_dir_test.hpp"
#include "validation/validate.hpp"

namespace anomdiff::validation {
namespace {

class LammpsRunData : public testing::TempDirTest {
 protected:
  void SetUp() override {
    TempDirTest::SetUp();
    config_.silo.grains = 2;
    config_.silo.width = 8.0;
    config_.silo.orifice = 3.8;
    config_.protocol.seed = 7;
    config_.protocol.discharge_time = 2.0;  // 16000 steps of 1.25e-4
    config_.output.sample_dt = 0.5;         // 4000 steps: frames k = 0 .. 4
    config_.output.field_window = 1.0;      // 8000 steps: windows 0 (k = 0, 1, 2) and 1 (k = 3, 4)
    config_.output.field_cell = 2.0;
    config_.output.flow_bin = 1.0;
    std::ofstream(dir_ / "config.json") << dem::config_json_text(config_);
    std::ofstream(dir_ / "exits.txt") << "0.25 2\n1 1\n1.5 3\n";
    std::ofstream(dir_ / "discharge.log")
        << "LAMMPS (7 Jan 2022)\ndischarge done: 16000 steps, 2 atoms\n";
  }

  // Grain 1 rests in cell (0, 0) with v_y = -1; grain 2 falls through cell (2, 1) with
  // v_y = -k (frame k). Frames at t = k sample_dt for k in `frames`.
  void write_dump(std::initializer_list<int> frames, bool with_time = true) {
    std::ofstream out(dir_ / "trajectories.lammpstrj");
    for (int k : frames) {
      if (with_time) out << "ITEM: TIME\n" << 0.5 * k << "\n";
      out << "ITEM: TIMESTEP\n"
          << 4000 * k << "\nITEM: NUMBER OF ATOMS\n2\nITEM: BOX BOUNDS ff ff pp\n-4 4\n-2 30\n"
          << "-0.5 0.5\nITEM: ATOMS id type x y vx vy radius mass\n"
          << "1 1 -3 1 0 -1 0.5 1\n"
          << "2 1 1.5 " << 3.5 - 0.01 * k << " 0 " << -k << " 0.5 1\n";
    }
  }

  dem::SiloConfig config_;
};

TEST_F(LammpsRunData, GivesTheWindowFieldFlowAndTracksAnAnomdiffRunWould) {
  write_dump({0, 1, 2, 3, 4});
  ASSERT_TRUE(is_lammps_run(dir_));
  const RunData run = read_lammps_run(dir_);
  EXPECT_EQ(run.duration, 2.0);
  // Window: 20 x 20 d centred at x = 0 and at the mean height (1 + 3.5) / 2 at the opening.
  EXPECT_DOUBLE_EQ(run.window.x0, -10.0);
  EXPECT_DOUBLE_EQ(run.window.x1, 10.0);
  EXPECT_DOUBLE_EQ(run.window.y0, 2.25 - 10.0);
  EXPECT_DOUBLE_EQ(run.window.y1, 2.25 + 10.0);
  EXPECT_EQ(run.follow_time, config_.output.follow_time);
  // Field: 4 cells across, ceil((1.2 fill_height + 2) / 2) up, two complete windows.
  const double top = 1.2 * dem::build_silo(config_.silo, config_.protocol).fill_height + 2.0;
  const auto ny = static_cast<std::size_t>(std::ceil(top / 2.0));
  ASSERT_EQ(run.field.size(), 2 * 4 * ny);
  auto cell = [&](long w, int cx, int cy) { return run.field[(w * ny + cy) * 4 + cx]; };
  EXPECT_EQ(cell(0, 0, 0).samples, 3);  // k = 0, 1, 2
  EXPECT_EQ(cell(0, 0, 0).vy, -1.0);
  EXPECT_EQ(cell(0, 0, 0).x, -3.0);
  EXPECT_EQ(cell(0, 0, 0).y, 1.0);
  EXPECT_EQ(cell(0, 0, 0).t_start, 0.0);
  EXPECT_EQ(cell(0, 0, 0).t_end, 1.0);
  EXPECT_EQ(cell(0, 2, 1).samples, 3);
  EXPECT_EQ(cell(0, 2, 1).vy, -1.0);  // (0 + 1 + 2) / 3
  EXPECT_EQ(cell(1, 2, 1).samples, 2);
  EXPECT_EQ(cell(1, 2, 1).vy, -3.5);  // (3 + 4) / 2
  EXPECT_EQ(cell(1, 2, 1).t_start, 1.0);
  EXPECT_EQ(cell(1, 1, 1).samples, 0);
  long samples = 0;
  for (const auto& row : run.field) samples += row.samples;
  EXPECT_EQ(samples, 10);  // every sample of both grains counted once
  // Flow: t = 0.25 and t = 1 (the end of bin 0, as run_silo bins an exit at t = 1) in bin 0.
  ASSERT_EQ(run.flow.size(), 2u);
  EXPECT_EQ(run.flow[0].discharged, 3);
  EXPECT_EQ(run.flow[1].discharged, 3);
  EXPECT_EQ(run.flow[1].t_end, 2.0);
  EXPECT_FALSE(run.has_exit_times);
  // Tracks: both grains, five frames 0.5 tau apart.
  ASSERT_EQ(run.tracks.tracks.size(), 2u);
  EXPECT_EQ(run.tracks.n_frames, 5);
  EXPECT_DOUBLE_EQ(run.tracks.frame_dt, 0.5);
  // The campaign scan finds it under its orifice; the report's settings say LAMMPS made it.
  const auto runs = find_silo_runs(dir_.parent_path() / dir_.filename());
  ASSERT_EQ(runs.size(), 1u);
  EXPECT_EQ(runs.begin()->first, 3.8);
  const RunInfo info = read_run_info(dir_);
  EXPECT_TRUE(info.lammps);
  EXPECT_EQ(info.seed, 7u);
  EXPECT_EQ(info.grains, 2);
}

std::string refusal(const std::filesystem::path& dir) {
  try {
    (void)read_lammps_run(dir);
  } catch (const std::invalid_argument& e) {
    return e.what();
  }
  return "";
}

TEST_F(LammpsRunData, RefusesAShortDumpMissingFramesAndAMissingTimeAndSkipsARunningOne) {
  write_dump({0, 1, 2, 3});
  EXPECT_NE(refusal(dir_).find("a truncated dump"), std::string::npos) << refusal(dir_);
  write_dump({0, 1, 3, 4});
  EXPECT_NE(refusal(dir_).find("where frame 2 of sample_dt"), std::string::npos) << refusal(dir_);
  write_dump({0, 1, 2, 3, 4}, false);
  EXPECT_NE(refusal(dir_).find("without ITEM: TIME"), std::string::npos) << refusal(dir_);
  std::ofstream(dir_ / "discharge.log") << "LAMMPS (7 Jan 2022)\nStep Atoms\n";  // still running
  EXPECT_FALSE(is_lammps_run(dir_));  // not a run yet: the campaign scan passes it by
  EXPECT_TRUE(find_silo_runs(dir_).empty());
}

// The reader against SiloOutputs itself: an anomdiff run whose trajectory window holds the whole
// silo writes every grain into its trajectories.lammpstrj (id x y vx vy radius, ITEM: TIME), so
// that dump, the run's config.json and its exits as "t 1" lines make a deck directory; read as
// a LAMMPS run it must give the velocity field, the flow bins and the window the run wrote
// (to the 10 digits its files keep).
TEST_F(LammpsRunData, ReproducesTheFilesOfAnAnomdiffRunFromItsOwnDump) {
  dem::SiloConfig c;
  c.silo.grains = 150;
  c.silo.width = 14.0;
  c.silo.orifice = 6.0;
  c.protocol.seed = 3;
  c.protocol.discharge_time = 3.0;
  c.protocol.max_preparation_time = 40.0;
  c.output.window_width = 100.0;  // the whole silo, so the dump holds every grain
  c.output.window_height = 400.0;
  c.output.field_window = 1.0;
  c.output.png = false;
  c.output.quiet = true;
  dem::RunSiloOptions options;
  options.out_dir = dir_ / "run";
  (void)dem::run_silo(c, options);
  const std::filesystem::path deck = dir_ / "deck";
  std::filesystem::create_directories(deck);
  std::filesystem::copy_file(options.out_dir / "config.json", deck / "config.json");
  std::ofstream(deck / "discharge.log") << "discharge done: as LAMMPS ends its log\n";
  std::filesystem::copy_file(options.out_dir / "trajectories.lammpstrj",
                             deck / "trajectories.lammpstrj");
  {
    std::ofstream exits(deck / "exits.txt");
    for (double t : dem::read_exit_times(options.out_dir / "exits.csv")) {
      char line[40];
      std::snprintf(line, sizeof line, "%.17g 1\n", t);  // the time exits.csv gave, exactly
      exits << line;
    }
  }
  const RunData ours = read_run(options.out_dir);
  const RunData theirs = read_lammps_run(deck);
  ASSERT_EQ(ours.field.size(), theirs.field.size());
  long samples = 0;
  for (std::size_t k = 0; k < ours.field.size(); ++k) {
    EXPECT_EQ(ours.field[k].window, theirs.field[k].window) << k;
    EXPECT_EQ(ours.field[k].samples, theirs.field[k].samples) << k;
    EXPECT_NEAR(ours.field[k].vy, theirs.field[k].vy, 1e-9 * (1.0 + std::abs(ours.field[k].vy)))
        << k;  // the CSV keeps 10 significant digits, the dump's velocities too
    EXPECT_EQ(ours.field[k].x, theirs.field[k].x) << k;
    EXPECT_EQ(ours.field[k].y, theirs.field[k].y) << k;
    samples += ours.field[k].samples;
  }
  EXPECT_GT(samples, 150 * 50);  // every grain, every sample of 3 tau
  ASSERT_EQ(ours.flow.size(), theirs.flow.size());
  long exited = 0;
  for (std::size_t k = 0; k < ours.flow.size(); ++k) {
    EXPECT_EQ(ours.flow[k].discharged, theirs.flow[k].discharged) << k;
    exited += ours.flow[k].discharged;
  }
  EXPECT_GT(exited, 0);
  EXPECT_NEAR(ours.window.y0, theirs.window.y0, 1e-8);
  EXPECT_NEAR(ours.window.y1, theirs.window.y1, 1e-8);
  EXPECT_EQ(ours.window.x0, theirs.window.x0);
  EXPECT_EQ(ours.tracks.tracks.size(), theirs.tracks.tracks.size());
}

}  // namespace
}  // namespace anomdiff::validation
