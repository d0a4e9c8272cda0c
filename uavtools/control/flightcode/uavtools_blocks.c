/* uavtools_blocks.c - see uavtools_blocks.h */
#include <math.h>
#include <stdio.h>
#include <string.h>

#include "uavtools_blocks.h"

double clip(double value, double low, double high)
{
    return value < low ? low : (value > high ? high : value);
}

double wrap_angle(double angle)
{
    return remainder(angle, 2.0 * M_PI);
}

void pi_loop_init(pi_loop *loop, double kp, double ki, double kd, double low, double high, double dt)
{
    loop->kp = kp; loop->ki = ki; loop->kd = kd;
    loop->low = low; loop->high = high; loop->dt = dt; loop->integral = 0.0;
}

/* u = kp e + ki I - kd rate, limited; I integrates e (forward Euler) unless the output is
 * saturated and the error drives it further into the limit (UMN conditional anti-windup) */
double pi_loop_update(pi_loop *loop, double error, double rate)
{
    double u = loop->kp * error + loop->ki * loop->integral - loop->kd * rate;
    double push = loop->ki * error;
    if (!((u > loop->high && push > 0.0) || (u < loop->low && push < 0.0)))
        loop->integral = loop->integral + loop->dt * error;
    return clip(u, loop->low, loop->high);
}

/* k s/(s + a) by ZOH: y[k] = p y[k-1] + k x[k] - k x[k-1], p = exp(-a dt) */
void washout_init(washout *w, double gain, double pole, double dt, double x0)
{
    w->gain = gain; w->p = exp(-pole * dt); w->x_prev = x0; w->y = 0.0;
}

double washout_update(washout *w, double x)
{
    w->y = w->p * w->y + w->gain * x - w->gain * w->x_prev;
    w->x_prev = x;
    return w->y;
}

/* a/(s + a) by ZOH: y[k] = p y[k-1] + (1 - p) x[k-1] */
void low_pass_init(low_pass *f, double pole, double dt, double x0)
{
    f->p = exp(-pole * dt); f->b = 1.0 - f->p; f->x_prev = x0; f->y = x0;
}

double low_pass_update(low_pass *f, double x)
{
    f->y = f->p * f->y + f->b * f->x_prev;
    f->x_prev = x;
    return f->y;
}

int find_name(const char *const *names, int n, const char *name, const char *what,
              char *error, int error_size)
{
    for (int i = 0; i < n; i++)
        if (names[i] != NULL && strcmp(names[i], name) == 0)
            return i;
    if (error != NULL && error_size > 0)
        snprintf(error, (size_t)error_size, "no %s '%s' in the configuration", what, name);
    return -1;
}

int parameter(const uavtools_controller_config *c, const char *name, double *value,
              char *error, int error_size)
{
    int i = find_name(c->parameter_names, c->n_parameters, name, "parameter", error, error_size);
    if (i < 0)
        return -1;
    *value = c->parameters[i];
    return 0;
}
