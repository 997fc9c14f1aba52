#include "controllers/parameters.h"

#include <gtest/gtest.h>

#include "controllers/reference.h"
#include "core/parameter_error.h"

namespace wiper::controllers {
namespace {

const std::vector<ParameterSpec> kSpecs = {
    {"kappa_fb", "", 0.4, 0.0, 1.0, "feedback gain"},
    {"gamma_mps2", "m/s^2", 0.0, -100.0, 0.0, "impact acceleration", {"gamma_stat", "gamma_dyn"}},
};

std::string refusal(const std::map<std::string, std::string>& given) {
  try {
    validate_parameters("wiper_feedback", kSpecs, given);
  } catch (const ParameterError& error) {
    return error.what();
  }
  return "";
}

TEST(ControllerParameters, DefaultsNumbersAndSymbols) {
  const ParameterValues values =
      validate_parameters("wiper_feedback", kSpecs, {{"gamma_mps2", "gamma_dyn"}});
  EXPECT_EQ(values.number("kappa_fb"), 0.4);
  EXPECT_EQ(values.symbol("gamma_mps2"), "gamma_dyn");
  EXPECT_EQ(validate_parameters("x", kSpecs, {{"kappa_fb", "0.25"}}).number("kappa_fb"), 0.25);
}

TEST(ControllerParameters, RefusalsNameTheParameterValueAndRange) {
  EXPECT_NE(refusal({{"kappa_fb", "1.5"}}).find("wiper_feedback.kappa_fb = 1.5: allowed [0, 1]"),
            std::string::npos);
  EXPECT_NE(refusal({{"kapa_fb", "0.5"}}).find("did you mean kappa_fb?"), std::string::npos);
  EXPECT_NE(refusal({{"gamma_mps2", "gamma_static"}}).find("or gamma_stat or gamma_dyn"),
            std::string::npos);
  EXPECT_NE(refusal({{"gamma_mps2", "0.5"}}).find("[-100, 0] m/s^2"), std::string::npos);
  EXPECT_NE(refusal({{"kappa_fb", "nan"}}).find("kappa_fb"), std::string::npos);
}

TEST(ReferenceSchedule, CyclesEachSegmentsFlightPattern) {
  const ReferenceSchedule schedule = ReferenceSchedule::figure_7_1(1.0);
  EXPECT_EQ(schedule.flight_time_s(1), 1.0);
  EXPECT_EQ(schedule.flight_time_s(49), 1.0);
  EXPECT_EQ(schedule.flight_time_s(50), 0.9);
  EXPECT_EQ(schedule.flight_time_s(51), 1.1);
  EXPECT_EQ(schedule.flight_time_s(52), 0.9);
  EXPECT_EQ(schedule.flight_time_s(90), 0.8);
  EXPECT_EQ(schedule.flight_time_s(91), 1.2);
  EXPECT_NO_THROW(validate(schedule, true));
  EXPECT_THROW(validate(ReferenceSchedule({{5, 0, 0, {1.0}}, {3, 0, 0, {1.0}}}), true), ParameterError);
  EXPECT_THROW(validate(ReferenceSchedule({{1, 0, 0, {}}}), true), ParameterError);
  EXPECT_THROW(validate(ReferenceSchedule({{1, 0, 0, {-1.0}}}), true), ParameterError);
}

}  // namespace
}  // namespace wiper::controllers
