/*
 * Host harness for glove_protocol.c: reads one command per line on stdin, writes one line of hex per command.
 *
 *   C <hex>                                    -> CRC-32 of the bytes, 8 hex digits
 *   D seq ts n (status g0 g1 g2 a0 a1 a2 m0 m1 m2)*n -> wire bytes of the data frame
 *   H seq ts n seg*n rate_mhz gyr_dps acc_g mag_nt fw_hex sn_hex layout_hex side -> wire bytes of the hello
 *   R <hex>                                    -> receiver results, comma-separated, of feeding the bytes
 *
 * An empty byte string is written "-". Used by tests/glove/test_firmware_encoder.py.
 */
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "glove_protocol.h"

#define LINE_MAX_CHARS 65536

static size_t unhex(const char *s, uint8_t *out, size_t cap) {
    size_t n = 0;
    if (strcmp(s, "-") == 0) return 0;
    while (s[0] && s[1] && n < cap) {
        unsigned v;
        if (sscanf(s, "%2x", &v) != 1) break;
        out[n++] = (uint8_t)v;
        s += 2;
    }
    return n;
}

static void print_hex(const uint8_t *p, size_t n) {
    size_t i;
    if (n == 0) fputs("-", stdout);
    for (i = 0; i < n; i++) printf("%02x", p[i]);
    putchar('\n');
}

static char *next(char **save) { return strtok_r(NULL, " \n", save); }

int main(void) {
    static char line[LINE_MAX_CHARS];
    static uint8_t bytes[LINE_MAX_CHARS / 2];
    uint8_t wire[GP_MAX_FRAME];
    gp_receiver rx;
    while (fgets(line, sizeof line, stdin)) {
        char *save = NULL;
        char *cmd = strtok_r(line, " \n", &save);
        if (!cmd) continue;
        if (cmd[0] == 'C') {
            size_t n = unhex(next(&save), bytes, sizeof bytes);
            printf("%08lx\n", (unsigned long)gp_crc32(bytes, n));
        } else if (cmd[0] == 'D') {
            gp_imu_sample imus[GP_MAX_IMUS];
            uint16_t seq = (uint16_t)strtoul(next(&save), NULL, 10);
            uint64_t ts = strtoull(next(&save), NULL, 10);
            uint8_t n = (uint8_t)strtoul(next(&save), NULL, 10), i, k;
            for (i = 0; i < n && i < GP_MAX_IMUS; i++) {
                imus[i].status = (uint8_t)strtoul(next(&save), NULL, 10);
                for (k = 0; k < 3; k++) imus[i].gyr[k] = (int16_t)strtol(next(&save), NULL, 10);
                for (k = 0; k < 3; k++) imus[i].acc[k] = (int16_t)strtol(next(&save), NULL, 10);
                for (k = 0; k < 3; k++) imus[i].mag[k] = (int16_t)strtol(next(&save), NULL, 10);
            }
            print_hex(wire, gp_frame_data(seq, ts, imus, n, wire, sizeof wire));
        } else if (cmd[0] == 'H') {
            gp_hello h;
            static char texts[3][GP_MAX_TEXT * 2 + 2];
            uint16_t seq = (uint16_t)strtoul(next(&save), NULL, 10);
            uint64_t ts = strtoull(next(&save), NULL, 10);
            uint8_t i, t;
            h.n_imus = (uint8_t)strtoul(next(&save), NULL, 10);
            for (i = 0; i < h.n_imus && i < GP_MAX_IMUS; i++) h.segments[i] = (uint8_t)strtoul(next(&save), NULL, 10);
            h.rate_mhz = (uint32_t)strtoul(next(&save), NULL, 10);
            h.gyr_full_scale_dps = (uint16_t)strtoul(next(&save), NULL, 10);
            h.acc_full_scale_g = (uint8_t)strtoul(next(&save), NULL, 10);
            h.mag_nt_per_lsb = (uint16_t)strtoul(next(&save), NULL, 10);
            for (t = 0; t < 3; t++) {
                size_t n = unhex(next(&save), (uint8_t *)texts[t], sizeof texts[t] - 1);
                texts[t][n] = '\0';
            }
            h.firmware_version = texts[0];
            h.serial_number = texts[1];
            h.layout = texts[2];
            h.side = (uint8_t)strtoul(next(&save), NULL, 10);
            print_hex(wire, gp_frame_hello(&h, seq, ts, wire, sizeof wire));
        } else if (cmd[0] == 'R') {
            size_t n = unhex(next(&save), bytes, sizeof bytes), i;
            int first = 1;
            gp_receiver_init(&rx);
            for (i = 0; i < n; i++) {
                int r = gp_receiver_feed(&rx, bytes[i]);
                if (r != GP_RX_NONE) {
                    printf(first ? "%d" : ",%d", r);
                    first = 0;
                }
            }
            puts(first ? "none" : "");
        } else {
            fprintf(stderr, "unknown command %s\n", cmd);
            return 2;
        }
    }
    return 0;
}
