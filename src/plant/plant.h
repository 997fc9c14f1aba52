#pragma once
// The interface every plant offers to a closed loop: the analytic plants (maps
// and exact event-driven models) and the physics plant implement it alike, so a
// controller cannot tell which one it drives.
//
//   inputs   ArmCommand at each control tick (held as quadratic feed-forward
//            until the next tick)
//   outputs  ArmMeasurement (the arms' own sensors), and the TRUE impacts of the
//            step, which go to the recorder and to an impact sensor, never to
//            the controller directly; impact_records(), the object's states at
//            each impact, for recorders and comparisons
//
// This library (wiper_plant) is ground truth: the controllers' library does not
// link it and cannot include it (tests/barrier proves it).
//
// A plant owns its state; its parameters are fixed at construction.

#include <array>
#include <string>
#include <vector>

#include "core/control_types.h"
#include "plant/impact_record.h"

namespace wiper {

// Ground truth of the whole plant at one instant, for recorders and renderers
// (docs/recording.md; never for controllers). Wedges: the object's centre in
// the table-plane frame of analytic/planar_model.h; ball: x = 0, y the height
// on the paddle's axis.
struct PlantSnapshot {
  double t_s = 0;
  double x_m = 0, y_m = 0;
  double vx_mps = 0, vy_mps = 0;
  double spin_rad = 0;  // the puck's rotation about the table normal, CCW, unwrapped; 0 for a point
  int arm_count = 2;
  std::array<double, kMaxArms> arm_position{};  // intrinsic (core/control_types.h)
};

enum class PlantStatus {
  kRunning,
  kLost,  // the object left the plant's domain; lost_reason() says how
};

class Plant {
 public:
  virtual ~Plant() = default;
  // The nominal constants of this plant (true geometry, true e): a scenario
  // derives the controller's estimates from them.
  virtual PlantConstants nominal_constants() const = 0;
  virtual double time_s() const = 0;
  virtual ArmMeasurement measure_arms() const = 0;
  // Advances from time_s() to t_end_s with each arm following the command's
  // quadratic from time_s(); appends the impacts in (time_s(), t_end_s].
  virtual PlantStatus advance(double t_end_s, const ArmCommand& command,
                              std::vector<TrueImpact>& impacts) = 0;
  virtual std::string lost_reason() const = 0;
  // The true state at time_s(): what a recorder writes, never what a controller sees.
  virtual PlantSnapshot snapshot() const = 0;
  // Every impact so far with the object's states before and after, in time
  // order; empty for the plants that do not know them (the maps: B~ flies the
  // puck in the wedge at rest, the ball map back to the height it left).
  // Wrappers forward it.
  virtual const std::vector<ImpactRecord>& impact_records() const = 0;
};

}  // namespace wiper
