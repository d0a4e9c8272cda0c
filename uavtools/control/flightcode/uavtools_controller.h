/*
 * uavtools_controller.h - the plain C ABI of a uavtools flight controller (ABI version 1).
 *
 * A controller is a shared library that exports the five functions below. uavtools (or any other
 * host: a flight computer, a PIL bridge) calls create() once, step() at the controller's sample
 * time, and destroy() at the end. Everything is SI units and radians. Vectors are passed in the
 * order of the name arrays in the configuration, so a controller finds what it needs by name and
 * works for any aircraft that provides those names:
 *
 *   sensors     the sensor vector; uavtools passes the UMN SIL 19 first, in their order
 *               (phi theta psi p q r ax ay az h ias alpha beta lat lon alt vn ve vd), then others
 *   references  the UMN 12 reference commands, perturbations from trim
 *               (phi_cmd theta_cmd psi_cmd p_cmd q_cmd r_cmd ias_cmd h_cmd gndtrk_cmd aoa_cmd
 *                aos_cmd gamma_cmd)
 *   commands    perturbations added to the trim before the servos; uavtools passes the UMN 7
 *               (throttle elevator rudder l_aileron r_aileron l_flap r_flap) for the UMN aircraft;
 *               a controller sets the ones it drives and leaves the others at 0
 *   parameters  the gains, by name ("kp_PT", or "K_pitch[0]" for the elements of a vector)
 *
 * No function keeps a pointer into the configuration after create() returns.
 */
#ifndef UAVTOOLS_CONTROLLER_H
#define UAVTOOLS_CONTROLLER_H

#ifdef __cplusplus
extern "C" {
#endif

#define UAVTOOLS_CONTROLLER_ABI 1

typedef struct uavtools_controller_config {
    int abi_version;                     /* UAVTOOLS_CONTROLLER_ABI */
    double dt_s;                         /* the controller's sample time */
    int n_sensors;
    const char *const *sensor_names;
    const double *trim_sensors;          /* the true sensor values at the trim */
    int n_references;
    const char *const *reference_names;
    int n_commands;
    const char *const *command_names;
    const double *trim_commands;         /* the trim value of each command's input */
    const double *command_min;           /* each input's range (absolute values) */
    const double *command_max;
    int n_parameters;
    const char *const *parameter_names;
    const double *parameters;
} uavtools_controller_config;

/* The ABI version the library was built for (UAVTOOLS_CONTROLLER_ABI). */
int uavtools_controller_abi(void);

/* A new controller, or NULL with a message in error (at most error_size bytes, terminated). */
void *uavtools_controller_create(const uavtools_controller_config *config, char *error, int error_size);

/* One sample: reads sensors and references, writes commands (n_commands values). 0 on success;
 * otherwise uavtools_controller_error() says why. */
int uavtools_controller_step(void *controller, double t, const double *sensors,
                             const double *references, double *commands);

/* Why the last call failed. */
const char *uavtools_controller_error(void *controller);

void uavtools_controller_destroy(void *controller);

#ifdef __cplusplus
}
#endif

#endif
