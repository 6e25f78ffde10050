// Parameters of the 2D silo DEM, with the seed paper's defaults (Sec. "Numerical simulations").
// Reduced units: d = m = g = 1 (grain diameter, grain mass, gravity), tau = sqrt(d/g).
// Plain aggregates with no setters; validate() names the offending field and its value.
#pragma once

#include <cstdint>
#include <string>

namespace anomdiff::dem {

// Which distance multiplies the angular velocities in v_s (Eq. 3) and F_t in the torque.
// docs/interpretations.md "DEM: torque lever arm".
enum class LeverArm {
  kRadius,        // R_i: the paper's (1/2) d (omega_i + omega_j), generalised to R_i, R_j
  kContactPoint,  // R_i - xi/2: centre to the midpoint of the overlap, in v_s and torque
  kLammps,        // R_i in v_s, R_i - xi/2 in the torque: LAMMPS pair granular's choice
};

// Paper Eqs. (1)-(3): F_n = k_n xi^{3/2} - gamma_n v_n,
// F_t = -min(mu |F_n|, gamma_s |v_s|) sign(v_s), v_s = rdot_ij . s + R_i omega_i + R_j omega_j.
struct ContactParams {
  double kn = 1.0e5;       // Hertz stiffness [m g / d^{1/2}] (paper: k_n = 1e5 m g/d)
  double gamma_n = 100.0;  // normal damping [m sqrt(g/d)]
  double gamma_s = 300.0;  // tangential damping [m sqrt(g/d)]
  double mu = 0.5;         // Coulomb friction coefficient [-]
  // false (the default): Eq. (1) as printed, F_n may turn attractive at the end of a contact;
  // true: F_n clamped at 0, as LAMMPS's limit_damping (docs/interpretations.md).
  bool clamp_normal_force = false;
  LeverArm lever_arm = LeverArm::kRadius;
};

struct IntegratorParams {
  double dt = 1.25e-4;  // [tau]; the paper prints "1.25^{-4}", read as 1.25e-4
  double skin = 0.25;   // Verlet-list skin [d]; the list is rebuilt when a grain moves skin/2
  // The dt check: refuse dt > contact_time / min_steps_per_contact unless force_dt.
  double min_steps_per_contact = 50.0;   // [-] at the reference impact speed below
  double reference_impact_speed = 20.0;  // [d/tau]: free fall from ~200 d, the hopper's top
  bool force_dt = false;
};

// The floor of fixed grains (dem/floor.hpp, docs/interpretations.md "DEM: the floor").
enum class FloorLayout {
  kRough,    // grains 0.8-1.0 d apart with an edge grain at each shared orifice (the default)
  kUniform,  // grains every floor_spacing (0.1 d: a practically flat floor)
};

struct SiloParams {
  int grains = 5000;                 // mobile grains [-]
  double width = 50.0;               // inner width of the flat bottom [d]
  double orifice = 11.0;             // outlet width at the bottom centre [d]
  double wall_grain_diameter = 1.0;  // fixed wall grains, side walls spaced by it [d]
  FloorLayout floor = FloorLayout::kRough;
  // kUniform only: floor grains at x = k * floor_spacing [d]; the orifice D must make
  // (D + d_w)/2 a multiple of it (0.1 d: 3.8, 11 and 16 d are exact).
  double floor_spacing = 0.1;
  double polydispersity = 0.0;  // diameters uniform in [1 - p, 1 + p] d; 0 = monodisperse
  double density = 1.0;         // areal mass density relative to m / (pi d^2 / 4) [-]
};

struct ProtocolParams {
  std::uint64_t seed = 1;
  double lattice_spacing = 1.1;         // initial square lattice pitch [d]
  double initial_velocity_sigma = 1.0;  // std. dev. of each Gaussian velocity component [d/tau]
  double hopper_outlet_fraction = 0.5;  // hopper outlet width / silo width [-]
  double settle_ke_per_grain = 1.0e-5;  // "most of the kinetic energy dissipated" [m g d]
  double max_preparation_time = 400.0;  // cap on filling + settling [tau]
  double discharge_time = 10.0;         // simulated time after the outlet opens [tau]
  bool reinsert = true;  // grains leaving through the outlet are put back on the free surface
  // A reinserted grain starts at rest this far above the point where, falling straight down,
  // it would first touch a grain of the pile (dem/reinsertion.hpp) [d].
  double reinsert_gap = 0.05;
  bool open_outlet = true;  // false: stay closed once settled (static-pile tests)
  double exit_depth = 2.0;  // a grain below y = -exit_depth has left [d]
};

struct OutputParams {
  double window_width = 20.0;     // trajectory window, centred at (0, window_centre_y) [d]
  double window_height = 20.0;    // [d]
  double window_centre_y = -1.0;  // [d]; < 0 means the middle of the settled pile
  double sample_dt = 0.01;        // trajectory sampling interval [tau]
  // A grain that was in the window keeps being written for this long after its last sample
  // inside it [tau]; 0: the window's grains only. Tracks cut at the window's edge keep only the
  // grains that lag behind the flow (survivor bias): following them for the analysis' longest
  // lag removes that (docs/dem_output_format.md "trajectories.csv").
  double follow_time = 0.0;
  double flow_bin = 1.0;          // flow-rate histogram bin [tau]
  double energy_dt = 0.1;         // kinetic-energy sampling interval [tau]
  double field_cell = 2.0;        // coarse-graining cell of the velocity field [d]
  double field_window = 2.0;      // time window of the velocity-field average [tau]
  double checkpoint_every = 0.0;  // [tau] of simulated time; 0 = only at the end / on signals
  bool lammps_dump = true;
  bool png = true;
  bool quiet = false;
  int threads = 1;  // OpenMP threads, 1 to kMaxThreads
};

// More threads than this is a typing error, not a machine (OpenMP would start them all).
inline constexpr int kMaxThreads = 1024;

struct SiloConfig {
  ContactParams contact;
  IntegratorParams integrator;
  SiloParams silo;
  ProtocolParams protocol;
  OutputParams output;
};

// Each throws std::invalid_argument("ContactParams.mu = -0.5: must be >= 0").
void validate(const ContactParams& p);
void validate(const IntegratorParams& p);
void validate(const SiloParams& p);
void validate(const ProtocolParams& p);
void validate(const OutputParams& p);
void validate(const SiloConfig& c);

[[nodiscard]] std::string to_string(LeverArm arm);
[[nodiscard]] LeverArm lever_arm_from_string(const std::string& name);
[[nodiscard]] std::string to_string(FloorLayout floor);
[[nodiscard]] FloorLayout floor_layout_from_string(const std::string& name);

}  // namespace anomdiff::dem
