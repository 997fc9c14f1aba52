#pragma once
// The wedge-billiard of Chapter 6: a point puck in a plane with effective gravity
// g between two edges that make an angle theta with the vertical (the wedge's
// half-aperture). This header holds the model (constant parameters) and the
// impact state of the maps; the maps themselves live in wedge_map.h.
//
// State convention (Section 6.2): after impact k on `edge`, in that edge's
// intrinsic frame (e_r along the edge away from the vertex, e_n normal into the
// wedge), the scaled variables
//   Vr = v_r / cos(theta),  Vn = v_n / sin(theta),  R = r / cos(theta).
// Vn is the post-impact normal velocity, positive when the puck leaves the edge
// (the thesis's |V_n|). Both edges use the same intrinsic convention, so a
// symmetric orbit has the same state after every impact.

#include <string>

#include "core/edge.h"

namespace wiper::analytic {

struct WedgeModel {
  double theta_rad = 0.6981317007977318;  // 40 deg
  double restitution = 0.7;               // Newton's coefficient e
  double g_mps2 = 2.5390;                 // 9.81 sin(15 deg)

  double alpha() const;  // tan(theta), as in (6.2)
  // Refuses e outside [0, 1], theta outside (0, 90) deg, g <= 0.
  void validate() const;
};

struct WedgeMapState {
  double t_s = 0;  // impact time t[k]
  Edge edge = Edge::kRight;
  double Vr = 0;   // scaled radial velocity, positive away from the vertex
  double Vn = 0;   // scaled normal velocity, positive into the wedge
  double R = 0;    // scaled distance from the vertex
};

// (6.4): the puck's energy per unit mass in scaled variables.
double wedge_energy(const WedgeModel& model, double Vr, double Vn, double R);

}  // namespace wiper::analytic
