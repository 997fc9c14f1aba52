#pragma once
// A run directory written by the tests themselves, in the format of
// docs/recording.md, so the renderer's tests do not depend on the recorder:
// a puck in free flight on the table-plane parabola (5.1) with a constant
// spin, both arms on the sinusoid mu = A sin(omega t), and a ghost on a
// second parabola that starts with a slightly different velocity. Impacts and
// reference flight times are listed as given (they only drive overlays).

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <numbers>
#include <string>
#include <vector>

#include <unistd.h>

namespace wiper::test {

struct SyntheticRun {
  std::string plant = "wiper";
  double frame_rate_hz = 30;
  int frames = 19;  // 0.6 s at 30 frames/s
  double g_mps2 = 9.81 * std::sin(15 * std::numbers::pi / 180);
  double x0_m = -0.02, y0_m = 0.25, vx_mps = 0.10, vy_mps = 0.60;
  double ghost_dvx_mps = -0.35, ghost_dvy_mps = 0.10;  // the ghost's start velocity, relative
  double spin0_rad = 0.3, spin_rate_radps = 4.0;
  double amplitude_rad = 9 * std::numbers::pi / 180, omega_radps = 1.1 * std::numbers::pi;
  double theta_rad = 40 * std::numbers::pi / 180;
  double puck_radius_m = 0.03;
  double arm_length_m = 0.6;
  struct Impact {
    double t_s;
    int arm;
    double contact_m;
  };
  std::vector<Impact> impacts = {{0.05, 0, 0.25}, {0.50, 1, 0.30}};
  std::vector<double> reference_flight_s = {0.40, 0.35, 0.40};  // for k = 2, 3, 4

  double t(int frame) const { return frame / frame_rate_hz; }
  double x(int f) const { return x0_m + vx_mps * t(f); }
  double y(int f) const { return y0_m + vy_mps * t(f) - g_mps2 * t(f) * t(f) / 2; }
  double ghost_x(int f) const { return x0_m + (vx_mps + ghost_dvx_mps) * t(f); }
  double ghost_y(int f) const { return y0_m + (vy_mps + ghost_dvy_mps) * t(f) - g_mps2 * t(f) * t(f) / 2; }
  double spin(int f) const { return spin0_rad + spin_rate_radps * t(f); }
  double arm(int a, int f) const {
    const double phase = a == 0 ? 0.0 : std::numbers::pi / 3;
    return amplitude_rad * std::sin(omega_radps * t(f) + phase);
  }

  std::string recording_json() const {
    char text[2048];
    std::snprintf(text, sizeof text,
                  "{\n  \"format\": \"wiper-recording\",\n  \"version\": 1,\n  \"plant\": \"%s\",\n"
                  "  \"backend\": \"physics\",\n  \"frame_rate_hz\": %.17g,\n  \"frames\": %d,\n  \"t0_s\": 0,\n"
                  "  \"end_time_s\": %.17g,\n  \"outcome\": \"completed\",\n  \"ghost\": \"exact-planar\",\n"
                  "  \"geometry\": {\n    \"theta_rad\": %.17g,\n    \"incline_rad\": 0.26179938779914941,\n"
                  "    \"pivot_separation_m\": 0.1,\n    \"arm_length_m\": %g,\n    \"arm_width_m\": 0.02,\n"
                  "    \"arm_height_m\": 0.03,\n    \"puck_radius_m\": %.17g,\n    \"puck_thickness_m\": 0.01,\n"
                  "    \"table_width_m\": 1.1,\n    \"table_length_m\": 0.8,\n    \"table_origin_y_m\": -0.1\n  }\n}\n",
                  plant.c_str(), frame_rate_hz, frames, t(frames - 1), theta_rad, arm_length_m, puck_radius_m);
    return text;
  }

  std::string trajectory_csv() const {
    std::string text = "frame,t_s,x_m,y_m,vx_mps,vy_mps,spin_rad,arm0,arm1,ghost_x_m,ghost_y_m\n";
    for (int f = 0; f < frames; ++f) {
      char row[512];
      std::snprintf(row, sizeof row, "%d,%.17g,%.17g,%.17g,%.17g,%.17g,%.17g,%.17g,%.17g,%.17g,%.17g\n", f, t(f), x(f),
                    y(f), vx_mps, vy_mps - g_mps2 * t(f), spin(f), arm(0, f), arm(1, f), ghost_x(f), ghost_y(f));
      text.append(row);
    }
    return text;
  }

  std::string impacts_csv() const {
    std::string text =
        "source,k,t_s,arm,contact_position_m,normal_velocity_before_mps,normal_velocity_after_mps,arm_position,"
        "arm_velocity,x_m,y_m,vx_before_mps,vy_before_mps,spin_before_radps,vx_after_mps,vy_after_mps,"
        "spin_after_radps\n";
    int k = 0;
    for (const Impact& i : impacts) {
      char row[256];
      std::snprintf(row, sizeof row, "true,%d,%.17g,%d,%.17g,-0.5,0.35,0,0,0.1,0.5,0.2,-0.4,0,-0.1,0.3,1.5\n", ++k,
                    i.t_s, i.arm, i.contact_m);
      text.append(row);
    }
    k = 0;
    for (const Impact& i : impacts) {
      char row[160];
      std::snprintf(row, sizeof row, "measured,%d,%.17g,%d,nan,nan,nan,nan,nan,nan,nan,nan,nan,nan,nan,nan,nan\n", ++k,
                    i.t_s + 0.001, i.arm);
      text.append(row);
    }
    return text;
  }

  std::string reference_csv() const {
    // k from 2: the flight between impacts k - 1 and k (docs/recording.md).
    std::string text = "k,reference_flight_s\n";
    for (size_t i = 0; i < reference_flight_s.size(); ++i)
      text.append(std::to_string(i + 2)).append(",").append(std::to_string(reference_flight_s[i])).append("\n");
    return text;
  }

  // Writes the four files into `dir` (created) and returns it.
  std::filesystem::path write(const std::filesystem::path& dir) const {
    std::filesystem::create_directories(dir);
    std::ofstream(dir / "recording.json", std::ios::binary) << recording_json();
    std::ofstream(dir / "trajectory.csv", std::ios::binary) << trajectory_csv();
    std::ofstream(dir / "impacts.csv", std::ios::binary) << impacts_csv();
    std::ofstream(dir / "reference.csv", std::ios::binary) << reference_csv();
    return dir;
  }
};

// A fresh directory under the system's temporary directory.
inline std::filesystem::path fresh_render_directory(const std::string& name) {
  const auto path = std::filesystem::temp_directory_path() /
                    ("wiper-render-" + name + "-" + std::to_string(::getpid()));
  std::filesystem::remove_all(path);
  return path;
}

}  // namespace wiper::test
