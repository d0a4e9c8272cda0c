/*
 * pil_board.c - a uavtools C controller as a standalone flight program, as a flight board runs it:
 * it speaks the UMN-style PIL packet (uavtools/pil/packets.py) over UDP to `uavtools pil`.
 *
 *   uavtools_board HOST PORT PARAMETERS_FILE
 *
 * It says hello to HOST:PORT until the simulation sends the configuration (a JSON object: the
 * sensor, reference and command names, the trim values, the input ranges, the sample time), creates
 * the controller linked into it (the ABI of uavtools_controller.h) with the gains in
 * PARAMETERS_FILE (lines "name value"), and answers every sensor packet with a command packet.
 * A bye packet or 10 s without a packet ends it; after 1 s without one it says hello again. Build: `uavtools flightcode --build-board DIR`.
 * The packet is little-endian; so must the host be (checked at start).
 */
#ifndef _DEFAULT_SOURCE
#define _DEFAULT_SOURCE
#endif
#include <arpa/inet.h>
#include <errno.h>
#include <math.h>
#include <poll.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/socket.h>
#include <time.h>
#include <unistd.h>

#include "uavtools_controller.h"

enum { SENSORS = 1, COMMANDS = 2, HELLO = 3, CONFIG = 4, BYE = 5 };
enum { HEADER = 22, MAX_VALUES = 256, MAX_NAMES = 64, MAX_PARAMETERS = 512, N_SENSORS = 19, N_REFERENCES = 12 };

static uint16_t crc16(const uint8_t *p, size_t n)
{
    uint16_t crc = 0xFFFF;
    for (size_t i = 0; i < n; i++) {
        crc ^= (uint16_t)(p[i] << 8);
        for (int b = 0; b < 8; b++) crc = (crc & 0x8000) ? (uint16_t)((crc << 1) ^ 0x1021) : (uint16_t)(crc << 1);
    }
    return crc;
}

static void put32(uint8_t *p, uint32_t v) { for (int i = 0; i < 4; i++) p[i] = (uint8_t)(v >> (8 * i)); }
static uint32_t get32(const uint8_t *p) { return p[0] | p[1] << 8 | p[2] << 16 | (uint32_t)p[3] << 24; }

static size_t encode(uint8_t *out, int type, uint32_t seq, uint32_t ack, double t, const double *v, int n)
{
    out[0] = 'U'; out[1] = 'V'; out[2] = 1; out[3] = (uint8_t)type;
    put32(out + 4, seq); put32(out + 8, ack);
    memcpy(out + 12, &t, 8);
    out[20] = (uint8_t)n; out[21] = (uint8_t)(n >> 8);
    memcpy(out + HEADER, v, 8 * (size_t)n);
    size_t len = HEADER + 8 * (size_t)n;
    uint16_t crc = crc16(out, len);
    out[len] = (uint8_t)crc; out[len + 1] = (uint8_t)(crc >> 8);
    return len + 2;
}

/* A valid packet's type (and fields), or 0: wrong magic, version, length or CRC. */
static int decode(const uint8_t *p, size_t len, uint32_t *seq, double *t, const uint8_t **payload, int *count)
{
    if (len < HEADER + 2 || p[0] != 'U' || p[1] != 'V' || p[2] != 1) return 0;
    int n = p[20] | p[21] << 8;
    size_t want = HEADER + (p[3] == CONFIG ? (size_t)n : 8 * (size_t)n) + 2;
    if (len != want || crc16(p, len - 2) != (uint16_t)(p[len - 2] | p[len - 1] << 8)) return 0;
    *seq = get32(p + 4);
    memcpy(t, p + 12, 8);
    *payload = p + HEADER;
    *count = n;
    return p[3];
}

/* --- the configuration: a JSON object written by json.dumps (a regular, known shape) ---------------- */
static const char *after_key(const char *json, const char *key)
{
    char pattern[80];
    snprintf(pattern, sizeof pattern, "\"%s\": ", key);
    const char *p = strstr(json, pattern);
    return p ? p + strlen(pattern) : NULL;
}

