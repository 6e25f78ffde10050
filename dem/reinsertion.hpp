// Where a grain that left through the outlet re-enters the silo: on the free surface of the
// pile, so that the pile keeps its grains and its height and the grain arrives slowly
// (docs/interpretations.md "DEM: reinsertion").
//
// The grain is put at a uniformly random x in [-W/2 + R, W/2 - R], `gap` above the height at
// which, falling straight down, it would first touch a support: a grain of the pile (connected
// to the floor through touching grains, dem/free_surface.hpp pile_grains; never a grain in
// flight, nor a cluster falling from the hopper) or a floor grain.
//
// At high flow the grains in flight can cover the surface: each sits 0.05 d above its support
// and blocks the places within 1 d of it, and since every accepted place is an uncovered one
// they tile the surface like random sequential adsorption, which jams at 0.75 of the width
// (~37 grains on 50 d, as many as are in flight at 16 d: 75 grains/tau x 0.5 tau). So after
// kPileOnlyDraws blocked draws a grain in flight may be the support too: the new grain is put
// on it, with its velocity, and both land within a flight time. It starts with the
// support's velocity (no spin): the surface of a draining pile descends at the plug speed
// (~1.3 d/tau at 16 d), and a grain put there at rest would chase it for (v + sqrt(v^2 +
// 2 g gap))/g ~ 2.7 tau; moving with its support it lands after sqrt(2 gap/g) = 0.32 tau at
// sqrt(2 g gap) = 0.32 d/tau relative to it (gap = 0.05 d). A place that overlaps any grain (a
// support or one in flight) is drawn again.
#pragma once

#include <cstddef>
#include <optional>
#include <vector>

#include "dem/particles.hpp"
#include "dem/random.hpp"

namespace anomdiff::dem {

struct Placement {
  double x = 0.0, y = 0.0;
  double vx = 0.0, vy = 0.0;  // the support's velocity
};

// contacts[j]: 1 for a grain of the pile, 2 for a reinserted grain in flight, 0 otherwise.
inline constexpr int kPileGrain = 1, kGrainInFlight = 2;

// What a reinserted grain may land on or overlap: the mobile grains, what each of them is
// (`contacts`, as above) and the wall grains.
struct Surroundings {
  const Particles& grains;
  const std::vector<int>& contacts;
  const WallGrains& walls;
};
inline constexpr int kPileOnlyDraws = 100;
inline constexpr int kMaxDraws = 1000;

// Where grain `self` (radius r) dropped at x first touches a support (a pile grain, with
// in_flight_too also a grain in flight, or a floor grain): the height of its centre then and
// the support (a mobile grain's index, or -1 - k for floor grain k); nullopt when nothing lies
// under it.
struct Landing {
  double y = 0.0;
  long support = 0;
};
[[nodiscard]] std::optional<Landing> landing_height(
    double x, double r, std::size_t self, const Surroundings& around, bool in_flight_too = false);

// True when a disk of radius r at (x, y) overlaps a mobile grain other than `self` or a wall.
[[nodiscard]] bool overlaps_any(
    double x, double y, double r, std::size_t self, const Particles& p, const WallGrains& w);

// Draws places for grain `self` until one is free (at most max_tries); nullopt if none was.
[[nodiscard]] std::optional<Placement> place_on_surface(std::size_t self,
                                                        double width,
                                                        double gap,
                                                        const Surroundings& around,
                                                        Random& rng,
                                                        int max_tries = kMaxDraws);

}  // namespace anomdiff::dem
