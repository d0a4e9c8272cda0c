/* uavtools_attitude.h - the UMN baseline attitude loops (pitch, roll, yaw damper), shared by the
 * baseline and the heading controllers; the twin of Baseline.attitude in uavtools/control/laws.py */
#ifndef UAVTOOLS_ATTITUDE_H
#define UAVTOOLS_ATTITUDE_H

#include "uavtools_blocks.h"

typedef struct {
    pi_loop pitch, roll;
    washout yaw;
    double rudder_limit, theta_trim, phi_trim;
    int s_theta, s_q, s_phi, s_p, s_r;                 /* sensor indices */
    int c_elevator, c_rudder, c_l_aileron, c_r_aileron; /* command indices */
} attitude_loops;

/* gains kp_PT ki_PT kp_PD kp_RT ki_RT kp_RD k_YD a_YD surface_limit; 0 on success */
int attitude_init(attitude_loops *a, const uavtools_controller_config *c, char *error, int size);
void attitude_update(attitude_loops *a, const double *sensors, double phi_cmd, double theta_cmd,
                     double *commands);

/* the common state of a controller object: its error message */
typedef struct { char error[256]; } controller_base;

#endif