static int string_array(const char *json, const char *key, char names[][48], int max)
{
    const char *p = after_key(json, key);
    if (!p || *p != '[') return -1;
    int n = 0;
    for (p++; *p && *p != ']';) {
        if (*p == '"') {
            const char *end = strchr(p + 1, '"');
            if (!end || n >= max || end - p - 1 >= 48) return -1;
            memcpy(names[n], p + 1, (size_t)(end - p - 1));
            names[n][end - p - 1] = 0;
            n++;
            p = end + 1;
        } else p++;
    }
    return n;
}

static double number(const char *p) { return strncmp(p, "-Infinity", 9) == 0 ? -INFINITY :
                                              strncmp(p, "Infinity", 8) == 0 ? INFINITY : strtod(p, NULL); }

/* The value of "name" in the object under "key" ([index] of an array value), or NAN. */
static double object_value(const char *json, const char *key, const char *name, int index)
{
    const char *p = after_key(json, key);
    if (!p || *p != '{') return NAN;
    const char *end = strchr(p, '}');
    char pattern[64];
    snprintf(pattern, sizeof pattern, "\"%s\": ", name);
    const char *q = strstr(p, pattern);
    if (!q || (end && q > end)) return NAN;
    q += strlen(pattern);
    if (*q == '[') {
        q++;
        for (int i = 0; i < index; i++) { q = strchr(q, ','); if (!q) return NAN; q += 2; }
    }
    return number(q);
}

typedef struct {
    char sensors[MAX_NAMES][48], references[MAX_NAMES][48], commands[MAX_NAMES][48];
    const char *sensor_p[MAX_NAMES], *reference_p[MAX_NAMES], *command_p[MAX_NAMES], *parameter_p[MAX_PARAMETERS];
    double trim_sensors[MAX_NAMES], trim_commands[MAX_NAMES], cmin[MAX_NAMES], cmax[MAX_NAMES];
    char parameter_names[MAX_PARAMETERS][64];
    double parameters[MAX_PARAMETERS];
    int n_parameters;
    uavtools_controller_config c;
} board_config;

static int configure(board_config *b, const char *json, char *error, int size)
{
    int ns = string_array(json, "sensor_names", b->sensors, MAX_NAMES);
    int nr = string_array(json, "reference_names", b->references, MAX_NAMES);
    int nc = string_array(json, "command_names", b->commands, MAX_NAMES);
    const char *dt = after_key(json, "frame_period_s");
    if (ns < 0 || nr < 0 || nc < 0 || !dt) { snprintf(error, (size_t)size, "configuration: not the expected JSON"); return -1; }
    for (int i = 0; i < ns; i++) { b->sensor_p[i] = b->sensors[i]; b->trim_sensors[i] = object_value(json, "trim_sensors", b->sensors[i], 0); }
    for (int i = 0; i < nr; i++) b->reference_p[i] = b->references[i];
    for (int i = 0; i < nc; i++) {
        b->command_p[i] = b->commands[i];
        b->trim_commands[i] = object_value(json, "trim_inputs", b->commands[i], 0);
        b->cmin[i] = object_value(json, "input_ranges", b->commands[i], 0);
        b->cmax[i] = object_value(json, "input_ranges", b->commands[i], 1);
        if (isnan(b->trim_commands[i])) b->trim_commands[i] = 0.0;
    }
    for (int i = 0; i < b->n_parameters; i++) b->parameter_p[i] = b->parameter_names[i];
    b->c = (uavtools_controller_config){UAVTOOLS_CONTROLLER_ABI, number(dt), ns, b->sensor_p, b->trim_sensors,
                                        nr, b->reference_p, nc, b->command_p, b->trim_commands, b->cmin, b->cmax,
                                        b->n_parameters, b->parameter_p, b->parameters};
    return 0;
}

static double now_s(void)
{
    struct timespec ts;
    clock_gettime(CLOCK_MONOTONIC, &ts);
    return ts.tv_sec + 1e-9 * ts.tv_nsec;
}

