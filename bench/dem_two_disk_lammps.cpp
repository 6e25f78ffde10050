// Checks the parameter mapping of bench/peers/dem_silo.lmp on a two-disk case: an oblique
// collision of a spinning disk with a disk at rest (no gravity), 0.2 tau, run by anomdiff's
// dem::System and by LAMMPS (bench/peers/dem_two_disk.lmp). With lever_arm = lammps (R in v_s,
// R - xi/2 in the torque, as LAMMPS) the final velocities must agree to rounding; with our
// default (R in both) the spins differ at O(xi/d).
//   dem_two_disk_lammps PATH/TO/bench/peers [WORKDIR]
#include <array>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

#include "dem/system.hpp"

namespace {

struct Final {
  double vx[2], vy[2], w[2];
};

Final ours(anomdiff::dem::LeverArm arm, double v0, double b, double w0, double dt) {
  anomdiff::dem::System s;
  s.contact.lever_arm = arm;
  s.dt = dt;
  s.gravity = 0.0;
  s.particles.add(-0.6, 0.0, 0.5, 1.0, 1);
  s.particles.add(0.6, b, 0.5, 1.0, 2);
  s.particles.vx[0] = v0;
  s.particles.omega[0] = w0;
  s.refresh_forces();
  const long steps = std::lround(0.2 / dt);
  for (long k = 0; k < steps; ++k) s.step();
  const auto& p = s.particles;
  return {{p.vx[0], p.vx[1]}, {p.vy[0], p.vy[1]}, {p.omega[0], p.omega[1]}};
}

bool lammps(const std::string& peers,
            const std::string& work,
            double v0,
            double b,
            double w0,
            double dt,
            Final& f) {
  const std::string out = work + "/two_disk_final.dump";
  std::ostringstream cmd;
  cmd.precision(17);
  cmd << "cd '" << work << "' && lmp -in '" << peers << "/dem_two_disk.lmp' -var v0 " << v0
      << " -var b " << b << " -var w0 " << w0 << " -var dt " << dt << " -var out " << out
      << " -log none -screen none";
  if (std::system(cmd.str().c_str()) != 0) {
    std::fprintf(stderr, "failed: %s\n", cmd.str().c_str());
    return false;
  }
  std::ifstream in(out);
  std::string line;
  while (std::getline(in, line) && line.rfind("ITEM: ATOMS", 0) != 0) {
  }
  for (int k = 0; k < 2; ++k) {
    int id;
    double x, y;
    in >> id >> x >> y >> f.vx[k] >> f.vy[k] >> f.w[k];
  }
  return static_cast<bool>(in);
}

}  // namespace

int main(int argc, char** argv) {
  if (argc < 2) {
    std::fprintf(stderr, "usage: %s PATH/TO/bench/peers [WORKDIR]\n", argv[0]);
    return 2;
  }
  const std::string peers = std::filesystem::absolute(argv[1]).string();
  const std::string work = std::filesystem::absolute(argc > 2 ? argv[2] : ".").string();
  const double dt = 1.25e-4;
  int failures = 0;
  std::printf("%-28s %-10s %22s %22s %10s\n", "case", "quantity", "anomdiff", "LAMMPS", "rel.diff");
  for (const auto& c : {std::array<double, 3>{2.0, 0.0, 0.0}, std::array<double, 3>{2.0, 0.3, 5.0},
                        std::array<double, 3>{3.0, 0.6, -20.0}}) {
    Final l{};
    if (!lammps(peers, work, c[0], c[1], c[2], dt, l)) {
      std::fprintf(stderr, "LAMMPS (lmp) failed\n");
      return 1;
    }
    for (auto arm : {anomdiff::dem::LeverArm::kLammps, anomdiff::dem::LeverArm::kRadius}) {
      const Final o = ours(arm, c[0], c[1], c[2], dt);
      char name[64];
      std::snprintf(name, sizeof name, "v0=%.1f b=%.1f w0=%.0f [%s]", c[0], c[1], c[2],
                    anomdiff::dem::to_string(arm).c_str());
      const double* a[6] = {&o.vx[0], &o.vy[0], &o.w[0], &o.vx[1], &o.vy[1], &o.w[1]};
      const double* r[6] = {&l.vx[0], &l.vy[0], &l.w[0], &l.vx[1], &l.vy[1], &l.w[1]};
      const char* q[6] = {"vx1", "vy1", "omega1", "vx2", "vy2", "omega2"};
      for (int k = 0; k < 6; ++k) {
        const double scale = std::max(1e-12, std::fabs(*r[k]));
        const double rel = std::fabs(*a[k] - *r[k]) / scale;
        std::printf("%-28s %-10s %22.15e %22.15e %10.2e\n", name, q[k], *a[k], *r[k], rel);
        // Same law, same dt, same integrator: agreement to accumulated rounding (1600 steps).
        constexpr double kRounding = 1e-9;
        if (arm == anomdiff::dem::LeverArm::kLammps && rel > kRounding &&
            std::fabs(*a[k] - *r[k]) > 1e-12) {
          ++failures;
        }
      }
    }
  }
  std::printf(failures ? "MAPPING CHECK FAILED (%d quantities)\n" : "mapping check passed\n",
              failures);
  return failures ? 1 : 0;
}
