/* baseline.c - the UMN baseline attitude controller as a uavtools controller library
 * (twin of uavtools.control.laws.Baseline). */
#include <stdlib.h>
#include <string.h>

#include "uavtools_attitude.h"

typedef struct {
    controller_base base;
    attitude_loops attitude;
    int r_phi, r_theta, n_commands;
} baseline;

int uavtools_controller_abi(void) { return UAVTOOLS_CONTROLLER_ABI; }

void *uavtools_controller_create(const uavtools_controller_config *c, char *error, int size)
{
    if (c->abi_version != UAVTOOLS_CONTROLLER_ABI) {
        if (error && size > 0) strncpy(error, "configuration of another ABI version", (size_t)size - 1);
        return NULL;
    }
    baseline *b = calloc(1, sizeof *b);
    if (b == NULL) return NULL;
    b->n_commands = c->n_commands;
    if (attitude_init(&b->attitude, c, error, size) ||
        (b->r_phi = find_name(c->reference_names, c->n_references, "phi_cmd", "reference", error, size)) < 0 ||
        (b->r_theta = find_name(c->reference_names, c->n_references, "theta_cmd", "reference", error, size)) < 0) {
        free(b);
        return NULL;
    }
    return b;
}

int uavtools_controller_step(void *self, double t, const double *sensors, const double *references,
                             double *commands)
{
    baseline *b = self;
    (void)t;
    for (int i = 0; i < b->n_commands; i++) commands[i] = 0.0;
    attitude_update(&b->attitude, sensors, references[b->r_phi], references[b->r_theta], commands);
    return 0;
}

const char *uavtools_controller_error(void *self) { return ((baseline *)self)->base.error; }

void uavtools_controller_destroy(void *self) { free(self); }
