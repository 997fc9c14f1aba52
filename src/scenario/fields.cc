// The field lists. Ranges are physical: e in [0, 1], theta in (0, 90) deg,
// masses and lengths positive; the upper bounds only catch typos (a 50 m arm,
// a 500 g table). The physics defaults are physics/physics_model.h's (the
// thesis's machine); the maps' point puck and long arms elsewhere.
#include "scenario/fields.h"

#include <stdexcept>

#include "core/units.h"

namespace wiper::scenario {

namespace {

constexpr Bound kOpen = Bound::kOpen, kClosed = Bound::kClosed;
constexpr unsigned kWiper = kind_bit(PlantKind::kWiper), kSquare = kind_bit(PlantKind::kSquareWedge),
                   kBall = kind_bit(PlantKind::kBall), kWedges = kWiper | kSquare,
                   kAllPlants = kWiper | kSquare | kBall;
constexpr unsigned kContact = kind_bit(SensorKind::kContact),
                   kAccelerometer = kind_bit(SensorKind::kAccelerometer),
                   kBothSensors = kContact | kAccelerometer;

template <class Spec>
Field<Spec> number(std::string key, Range range, double fallback, unsigned kinds, double& (*value)(Spec&),
                   std::string meaning) {
  Field<Spec> field;
  field.key = std::move(key);
  field.range = std::move(range);
  field.fallback = fallback;
  field.kinds = kinds;
  field.number = value;
  field.meaning = std::move(meaning);
  return field;
}

template <class Spec>
Field<Spec> degrees(std::string key, Range range, double fallback, unsigned kinds, double& (*value)(Spec&),
                    std::string meaning) {
  Field<Spec> field = number(std::move(key), std::move(range), fallback, kinds, value, std::move(meaning));
  field.type = Field<Spec>::Type::kDegrees;
  return field;
}

template <class Spec>
Field<Spec> physics_only(Field<Spec> field) {
  field.physics_only = true;
  return field;
}

std::vector<Field<PlantSpec>> make_plant_fields() {
  using F = Field<PlantSpec>;
  std::vector<F> fields;
  fields.push_back(degrees<PlantSpec>(
      "theta_deg", {0, 90, kOpen, kOpen, "deg"}, 40.0, kWiper,
      [](PlantSpec& p) -> double& { return p.theta_rad; },
      "the arms' nominal angle with the vertical (the square wedge's is 45)"));
  fields.push_back(degrees<PlantSpec>(
      "incline_deg", {0, 90, kOpen, kClosed, "deg"}, kDefaultIncline_deg, kWedges,
      [](PlantSpec& p) -> double& { return p.incline_rad; },
      "the table's tilt: the plane's gravity is `gravity_mps2 sin(incline)`"));
  fields.push_back(number<PlantSpec>(
      "gravity_mps2", {0, 100, kOpen, kClosed, "m/s^2"}, kStandardGravity_mps2, kAllPlants,
      [](PlantSpec& p) -> double& { return p.gravity_mps2; },
      "gravity itself (along the paddle's axis for the ball)"));
  fields.push_back(number<PlantSpec>(
      "restitution", {0, 1, kClosed, kClosed, ""}, 0.7, kAllPlants,
      [](PlantSpec& p) -> double& { return p.restitution; },
      "Newton's coefficient e of the impacts (5.2)"));
  fields.push_back(number<PlantSpec>(
      "friction", {0, 2, kClosed, kClosed, ""}, 0.3, kWedges,
      [](PlantSpec& p) -> double& { return p.friction; },
      "Coulomb coefficient puck-arm (physics backend only)"));
  fields.push_back(number<PlantSpec>(
      "pivot_separation_m", {0, 1, kClosed, kClosed, "m"}, 0.10, kWiper,
      [](PlantSpec& p) -> double& { return p.pivot_separation_m; },
      "distance d between the two pivots (exact-planar, physics; the map has one vertex)"));
  fields.push_back(number<PlantSpec>(
      "arm_length_m", {0, 5, kOpen, kClosed, "m"}, 1.2, kWiper,
      [](PlantSpec& p) -> double& { return p.arm_length_m; },
      "each arm's length L from its pivot; beyond it the puck is lost. Long enough for the "
      "thesis's orbits (Chapter 6's impacts 0.7 m out, Chapter 7's 0.92-0.97 m)"));
  F radius = number<PlantSpec>(
      "puck_radius_m", {0, 0.2, kClosed, kClosed, "m"}, 0.0, kWedges,
      [](PlantSpec& p) -> double& { return p.puck_radius_m; },
      "0 is the thesis's point puck, which the physics cannot take");
  radius.physics_fallback = 0.03;
  radius.range_note = "; physics: (0, 0.2]";
  fields.push_back(radius);
  fields.push_back(number<PlantSpec>(
      "puck_mass_kg", {0, 10, kOpen, kClosed, "kg"}, 0.05, kWedges,
      [](PlantSpec& p) -> double& { return p.puck_mass_kg; },
      "physics backend (physics_model.h's default)"));
  F mode;
  mode.key = "physics_mode";
  mode.type = F::Type::kChoice;
  mode.choices = {"full", "ideal"};
  mode.fallback_choice = "full";
  mode.kinds = kAllPlants;
  mode.physics_only = true;
  mode.get_choice = [](const PlantSpec& p) -> std::string { return p.ideal_physics ? "ideal" : "full"; };
  mode.set_choice = [](PlantSpec& p, const std::string& choice) { p.ideal_physics = choice == "ideal"; };
  mode.meaning =
      "`full`: finite-mass arms on motorised hinges (sliders, paddle), restitution and friction; "
      "`ideal`: arms of infinite mass on their commands, no friction, which must agree with the exact models";
  fields.push_back(mode);
  fields.push_back(physics_only(number<PlantSpec>(
      "arm_mass_kg", {0, 100, kOpen, kClosed, "kg"}, 1.0, kAllPlants,
      [](PlantSpec& p) -> double& { return p.arm_mass_kg; },
      "each arm's (edge's, paddle's) mass. A 1 kg Wiper arm recoils enough to lower the realised e "
      "from 0.7 to 0.56 at 0.92 m (docs/physics.md); the bundled physics scenario uses 4 kg")));
  fields.push_back(physics_only(number<PlantSpec>(
      "puck_thickness_m", {0, 0.2, kOpen, kClosed, "m"}, 0.01, kWedges,
      [](PlantSpec& p) -> double& { return p.puck_thickness_m; }, "the puck's height above the table")));
  fields.push_back(degrees<PlantSpec>(
      "arm_min_deg", {-90, 0, kClosed, kOpen, "deg"}, -30.0, kWiper,
      [](PlantSpec& p) -> double& { return p.arm_min; },
      "the lowest position the arms may be commanded to (intrinsic: positive closes the wedge)"));
  fields.push_back(degrees<PlantSpec>(
      "arm_max_deg", {0, 90, kOpen, kClosed, "deg"}, 30.0, kWiper,
      [](PlantSpec& p) -> double& { return p.arm_max; }, "the highest"));
  fields.push_back(number<PlantSpec>(
      "arm_min_m", {-10, 0, kClosed, kOpen, "m"}, -0.5, kSquare | kBall,
      [](PlantSpec& p) -> double& { return p.arm_min; },
      "the same for sliding edges and the paddle: the lowest"));
  fields.push_back(number<PlantSpec>(
      "arm_max_m", {0, 10, kOpen, kClosed, "m"}, 0.5, kSquare | kBall,
      [](PlantSpec& p) -> double& { return p.arm_max; }, "the highest"));
  return fields;
}

std::vector<Field<MotorSpec>> make_motor_fields() {
  // physics/physics_model.h's MotorSpec and its defaults.
  std::vector<Field<MotorSpec>> fields;
  fields.push_back(number<MotorSpec>(
      "servo_gain_per_s", {0, 1000, kOpen, kClosed, "1/s"}, 200.0, ~0u,
      [](MotorSpec& m) -> double& { return m.servo_gain_per_s; },
      "Kp of the arm's velocity servo (the physics also needs Kp times its step below 0.5)"));
  fields.push_back(number<MotorSpec>(
      "torque_limit_nm", {0, 1000, kOpen, kClosed, "N m"}, 5.0, ~0u,
      [](MotorSpec& m) -> double& { return m.torque_limit_nm; }, "the motor's peak torque"));
  fields.push_back(number<MotorSpec>(
      "speed_limit_radps", {0, 1000, kOpen, kClosed, "rad/s"}, 20.0, ~0u,
      [](MotorSpec& m) -> double& { return m.speed_limit_radps; }, "commanded rates are clamped to it"));
  fields.push_back(number<MotorSpec>(
      "rotor_inertia_kgm2", {0, 10, kClosed, kClosed, "kg m^2"}, 0.0, ~0u,
      [](MotorSpec& m) -> double& { return m.rotor_inertia_kgm2; },
      "the rotor's reflected inertia, added to the arm's"));
  return fields;
}

// A key both sensors have, each in its own model.
using Contact = sensors::ImpactSensorModel;
using Accelerometer = sensors::AccelerometerSensorModel;
template <double Contact::*kContactMember, double Accelerometer::*kAccelerometerMember>
double& shared(SensorSpec& s) {
  return s.kind == SensorKind::kContact ? s.contact.*kContactMember : s.accelerometer.*kAccelerometerMember;
}

std::vector<Field<SensorSpec>> make_sensor_fields() {
  using F = Field<SensorSpec>;
  std::vector<F> fields;
  F kind;
  kind.key = "kind";
  kind.type = F::Type::kChoice;
  kind.choices = {"contact", "accelerometer"};
  kind.fallback_choice = "contact";
  kind.get_choice = [](const SensorSpec& s) -> std::string { return to_string(s.kind); };
  kind.set_choice = [](SensorSpec& s, const std::string& choice) {
    s.kind = choice == "accelerometer" ? SensorKind::kAccelerometer : SensorKind::kContact;
  };
  kind.meaning =
      "`contact`: the plant's own impact events, made late, missed or spurious (any plant); "
      "`accelerometer`: the lab's accelerometers on the arms (thesis Section 7.3.1), which hear the "
      "arms' motion (wiper, physics backend, full mode only)";
  fields.push_back(kind);
  fields.push_back(number<SensorSpec>("latency_s", {0, 1, kClosed, kClosed, "s"}, 0.0, kBothSensors,
                                      &shared<&Contact::latency_s, &Accelerometer::latency_s>,
                                      "every detection is this late"));
  fields.push_back(number<SensorSpec>("jitter_s", {0, 1, kClosed, kClosed, "s"}, 0.0, kBothSensors,
                                      &shared<&Contact::jitter_s, &Accelerometer::jitter_s>,
                                      "plus a uniform draw in [0, jitter]"));
  fields.push_back(number<SensorSpec>(
      "miss_probability", {0, 1, kClosed, kClosed, ""}, 0.0, kBothSensors,
      &shared<&Contact::miss_probability, &Accelerometer::miss_probability>,
      "a true impact (contact) or a threshold crossing (accelerometer) goes unreported"));
  fields.push_back(number<SensorSpec>("false_rate_hz", {0, 1000, kClosed, kClosed, "Hz"}, 0.0, kBothSensors,
                                      &shared<&Contact::false_rate_hz, &Accelerometer::false_rate_hz>,
                                      "spurious detections (Poisson), on a random arm"));
  fields.push_back(number<SensorSpec>(
      "late_probability", {0, 1, kClosed, kClosed, ""}, 0.0, kContact,
      [](SensorSpec& s) -> double& { return s.contact.late_probability; },
      "a detection comes `late_delay_s` later than usual"));
  fields.push_back(number<SensorSpec>(
      "late_delay_s", {0, 1, kClosed, kClosed, "s"}, 0.05, kContact,
      [](SensorSpec& s) -> double& { return s.contact.late_delay_s; }, "how much later"));
  fields.push_back(number<SensorSpec>(
      "threshold_radps2", {0, 1e6, kOpen, kClosed, "rad/s^2"}, 0.3, kAccelerometer,
      [](SensorSpec& s) -> double& { return s.accelerometer.threshold_radps2; },
      "the arm's angular acceleration, less what its motor and weight gave it, that counts as an "
      "impact. 0.3 is just under half the kick (0.33) of a 0.05 m/s impact 0.3 m from the pivot of "
      "a 4 kg, 1.2 m arm (`sensors::impact_threshold_radps2`); lighter arms kick harder"));
  fields.push_back(number<SensorSpec>(
      "noise_radps2", {0, 1e6, kClosed, kClosed, "rad/s^2"}, 0.0, kAccelerometer,
      [](SensorSpec& s) -> double& { return s.accelerometer.noise_radps2; },
      "the accelerometer's noise: a uniform draw in [-noise, noise] added to each step's acceleration"));
  fields.push_back(number<SensorSpec>(
      "refractory_s", {0, 10, kClosed, kClosed, "s"}, 0.1, kAccelerometer,
      [](SensorSpec& s) -> double& { return s.accelerometer.refractory_s; },
      "after each crossing the arm is not listened to for this long (the servo's recovery, contact chatter)"));
  return fields;
}

std::string kind_names(unsigned kinds, const std::vector<std::pair<unsigned, std::string>>& names,
                       unsigned all) {
  if ((kinds & all) == all) return "all";
  std::string text;
  for (const auto& [bit, name] : names)
    if (kinds & bit) text.append(text.empty() ? "" : ", ").append(name);
  return text;
}

template <class Spec>
std::string default_text(const Field<Spec>& field) {
  if (!field.fallback_text.empty()) return field.fallback_text;
  if (field.type == Field<Spec>::Type::kChoice) return "`" + field.fallback_choice + "`";
  const std::string fallback = format_number(*field.fallback);
  if (field.physics_fallback) return "physics: " + format_number(*field.physics_fallback) + "; others: " + fallback;
  return fallback;
}

template <class Spec>
std::string range_text(const Field<Spec>& field) {
  if (field.type == Field<Spec>::Type::kChoice) {
    std::string text;
    for (const std::string& choice : field.choices) text.append(text.empty() ? "`" : ", `").append(choice + "`");
    return text;
  }
  Range bare = field.range;
  bare.unit.clear();
  return bare.text() + field.range_note;
}

template <class Spec>
std::string unit_text(const Field<Spec>& field) {
  return field.type == Field<Spec>::Type::kChoice || field.range.unit.empty() ? "-" : field.range.unit;
}

}  // namespace

const std::vector<Field<PlantSpec>>& plant_fields() {
  static const std::vector<Field<PlantSpec>> fields = make_plant_fields();
  return fields;
}

const std::vector<Field<MotorSpec>>& motor_fields() {
  static const std::vector<Field<MotorSpec>> fields = make_motor_fields();
  return fields;
}

const std::vector<Field<SensorSpec>>& sensor_fields() {
  static const std::vector<Field<SensorSpec>> fields = make_sensor_fields();
  return fields;
}

bool plant_field_applies(const Field<PlantSpec>& field, const PlantSpec& plant) {
  return field.applies_to_kind(static_cast<unsigned>(plant.kind)) &&
         (!field.physics_only || plant.backend == Backend::kPhysics);
}

bool sensor_field_applies(const Field<SensorSpec>& field, const SensorSpec& sensor) {
  return field.applies_to_kind(static_cast<unsigned>(sensor.kind));
}

std::string markdown_table(const std::string& section) {
  std::string table;
  const auto row = [&table](const std::vector<std::string>& cells) {
    table.append("|");
    for (const std::string& cell : cells) table.append(" ").append(cell).append(" |");
    table.append("\n");
  };
  if (section == "plant") {
    row({"key", "unit", "default", "range", "applies to", "meaning"});
    row({"---", "---", "---", "---", "---", "---"});
    const std::vector<std::pair<unsigned, std::string>> names = {
        {kWiper, "wiper"}, {kSquare, "square-wedge"}, {kBall, "ball"}};
    for (const Field<PlantSpec>& f : plant_fields()) {
      std::string applies = kind_names(f.kinds, names, kAllPlants);
      if (f.physics_only) applies += ", physics backend only";
      row({"`" + f.key + "`", unit_text(f), default_text(f), range_text(f), applies, f.meaning});
    }
  } else if (section == "motors") {
    row({"key", "unit", "default", "range", "meaning"});
    row({"---", "---", "---", "---", "---"});
    for (const Field<MotorSpec>& f : motor_fields())
      row({"`" + f.key + "`", unit_text(f), default_text(f), range_text(f), f.meaning});
  } else if (section == "sensor") {
    row({"key", "unit", "default", "range", "applies to", "meaning"});
    row({"---", "---", "---", "---", "---", "---"});
    const std::vector<std::pair<unsigned, std::string>> names = {{kContact, "contact"},
                                                                 {kAccelerometer, "accelerometer"}};
    for (const Field<SensorSpec>& f : sensor_fields())
      row({"`" + f.key + "`", unit_text(f), default_text(f), range_text(f),
           kind_names(f.kinds, names, kBothSensors), f.meaning});
  } else {
    throw std::invalid_argument("markdown_table: no field list for section " + section);
  }
  return table;
}

}  // namespace wiper::scenario
