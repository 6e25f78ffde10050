// Writes the checkpoint fuzzer's seeds: a small valid checkpoint (odd first byte: its body, the
// harness adds the checksum) and the same as a whole file (even first byte).
//   make_checkpoint_seed DIR
#include <fstream>
#include <string>

#include "dem/checkpoint.hpp"

int main(int argc, char** argv) {
  if (argc != 2) return 2;
  anomdiff::dem::Checkpoint c;
  c.config_json = "{\"silo\": {\"grains\": 2}}\n";
  auto& p = c.simulation.particles;
  for (int k = 0; k < 2; ++k) {
    p.x.push_back(k);
    p.y.push_back(1);
    p.vx.push_back(0);
    p.vy.push_back(0);
    p.omega.push_back(0);
    p.fx.push_back(0);
    p.fy.push_back(0);
    p.torque.push_back(0);
    p.radius.push_back(0.5);
    p.inv_mass.push_back(1);
    p.inv_inertia.push_back(8);
    p.id.push_back(k);
  }
  c.simulation.phase = 1;
  c.simulation.in_flight = {1};
  c.simulation.in_flight_since = {3};
  c.simulation.exit_times = {0.5};
  c.simulation.exit_ids = {7};
  c.outputs.field_nx = 1;
  c.outputs.field_ny = 2;
  c.outputs.field_sum_vy = {0.1, 0.2};
  c.outputs.field_count = {1, 2};
  c.outputs.file_sizes = {10, 0, 3, 4, 5, 6};
  c.outputs.file_hashes = {1, 2, 3, 4, 5, 6};
  c.outputs.exits_written = 1;
  c.energy_rows = "0,0,1\n";
  const std::string bytes = anomdiff::dem::serialize(c);
  const std::string dir = argv[1];
  std::ofstream(dir + "/whole.bin", std::ios::binary) << '\0' << bytes;
  // The body: without the 8-byte magic and the 8-byte checksum.
  std::ofstream(dir + "/body.bin", std::ios::binary) << '\1' << bytes.substr(8, bytes.size() - 16);
  return 0;
}
