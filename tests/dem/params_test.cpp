// Parameter validation names the field and the value; the dt check refuses a step too large
// for the Hertz contact time unless forced; the configuration survives a JSON round trip.
#include "dem/params.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <nlohmann/json.hpp>
#include <stdexcept>
#include <string>

#include "dem/config_json.hpp"
#include "dem/time_step.hpp"

namespace anomdiff::dem {
namespace {

std::string message_of(const auto& f) {
  try {
    f();
  } catch (const std::invalid_argument& e) {
    return e.what();
  }
  return "";
}

TEST(Params, PaperDefaultsAreValid) {
  const SiloConfig c;
  EXPECT_NO_THROW(validate(c));
  EXPECT_EQ(c.contact.kn, 1.0e5);
  EXPECT_EQ(c.contact.gamma_n, 100.0);
  EXPECT_EQ(c.contact.gamma_s, 300.0);
  EXPECT_EQ(c.contact.mu, 0.5);
  EXPECT_EQ(c.integrator.dt, 1.25e-4);
  EXPECT_EQ(c.silo.width, 50.0);
  EXPECT_EQ(c.silo.grains, 5000);
}

TEST(Params, ErrorsNameTheFieldAndTheValue) {
  ContactParams p;
  p.mu = -0.5;
  EXPECT_EQ(message_of([&] { validate(p); }), "ContactParams.mu = -0.5: must be finite and >= 0");
  SiloParams s;
  s.orifice = 49.5;
  EXPECT_NE(message_of([&] { validate(s); }).find("SiloParams.orifice = 49.5"), std::string::npos);
  IntegratorParams i;
  i.dt = std::nan("");
  EXPECT_NE(message_of([&] { validate(i); }).find("IntegratorParams.dt"), std::string::npos);
}

// Issue 14, item 8: a sampling interval below the time step (which wrote 625 MB for 400 grains
// x 2 tau) and a thread count no machine has are refused, naming the field.
TEST(Params, SamplingBelowTheTimeStepAndAbsurdThreadCountsAreRefused) {
  SiloConfig c;
  c.output.sample_dt = 1e-6;
  EXPECT_NE(message_of([&] { validate(c); }).find("OutputParams.sample_dt"), std::string::npos);
  c.output.sample_dt = c.integrator.dt;  // one sample per step is the finest allowed
  EXPECT_NO_THROW(validate(c));
  c.output.threads = 100000;
  EXPECT_NE(message_of([&] { validate(c); }).find("OutputParams.threads = 100000"),
            std::string::npos);
  c.output.threads = -2;
  EXPECT_NE(message_of([&] { validate(c); }).find("OutputParams.threads = -2"), std::string::npos);
}

// Reference: t_c = (4/5) B(2/5, 1/2) (5 m*/(4 k))^{2/5} v^{-1/5}, B(2/5,1/2) = 3.6790 (from
// Gamma(0.4) = 2.21816, Gamma(0.5) = 1.77245, Gamma(0.9) = 1.06863, 6 digits) -> the
// collision test's GSL value t_c = 0.0212313 tau at v = 2, m* = 1/2, damping off.
TEST(Params, TheRoughFloorTakesAnyOrificeThatFits) {
  SiloParams s;  // the default floor lays the orifice's edges first
  for (double d : {3.0, 3.8, 3.85, 5.0, 6.0, 11.0, 16.0, 20.0, 48.0}) {
    s.orifice = d;
    EXPECT_NO_THROW(validate(s)) << d;
  }
  s.orifice = 48.5;
  EXPECT_NE(message_of([&] { validate(s); }).find("SiloParams.orifice = 48.5"), std::string::npos);
}

TEST(Params, TheOrificeMustBeCutOutOfTheUniformFloorLattice) {
  SiloParams s;
  s.floor = FloorLayout::kUniform;  // floor grains every 0.1 d: D = 0.2 k - 1
  for (double d : {3.0, 3.8, 4.0, 11.0, 16.0}) {
    s.orifice = d;
    EXPECT_NO_THROW(validate(s)) << d;
  }
  s.orifice = 3.85;
  EXPECT_NE(message_of([&] { validate(s); }).find("SiloParams.orifice = 3.85"), std::string::npos);
  s.floor_spacing = 1.0;  // grains every d: odd integers only
  s.orifice = 11.0;
  EXPECT_NO_THROW(validate(s));
  s.orifice = 16.0;
  EXPECT_NE(message_of([&] { validate(s); }).find("floor_spacing"), std::string::npos);
  s.floor_spacing = 1.5;
  EXPECT_NE(message_of([&] { validate(s); }).find("SiloParams.floor_spacing = 1.5"),
            std::string::npos);
}

TEST(TimeStep, HertzContactTimeMatchesTheOdeValue) {
  constexpr double kGslContactTime = 0.0212313142;  // tests/dem/collision_test.cpp, rtol 1e-12
  constexpr double kDigits = 1e-9;                  // 10 digits printed
  EXPECT_NEAR(hertz_contact_time(1e5, 0.5, 2.0), kGslContactTime, kDigits);
}

TEST(TimeStep, RefusesTooLargeADtUnlessForced) {
  const ContactParams c;
  IntegratorParams i;
  EXPECT_NO_THROW(check_time_step(c, i, 1.0));  // the paper's dt: ~107 steps per contact
  i.dt = 1e-3;
  const std::string msg = message_of([&] { check_time_step(c, i, 1.0); });
  EXPECT_NE(msg.find("IntegratorParams.dt = 0.001"), std::string::npos) << msg;
  EXPECT_NE(msg.find("contact time"), std::string::npos) << msg;
  i.force_dt = true;
  EXPECT_NO_THROW(check_time_step(c, i, 1.0));
}

TEST(ConfigJson, RoundTripsEveryField) {
  SiloConfig c;
  c.contact.lever_arm = LeverArm::kContactPoint;
  c.contact.clamp_normal_force = true;
  c.silo.floor = FloorLayout::kUniform;
  c.protocol.reinsert_gap = 0.1;
  c.silo.orifice = 3.8;
  c.protocol.seed = 123456789012345ULL;
  c.protocol.reinsert = false;
  c.output.sample_dt = 0.02;
  const SiloConfig back = parse_config_json(config_json_text(c));
  EXPECT_EQ(config_json_text(back), config_json_text(c));
  EXPECT_EQ(back.protocol.seed, 123456789012345ULL);
  nlohmann::json broken = nlohmann::json::parse(config_json_text(c));
  broken["silo"].erase("width");
  EXPECT_NE(message_of([&] { (void)parse_config_json(broken.dump()); }).find("silo.width"),
            std::string::npos);
  EXPECT_NE(message_of([&] { (void)parse_config_json("{"); }).find("not JSON"), std::string::npos);
}

}  // namespace
}  // namespace anomdiff::dem
