/* lqr.c - the UMN LQR attitude controller (twin of uavtools.control.laws.Lqr): elevator from
 * [theta_cmd - dtheta, q, int(dtheta - theta_cmd)], aileron and rudder from
 * [phi_cmd - dphi, p, r, int(dphi - phi_cmd)]. */
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "uavtools_attitude.h"

typedef struct {
    controller_base base;
    double K_pitch[3], K_a[4], K_r[4], limit, dt, I_theta, I_phi, theta_trim, phi_trim;
    int s_theta, s_q, s_phi, s_p, s_r, r_phi, r_theta;
    int c_elevator, c_rudder, c_l_aileron, c_r_aileron, n_commands;
} lqr;

int uavtools_controller_abi(void) { return UAVTOOLS_CONTROLLER_ABI; }

static int vector(const uavtools_controller_config *c, const char *name, int n, double *out,
                  char *error, int size)
{
    char element[64];
    for (int i = 0; i < n; i++) {
        snprintf(element, sizeof element, "%s[%d]", name, i);
        if (parameter(c, element, &out[i], error, size)) return -1;
    }
    return 0;
}

void *uavtools_controller_create(const uavtools_controller_config *c, char *error, int size)
{
    if (c->abi_version != UAVTOOLS_CONTROLLER_ABI) {
        if (error && size > 0) strncpy(error, "configuration of another ABI version", (size_t)size - 1);
        return NULL;
    }
    lqr *q = calloc(1, sizeof *q);
    if (q == NULL) return NULL;
    const char *const *s = c->sensor_names, *const *m = c->command_names, *const *r = c->reference_names;
    q->n_commands = c->n_commands;
    q->dt = c->dt_s;
    if (vector(c, "K_pitch", 3, q->K_pitch, error, size) ||
        vector(c, "K_roll_aileron", 4, q->K_a, error, size) ||
        vector(c, "K_roll_rudder", 4, q->K_r, error, size) ||
        parameter(c, "surface_limit", &q->limit, error, size) ||
        (q->s_theta = find_name(s, c->n_sensors, "theta", "sensor", error, size)) < 0 ||
        (q->s_q = find_name(s, c->n_sensors, "q", "sensor", error, size)) < 0 ||
        (q->s_phi = find_name(s, c->n_sensors, "phi", "sensor", error, size)) < 0 ||
        (q->s_p = find_name(s, c->n_sensors, "p", "sensor", error, size)) < 0 ||
        (q->s_r = find_name(s, c->n_sensors, "r", "sensor", error, size)) < 0 ||
        (q->r_phi = find_name(r, c->n_references, "phi_cmd", "reference", error, size)) < 0 ||
        (q->r_theta = find_name(r, c->n_references, "theta_cmd", "reference", error, size)) < 0 ||
        (q->c_elevator = find_name(m, c->n_commands, "elevator", "command", error, size)) < 0 ||
        (q->c_rudder = find_name(m, c->n_commands, "rudder", "command", error, size)) < 0 ||
        (q->c_l_aileron = find_name(m, c->n_commands, "l_aileron", "command", error, size)) < 0 ||
        (q->c_r_aileron = find_name(m, c->n_commands, "r_aileron", "command", error, size)) < 0) {
        free(q);
        return NULL;
    }
    q->theta_trim = c->trim_sensors[q->s_theta];
    q->phi_trim = c->trim_sensors[q->s_phi];
    return q;
}

int uavtools_controller_step(void *self, double t, const double *sensors, const double *references,
                             double *commands)
{
    lqr *c = self;
    double limit = c->limit, *K = c->K_pitch, *Ka = c->K_a, *Kr = c->K_r;
    (void)t;
    for (int i = 0; i < c->n_commands; i++) commands[i] = 0.0;
    double e_theta = references[c->r_theta] - (sensors[c->s_theta] - c->theta_trim);
    double u = K[0] * e_theta + K[1] * sensors[c->s_q] + K[2] * c->I_theta;
    if (!((u > limit && K[2] * -e_theta > 0.0) || (u < -limit && K[2] * -e_theta < 0.0)))
        c->I_theta = c->I_theta - c->dt * e_theta;
    double de = clip(u, -limit, limit);
    double e_phi = references[c->r_phi] - (sensors[c->s_phi] - c->phi_trim);
    double p = sensors[c->s_p], r = sensors[c->s_r];
    double ua = Ka[0] * e_phi + Ka[1] * p + Ka[2] * r + Ka[3] * c->I_phi;
    double ur = Kr[0] * e_phi + Kr[1] * p + Kr[2] * r + Kr[3] * c->I_phi;
    if (!((ua > limit && Ka[3] * -e_phi > 0.0) || (ua < -limit && Ka[3] * -e_phi < 0.0)))
        c->I_phi = c->I_phi - c->dt * e_phi;
    double da = clip(ua, -limit, limit), dr = clip(ur, -limit, limit);
    commands[c->c_elevator] = de;
    commands[c->c_rudder] = dr;
    commands[c->c_l_aileron] = -da;
    commands[c->c_r_aileron] = da;
    return 0;
}

const char *uavtools_controller_error(void *self) { return ((lqr *)self)->base.error; }

void uavtools_controller_destroy(void *self) { free(self); }
