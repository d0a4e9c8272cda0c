/*
 * uavtools_blocks.h - the discrete blocks of the UMN control laws and the helpers that find
 * sensors, references, commands and parameters by name. Each block performs the operations of its
 * Python twin (uavtools/control/blocks.py) in the same order; build without floating-point
 * contraction (-ffp-contract=off) so that the two agree to the last bit.
 */
#ifndef UAVTOOLS_BLOCKS_H
#define UAVTOOLS_BLOCKS_H

#include "uavtools_controller.h"

typedef struct { double kp, ki, kd, low, high, dt, integral; } pi_loop;
typedef struct { double gain, p, x_prev, y; } washout;
typedef struct { double p, b, x_prev, y; } low_pass;

double clip(double value, double low, double high);
double wrap_angle(double angle);
void pi_loop_init(pi_loop *loop, double kp, double ki, double kd, double low, double high, double dt);
double pi_loop_update(pi_loop *loop, double error, double rate);
void washout_init(washout *w, double gain, double pole, double dt, double x0);
double washout_update(washout *w, double x);
void low_pass_init(low_pass *f, double pole, double dt, double x0);
double low_pass_update(low_pass *f, double x);

/* name lookups: the index, or -1 with a message written to error */
int find_name(const char *const *names, int n, const char *name, const char *what,
              char *error, int error_size);
int parameter(const uavtools_controller_config *c, const char *name, double *value,
              char *error, int error_size);

#endif
