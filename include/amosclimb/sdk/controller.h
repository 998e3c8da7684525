/* amosclimb controller SDK, C ABI (version 1): what a controller plug-in exports.
 *
 * A plug-in is a shared library with one C entry point, amosclimb_controller_entry, that
 * returns a table of functions. amosclimb loads it with dlopen, refuses a table whose
 * abi_version differs from AMOSCLIMB_SDK_ABI_VERSION, and then calls create, reset once per
 * trial, step once per control step, destroy at the end. C++ controllers need not write this
 * table by hand: amosclimb/sdk/controller.hpp builds it from a class (AMOSCLIMB_PLUGIN).
 *
 * What a controller sees is what the real AMOS II reports and what the paper's controller gets,
 * nothing more (no world state, no obstacle height):
 *   joint_angle_rad  19 servo position readings [rad], joint order below; uniform noise of
 *                    amplitude sensors.noise [rad] (0 unless set; the paper sweep uses 0.02).
 *   foot_contact     6 foot contact switches: +1 no contact, -1 contact (the foot's normal force
 *                    at or above the sensor's threshold in the urdf); no noise.
 *   infrared         6 leg infrared reflex sensors, 0 nothing in range .. 1 touching; range
 *                    from the urdf (1.3 cm) or sensors.ir_range_m; noise sensors.noise, clamped.
 *   ultrasonic       2 front ultrasonic sensors, left then right, 0 nothing within 0.40 m ..
 *                    1 near; noise sensors.noise, clamped to 0..1.
 * The HSP-5990TG servos of the real robot report position only (no torque or current), so the
 * frame has no torque channel. Readings are taken at the start of a control step; the targets
 * returned act at once, or controller.latency_steps control steps later.
 *
 * Joint order (targets and angles): R1_TC R1_CTr R1_FTi R2_TC R2_CTr R2_FTi R3_TC R3_CTr R3_FTi
 * L1_TC L1_CTr L1_FTi L2_TC L2_CTr L2_FTi L3_TC L3_CTr L3_FTi BJ (R/L right/left, 1 front,
 * 2 middle, 3 hind; BJ the backbone joint). Angles follow the urdf's joint axes
 * (models/amos2/README.md); targets are position-mode servo set points [rad], held to the
 * context's joint limits by the servos' mechanical stops. */
#ifndef AMOSCLIMB_SDK_CONTROLLER_H
#define AMOSCLIMB_SDK_CONTROLLER_H

#include <stdint.h>

#ifdef __cplusplus
extern "C" {
#endif

#define AMOSCLIMB_SDK_ABI_VERSION 1
#define AMOSCLIMB_SDK_JOINTS 19
#define AMOSCLIMB_SDK_LEGS 6

/* one control step's sensor readings */
typedef struct amosclimb_frame {
  double time_s;                                  /* simulated time [s] */
  double joint_angle_rad[AMOSCLIMB_SDK_JOINTS];   /* servo positions [rad] */
  double foot_contact[AMOSCLIMB_SDK_LEGS];        /* +1 no contact, -1 contact */
  double infrared[AMOSCLIMB_SDK_LEGS];            /* 0 .. 1 */
  double ultrasonic[2];                           /* left, right: 0 .. 1 */
} amosclimb_frame;

/* what a trial tells a controller at reset */
typedef struct amosclimb_context {
  double control_rate_hz;                         /* step() calls per simulated second */
  double joint_lower_rad[AMOSCLIMB_SDK_JOINTS];   /* urdf joint limits */
  double joint_upper_rad[AMOSCLIMB_SDK_JOINTS];
  const double* params;     /* controller.params values, in the order the table declares */
  const char* state_dir;    /* a directory kept across trials ("" when none; see the guide) */
} amosclimb_context;

/* one declared parameter: controller.params.NAME, a number within [min, max] */
typedef struct amosclimb_param {
  const char* name;
  double fallback;     /* used when the scenario does not set it */
  double min, max;
  const char* unit;
  const char* meaning;
} amosclimb_param;

typedef struct amosclimb_controller_api {
  uint32_t abi_version; /* AMOSCLIMB_SDK_ABI_VERSION */
  const char* name;
  const amosclimb_param* params;
  int param_count;
  const char* const* signal_names; /* optional named signals written into traces */
  int signal_count;
  void* (*create)(void);
  void (*destroy)(void* self);
  /* 0 on success; otherwise last_error() says why */
  int (*reset)(void* self, uint64_t seed, const amosclimb_context* context);
  /* writes the joint targets [rad], returns how many (must be 19) or < 0 on error;
   * signals has signal_count slots */
  int (*step)(void* self, const amosclimb_frame* frame, double* targets, int capacity,
              double* signals);
  const char* (*last_error)(void* self);
} amosclimb_controller_api;

/* the entry point every plug-in exports */
typedef const amosclimb_controller_api* (*amosclimb_controller_entry_fn)(void);
#define AMOSCLIMB_CONTROLLER_ENTRY "amosclimb_controller_entry"

/* the SDK library's version of the ABI and its joint names ("R1_TC" .. "BJ"; 0 outside 0..18) */
uint32_t amosclimb_sdk_abi_version(void);
const char* amosclimb_sdk_joint_name(int joint);

#ifdef __cplusplus
}
#endif

#endif
