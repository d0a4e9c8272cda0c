/* heading.c - the UMN heading, altitude and airspeed loops around the baseline attitude loops
 * (twin of uavtools.control.laws.Heading). */
#include <stdlib.h>
#include <string.h>

#include "uavtools_attitude.h"

typedef struct {
    controller_base base;
    attitude_loops attitude;
    pi_loop speed, height;
    low_pass h_filter, V_filter;
    double kp_heading, phi_limit, psi_trim, h_trim, V_trim;
    int s_psi, s_h, s_ias, r_psi, r_h, r_ias, c_throttle, n_commands;
} heading;

int uavtools_controller_abi(void) { return UAVTOOLS_CONTROLLER_ABI; }

void *uavtools_controller_create(const uavtools_controller_config *c, char *error, int size)
{
    if (c->abi_version != UAVTOOLS_CONTROLLER_ABI) {
        if (error && size > 0) strncpy(error, "configuration of another ABI version", (size_t)size - 1);
        return NULL;
    }
    heading *h = calloc(1, sizeof *h);
    if (h == NULL) return NULL;
    double kp_VT, ki_VT, kp_AT, ki_AT, kp_HT, phi_limit, theta_limit, pole;
    const char *const *s = c->sensor_names, *const *r = c->reference_names;
    h->n_commands = c->n_commands;
    if (attitude_init(&h->attitude, c, error, size) ||
        parameter(c, "kp_VT", &kp_VT, error, size) || parameter(c, "ki_VT", &ki_VT, error, size) ||
        parameter(c, "kp_AT", &kp_AT, error, size) || parameter(c, "ki_AT", &ki_AT, error, size) ||
        parameter(c, "kp_HT", &kp_HT, error, size) || parameter(c, "phi_limit", &phi_limit, error, size) ||
        parameter(c, "theta_limit", &theta_limit, error, size) ||
        parameter(c, "filter_pole", &pole, error, size) ||
        (h->s_psi = find_name(s, c->n_sensors, "psi", "sensor", error, size)) < 0 ||
        (h->s_h = find_name(s, c->n_sensors, "h", "sensor", error, size)) < 0 ||
        (h->s_ias = find_name(s, c->n_sensors, "ias", "sensor", error, size)) < 0 ||
        (h->r_psi = find_name(r, c->n_references, "psi_cmd", "reference", error, size)) < 0 ||
        (h->r_h = find_name(r, c->n_references, "h_cmd", "reference", error, size)) < 0 ||
        (h->r_ias = find_name(r, c->n_references, "ias_cmd", "reference", error, size)) < 0 ||
        (h->c_throttle = find_name(c->command_names, c->n_commands, "throttle", "command", error, size)) < 0) {
        free(h);
        return NULL;
    }
    double throttle = c->trim_commands[h->c_throttle];
    pi_loop_init(&h->speed, kp_VT, ki_VT, 0.0, c->command_min[h->c_throttle] - throttle,
                 c->command_max[h->c_throttle] - throttle, c->dt_s);
    pi_loop_init(&h->height, kp_AT, ki_AT, 0.0, -theta_limit, theta_limit, c->dt_s);
    h->kp_heading = kp_HT;
    h->phi_limit = phi_limit;
    h->psi_trim = c->trim_sensors[h->s_psi];
    h->h_trim = c->trim_sensors[h->s_h];
    h->V_trim = c->trim_sensors[h->s_ias];
    low_pass_init(&h->h_filter, pole, c->dt_s, h->h_trim);
    low_pass_init(&h->V_filter, pole, c->dt_s, h->V_trim);
    return h;
}

int uavtools_controller_step(void *self, double t, const double *sensors, const double *references,
                             double *commands)
{
    heading *h = self;
    (void)t;
    for (int i = 0; i < h->n_commands; i++) commands[i] = 0.0;
    double altitude = low_pass_update(&h->h_filter, sensors[h->s_h]);
    double speed = low_pass_update(&h->V_filter, sensors[h->s_ias]);
    double e_psi = wrap_angle(h->psi_trim + references[h->r_psi] - sensors[h->s_psi]);
    double phi_cmd = clip(h->kp_heading * e_psi, -h->phi_limit, h->phi_limit);
    double theta_cmd = pi_loop_update(&h->height, h->h_trim + references[h->r_h] - altitude, 0.0);
    double throttle = pi_loop_update(&h->speed, h->V_trim + references[h->r_ias] - speed, 0.0);
    attitude_update(&h->attitude, sensors, phi_cmd, theta_cmd, commands);
    commands[h->c_throttle] = throttle;
    return 0;
}

const char *uavtools_controller_error(void *self) { return ((heading *)self)->base.error; }

void uavtools_controller_destroy(void *self) { free(self); }