int main(int argc, char **argv)
{
    const uint16_t one = 1;
    if (*(const uint8_t *)&one != 1) { fprintf(stderr, "uavtools_board: needs a little-endian host\n"); return 2; }
    if (argc != 4) { fprintf(stderr, "usage: %s HOST PORT PARAMETERS_FILE\n", argv[0]); return 2; }
    static board_config b;
    FILE *f = fopen(argv[3], "r");
    if (!f) { fprintf(stderr, "uavtools_board: cannot read %s: %s\n", argv[3], strerror(errno)); return 2; }
    while (b.n_parameters < MAX_PARAMETERS &&
           fscanf(f, "%63s %lf", b.parameter_names[b.n_parameters], &b.parameters[b.n_parameters]) == 2)
        b.n_parameters++;
    fclose(f);
    struct sockaddr_in sim = {0};
    sim.sin_family = AF_INET;
    sim.sin_port = htons((uint16_t)atoi(argv[2]));
    if (inet_pton(AF_INET, argv[1], &sim.sin_addr) != 1) { fprintf(stderr, "uavtools_board: bad host %s\n", argv[1]); return 2; }
    int s = socket(AF_INET, SOCK_DGRAM, 0);
    struct sockaddr_in local = {0};
    local.sin_family = AF_INET;
    /* on the loopback when the simulation is there, else on every interface */
    local.sin_addr.s_addr = (ntohl(sim.sin_addr.s_addr) >> 24) == 127 ? sim.sin_addr.s_addr : htonl(INADDR_ANY);
    if (s < 0 || bind(s, (struct sockaddr *)&local, sizeof local) < 0) { perror("uavtools_board: socket"); return 1; }
    static uint8_t in[65536], out[HEADER + 8 * MAX_VALUES + 2];
    static char json[65536], error[256];
    void *controller = NULL;
    double commands[MAX_NAMES], last_packet = now_s(), last_hello = 0.0;
    uint32_t out_seq = 0;
    long answered = 0, rejected = 0;
    for (;;) {
        double t0 = now_s();
        if (!controller && t0 - last_hello > 0.1) {
            size_t n = encode(out, HELLO, 0, 0, 0.0, NULL, 0);
            sendto(s, out, n, 0, (struct sockaddr *)&sim, sizeof sim);
            last_hello = t0;
        }
        struct pollfd pfd = {s, POLLIN, 0};
        if (poll(&pfd, 1, 50) <= 0) {
            if (now_s() - last_packet > 10.0) break;
            if (controller && now_s() - last_packet > 1.0) {   /* quiet: say hello to the next run */
                uavtools_controller_destroy(controller);
                controller = NULL;
            }
            continue;
        }
        ssize_t len = recv(s, in, sizeof in, 0);
        if (len <= 0) continue;
        last_packet = now_s();
        uint32_t seq; double t; const uint8_t *payload; int count;
        int type = decode(in, (size_t)len, &seq, &t, &payload, &count);
        if (type == 0) { rejected++; continue; }
        if (type == BYE) break;
        if (type == CONFIG) {
            if ((size_t)count >= sizeof json) { rejected++; continue; }
            memcpy(json, payload, (size_t)count);
            json[count] = 0;
            if (controller) uavtools_controller_destroy(controller);
            controller = NULL;
            if (configure(&b, json, error, sizeof error) == 0)
                controller = uavtools_controller_create(&b.c, error, sizeof error);
            if (!controller) { fprintf(stderr, "uavtools_board: %s\n", error); return 1; }
            size_t n = encode(out, HELLO, 0, seq, 0.0, NULL, 0);
            sendto(s, out, n, 0, (struct sockaddr *)&sim, sizeof sim);
        } else if (type == SENSORS && controller) {
            double v[N_SENSORS + N_REFERENCES];
            if (count != N_SENSORS + N_REFERENCES || b.c.n_sensors != N_SENSORS || b.c.n_references != N_REFERENCES) {
                rejected++;
                continue;
            }
            memcpy(v, payload, sizeof v);
            if (uavtools_controller_step(controller, t, v, v + N_SENSORS, commands)) {
                fprintf(stderr, "uavtools_board: %s\n", uavtools_controller_error(controller));
                return 1;
            }
            size_t n = encode(out, COMMANDS, ++out_seq, seq, t, commands, b.c.n_commands);
            sendto(s, out, n, 0, (struct sockaddr *)&sim, sizeof sim);
            answered++;
        }
    }
    printf("{\"answered\": %ld, \"rejected\": %ld}\n", answered, rejected);
    if (controller) uavtools_controller_destroy(controller);
    close(s);
    return 0;
}
