// Parameter and reference validation of this group's built-ins: refusals name
// the parameter, the value and what is allowed.
#include <gtest/gtest.h>

#include <cmath>

#include <string>

#include "controllers/registry.h"
#include "core/parameter_error.h"

namespace wiper::controllers {
namespace {

ControllerSpec make(const std::string& name, std::map<std::string, std::string> parameters,
                    std::vector<ReferenceSegment> reference = {{1, 0.0, 4.905, {1.0}}}) {
  ControllerSpec spec;
  spec.name = name;
  spec.parameters = std::move(parameters);
  spec.reference = ReferenceSchedule(std::move(reference));
  return spec;
}

// The message of the refusal of `spec` on `plant` ("" if accepted).
std::string refusal(const ControllerSpec& spec, PlantKind plant) {
  ControllerRegistry registry;
  register_builtin_controllers(registry);
  try {
    registry.create(spec, plant);
  } catch (const ParameterError& error) {
    return error.what();
  }
  return "";
}

TEST(BallParameters, EveryBuiltInIsRegisteredWithUnitsAndEquations) {
  ControllerRegistry registry;
  register_builtin_controllers(registry);
  for (const std::string name : {"sinusoidal", "deadbeat", "deadbeat_integral", "blind_mirror", "square_wedge_phase"}) {
    const ControllerInfo* info = registry.find(name);
    ASSERT_NE(info, nullptr) << name;
    EXPECT_NE(info->summary.find('('), std::string::npos) << name << ": no equation in the summary";
    for (const ParameterSpec& p : info->parameters) {
      EXPECT_FALSE(p.description.empty()) << name << "." << p.name;
      if (std::isnan(p.default_value)) continue;  // an optional parameter: no default to check
      EXPECT_LE(p.min, p.default_value) << name << "." << p.name;
      EXPECT_GE(p.max, p.default_value) << name << "." << p.name;
    }
  }
  EXPECT_EQ(refusal(make("sinusoidal", {}), PlantKind::kWiper), "");
  EXPECT_EQ(refusal(make("deadbeat", {{"gamma_mps2", "gamma_stat"}}), PlantKind::kBall), "");
}

TEST(BallParameters, UnknownParameterIsRefusedWithTheNearestName) {
  const std::string message = refusal(make("deadbeat", {{"gama_mps2", "-1"}}), PlantKind::kBall);
  EXPECT_NE(message.find("deadbeat.gama_mps2"), std::string::npos) << message;
  EXPECT_NE(message.find("did you mean gamma_mps2?"), std::string::npos) << message;
  const std::string mirror = refusal(make("blind_mirror", {{"kapa1", "0.02"}}), PlantKind::kBall);
  EXPECT_NE(mirror.find("did you mean kappa1?"), std::string::npos) << mirror;
  const std::string name = refusal(make("dedbeat", {}), PlantKind::kBall);
  EXPECT_NE(name.find("did you mean deadbeat?"), std::string::npos) << name;
}

TEST(BallParameters, OutOfRangeIsRefusedWithTheRange) {
  const std::string window = refusal(make("deadbeat", {{"window", "0.6"}}), PlantKind::kBall);
  EXPECT_NE(window.find("deadbeat.window = 0.6"), std::string::npos) << window;
  EXPECT_NE(window.find("[0.05, 0.49]"), std::string::npos) << window;
  const std::string gamma = refusal(make("deadbeat", {{"gamma_mps2", "gamma_static"}}), PlantKind::kBall);
  EXPECT_NE(gamma.find("gamma_stat"), std::string::npos) << gamma;  // the symbols are listed
  const std::string amplitude = refusal(make("sinusoidal", {{"amplitude_deg", "90"}}), PlantKind::kWiper);
  EXPECT_NE(amplitude.find("[0, 45] deg"), std::string::npos) << amplitude;
  const std::string noise = refusal(make("blind_mirror", {{"noise_level", "-0.1"}}), PlantKind::kBall);
  EXPECT_NE(noise.find("[0, 1]"), std::string::npos) << noise;
  EXPECT_NE(refusal(make("deadbeat", {{"noise_seed", "1.5"}}), PlantKind::kBall).find("an integer"),
            std::string::npos);
  EXPECT_NE(refusal(make("sinusoidal", {{"n", "2.5"}}), PlantKind::kBall).find("an integer"), std::string::npos);
}

TEST(BallParameters, WrongPlantIsRefused) {
  for (const auto& [name, plant] : {std::pair{"deadbeat", PlantKind::kWiper},
                                    std::pair{"deadbeat_integral", PlantKind::kSquareWedge},
                                    std::pair{"blind_mirror", PlantKind::kSquareWedge},
                                    std::pair{"square_wedge_phase", PlantKind::kBall}}) {
    const std::string message = refusal(make(name, {}), plant);
    EXPECT_NE(message.find("a plant among"), std::string::npos) << name << ": " << message;
    EXPECT_NE(message.find(to_string(plant)), std::string::npos) << message;
  }
}

TEST(BallParameters, ReferencesTheLawsCannotTrackAreRefused) {
  // The ball must leave the paddle: v_rho > 0.
  const std::string velocity = refusal(make("deadbeat", {}, {{1, 0.0, 0.0, {}}}), PlantKind::kBall);
  EXPECT_NE(velocity.find("reference[0].velocity_ref"), std::string::npos) << velocity;
  // The integral form needs reference impact times.
  const std::string flights = refusal(make("deadbeat_integral", {}, {{1, 0.0, 4.9, {}}}), PlantKind::kBall);
  EXPECT_NE(flights.find("flight_times_s"), std::string::npos) << flights;
  EXPECT_NE(refusal(make("square_wedge_phase", {}, {}), PlantKind::kSquareWedge), "");
}

}  // namespace
}  // namespace wiper::controllers
