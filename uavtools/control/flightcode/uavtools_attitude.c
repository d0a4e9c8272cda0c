/* uavtools_attitude.c - see uavtools_attitude.h */
#include "uavtools_attitude.h"

int attitude_init(attitude_loops *a, const uavtools_controller_config *c, char *error, int size)
{
    double kp_PT, ki_PT, kp_PD, kp_RT, ki_RT, kp_RD, k_YD, a_YD, limit;
    if (parameter(c, "kp_PT", &kp_PT, error, size) || parameter(c, "ki_PT", &ki_PT, error, size) ||
        parameter(c, "kp_PD", &kp_PD, error, size) || parameter(c, "kp_RT", &kp_RT, error, size) ||
        parameter(c, "ki_RT", &ki_RT, error, size) || parameter(c, "kp_RD", &kp_RD, error, size) ||
        parameter(c, "k_YD", &k_YD, error, size) || parameter(c, "a_YD", &a_YD, error, size) ||
        parameter(c, "surface_limit", &limit, error, size))
        return -1;
    const char *const *s = c->sensor_names;
    const char *const *m = c->command_names;
    if ((a->s_theta = find_name(s, c->n_sensors, "theta", "sensor", error, size)) < 0 ||
        (a->s_q = find_name(s, c->n_sensors, "q", "sensor", error, size)) < 0 ||
        (a->s_phi = find_name(s, c->n_sensors, "phi", "sensor", error, size)) < 0 ||
        (a->s_p = find_name(s, c->n_sensors, "p", "sensor", error, size)) < 0 ||
        (a->s_r = find_name(s, c->n_sensors, "r", "sensor", error, size)) < 0 ||
        (a->c_elevator = find_name(m, c->n_commands, "elevator", "command", error, size)) < 0 ||
        (a->c_rudder = find_name(m, c->n_commands, "rudder", "command", error, size)) < 0 ||
        (a->c_l_aileron = find_name(m, c->n_commands, "l_aileron", "command", error, size)) < 0 ||
        (a->c_r_aileron = find_name(m, c->n_commands, "r_aileron", "command", error, size)) < 0)
        return -1;
    pi_loop_init(&a->pitch, kp_PT, ki_PT, kp_PD, -limit, limit, c->dt_s);
    pi_loop_init(&a->roll, kp_RT, ki_RT, kp_RD, -limit, limit, c->dt_s);
    washout_init(&a->yaw, k_YD, a_YD, c->dt_s, c->trim_sensors[a->s_r]);
    a->rudder_limit = limit;
    a->theta_trim = c->trim_sensors[a->s_theta];
    a->phi_trim = c->trim_sensors[a->s_phi];
    return 0;
}

void attitude_update(attitude_loops *a, const double *sensors, double phi_cmd, double theta_cmd,
                     double *commands)
{
    double e_theta = theta_cmd - (sensors[a->s_theta] - a->theta_trim);
    double de = pi_loop_update(&a->pitch, e_theta, sensors[a->s_q]);
    double e_phi = phi_cmd - (sensors[a->s_phi] - a->phi_trim);
    double da = pi_loop_update(&a->roll, e_phi, sensors[a->s_p]);
    double dr = clip(washout_update(&a->yaw, sensors[a->s_r]), -a->rudder_limit, a->rudder_limit);
    commands[a->c_elevator] = de;
    commands[a->c_rudder] = dr;
    commands[a->c_l_aileron] = -da;
    commands[a->c_r_aileron] = da;
}
