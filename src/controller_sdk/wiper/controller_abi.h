/* The C ABI of external wiper controllers (installed as <wiper/controller_abi.h>).
 *
 * A plugin is a shared library that exports one function,
 *
 *     const void* wiper_controller_plugin_entry(void);
 *
 * (declared with the return type of its version's table, below) returning a
 * table whose first member is `int abi_version`. wiper reads that number
 * first and refuses a version it does not know before calling anything else.
 * Two versions load:
 *
 *   2  wiper_controller_plugin_v2: the plugin declares its parameters (name,
 *      unit, default, range, meaning) and the plants it applies to; wiper
 *      validates the user's parameters exactly as a built-in controller's and
 *      creates the instance from the validated numbers. `struct_size` is
 *      sizeof(wiper_controller_plugin_v2) as the plugin was compiled: fields
 *      added to the end in later releases are read only when the plugin's
 *      struct holds them, so an old plugin keeps loading.
 *   1  wiper_controller_plugin: the first version, which parses its own
 *      parameters from the user's text.
 *
 * The data crossing the boundary are plain C structs mirroring the
 * simulator's control vocabulary; arm coordinates are intrinsic (positive
 * into the workspace), arm 0 is the right arm or the paddle. A plugin sees
 * what any controller sees: measured impacts and its own arms, never the
 * juggled object. Every function must return promptly; on_tick must fill
 * every field of the command for each arm with a finite number. Nothing may
 * unwind out of these functions (a C++ plugin catches its exceptions and
 * returns the failure with its message: <wiper/controller.hpp> does it).
 */
#ifndef WIPER_CONTROLLER_ABI_H
#define WIPER_CONTROLLER_ABI_H

#ifdef __cplusplus
extern "C" {
#endif

#define WIPER_CONTROLLER_ABI_VERSION 2
#define WIPER_CONTROLLER_ABI_VERSION_1 1
#define WIPER_CONTROLLER_ENTRY "wiper_controller_plugin_entry"

/* The plants (bits of wiper_controller_plugin_v2.plants; 0: any plant). */
#define WIPER_PLANT_BALL 0u         /* 1D ball on a vibrating paddle */
#define WIPER_PLANT_SQUARE_WEDGE 1u /* theta = 45 deg, sliding edges */
#define WIPER_PLANT_WIPER 2u        /* edges rotating about their pivots */
#define WIPER_PLANT_BIT(plant) (1u << (plant))

typedef struct wiper_plant_constants {
  int plant_kind; /* WIPER_PLANT_BALL, WIPER_PLANT_SQUARE_WEDGE or WIPER_PLANT_WIPER */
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

/* ---------------------------------------------------------------- version 2 */

/* One declared parameter. The user's value must be a number in the closed
 * range [min, max]; one not given takes default_value, which must lie in the
 * range. A NaN default makes the parameter optional: not given, create sees
 * NaN. Every string is non-NULL ("" for a dimensionless unit). */
typedef struct wiper_parameter_spec {
  const char* name;
  const char* unit;
  double default_value;
  double min;
  double max;
  const char* description;
} wiper_parameter_spec;

/* Each function returning int returns 0 on success; any other value is a
 * controller fault, whose reason the plugin writes (NUL-terminated, cut to
 * fit) into `error`, `error_size` bytes. */
typedef struct wiper_controller_plugin_v2 {
  int abi_version;          /* WIPER_CONTROLLER_ABI_VERSION (2) */
  unsigned int struct_size; /* sizeof(wiper_controller_plugin_v2) */
  const char* name;         /* the controller's name, as listings show it */
  unsigned int plants;      /* WIPER_PLANT_BIT(...) | ...; 0: any plant */
  int parameter_count;
  const wiper_parameter_spec* parameters; /* parameter_count entries (NULL if 0) */
  unsigned int parameter_spec_size;       /* sizeof(wiper_parameter_spec) */
  /* `values[i]` is parameters[i]'s validated number (count == parameter_count).
   * Returns the instance, or NULL with the reason in `error`. */
  void* (*create)(const double* values, int count, char* error, int error_size);
  void (*destroy)(void* instance);
  int (*reset)(void* instance, const wiper_plant_constants* constants, double t0_s, char* error,
               int error_size);
  int (*on_impact)(void* instance, const wiper_impact_event* event, char* error, int error_size);
  int (*on_tick)(void* instance, const wiper_arm_measurement* arms, wiper_arm_command* command,
                 char* error, int error_size);
} wiper_controller_plugin_v2;

/* ---------------------------------------------------------------- version 1 */

typedef struct wiper_parameter {
  const char* name;
  const char* value; /* as the user wrote it */
} wiper_parameter;

typedef struct wiper_controller_plugin {
  int abi_version; /* WIPER_CONTROLLER_ABI_VERSION_1 */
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

/* What the loader calls first: a pointer to either table. */
typedef const void* (*wiper_controller_entry_function)(void);

#ifdef __cplusplus
}
#endif

#endif /* WIPER_CONTROLLER_ABI_H */
