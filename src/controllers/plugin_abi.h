/* The C ABI of external wiper controllers, version 1.
 *
 * A plugin is a shared library that exports one function,
 *
 *     const wiper_controller_plugin* wiper_controller_plugin_entry(void);
 *
 * returning a table of lifecycle functions. wiper checks the table's
 * abi_version against WIPER_CONTROLLER_ABI_VERSION before calling anything
 * else, and refuses a mismatch. The data crossing the boundary are plain C
 * structs mirroring core/control_types.h; arm coordinates are intrinsic
 * (positive into the workspace), arm 0 is the right arm or the paddle.
 *
 * The plugin sees what any controller sees: measured impacts and its arms.
 * Every function must return promptly; on_tick must fill every field of the
 * command for each arm with a finite number.
 */
#ifndef WIPER_CONTROLLERS_PLUGIN_ABI_H
#define WIPER_CONTROLLERS_PLUGIN_ABI_H

#ifdef __cplusplus
extern "C" {
#endif

#define WIPER_CONTROLLER_ABI_VERSION 1
#define WIPER_CONTROLLER_ENTRY "wiper_controller_plugin_entry"

typedef struct wiper_plant_constants {
  int plant_kind; /* 0 ball, 1 square wedge, 2 Wiper (PlantKind) */
  int arm_count;
  double g_mps2;
  double restitution; /* estimated */
  double theta_rad;
  double pivot_separation_m;
  double arm_length_m;
  double arm_min[2];
  double arm_max[2];
  double tick_s;
} wiper_plant_constants;

typedef struct wiper_impact_event {
  double t_s;
  int arm;
} wiper_impact_event;

typedef struct wiper_arm_measurement {
  double t_s;
  int arm_count;
  double position[2];
  double velocity[2];
} wiper_arm_measurement;

typedef struct wiper_arm_command {
  double position[2];
  double velocity[2];
  double acceleration[2];
} wiper_arm_command;

typedef struct wiper_parameter {
  const char* name;
  const char* value; /* as the user wrote it */
} wiper_parameter;

typedef struct wiper_controller_plugin {
  int abi_version; /* WIPER_CONTROLLER_ABI_VERSION */
  const char* name;
  /* Validates the parameters and returns an instance, or NULL with a message
   * (naming the parameter, its value and the allowed range) in `error`. */
  void* (*create)(const wiper_parameter* parameters, int count, char* error, int error_size);
  void (*destroy)(void* instance);
  void (*reset)(void* instance, const wiper_plant_constants* constants, double t0_s);
  void (*on_impact)(void* instance, const wiper_impact_event* event);
  /* Returns 0 on success; any other value is a controller fault. */
  int (*on_tick)(void* instance, const wiper_arm_measurement* arms, wiper_arm_command* command);
} wiper_controller_plugin;

typedef const wiper_controller_plugin* (*wiper_controller_entry_function)(void);

#ifdef __cplusplus
}
#endif

#endif /* WIPER_CONTROLLERS_PLUGIN_ABI_H */
