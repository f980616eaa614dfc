/* Glove Rehab wire protocol 1.0, device side. See glove_protocol.h and docs/wire-protocol.md. */
#include "glove_protocol.h"

#include <string.h>

/* CRC-32 four bits at a time: a 64-byte table instead of 1 KiB, ample for 25 kB/s on any MCU. */
static const uint32_t crc_nibble[16] = {
    0x00000000UL, 0x1DB71064UL, 0x3B6E20C8UL, 0x26D930ACUL, 0x76DC4190UL, 0x6B6B51F4UL, 0x4DB26158UL, 0x5005713CUL,
    0xEDB88320UL, 0xF00F9344UL, 0xD6D6A3E8UL, 0xCB61B38CUL, 0x9B64C2B0UL, 0x86D3D2D4UL, 0xA00AE278UL, 0xBDBDF21CUL,
};

uint32_t gp_crc32(const uint8_t *data, size_t n) {
    uint32_t crc = 0xFFFFFFFFUL;
    size_t i;
    for (i = 0; i < n; i++) {
        crc ^= data[i];
        crc = (crc >> 4) ^ crc_nibble[crc & 0x0F];
        crc = (crc >> 4) ^ crc_nibble[crc & 0x0F];
    }
    return crc ^ 0xFFFFFFFFUL;
}

size_t gp_cobs_encode(const uint8_t *in, size_t n, uint8_t *out) {
    size_t code_at = 0; /* where the current block's code byte goes */
    size_t o = 1;
    uint8_t code = 1;
    size_t i;
    for (i = 0; i < n; i++) {
        if (in[i] == 0) {
            out[code_at] = code;
            code_at = o++;
            code = 1;
        } else {
            out[o++] = in[i];
            code++;
            if (code == 0xFF) { /* 254 data bytes: a block without a zero after it */
                out[code_at] = code;
                code_at = o++;
                code = 1;
            }
        }
    }
    out[code_at] = code;
    return o;
}

int32_t gp_cobs_decode(const uint8_t *in, size_t n, uint8_t *out, size_t cap) {
    size_t i = 0, o = 0;
    if (n == 0) return -1;
    for (;;) {
        uint8_t code = in[i];
        size_t end = i + code, k;
        if (code == 0 || end > n) return -1;
        for (k = i + 1; k < end; k++) {
            if (in[k] == 0 || o >= cap) return -1;
            out[o++] = in[k];
        }
        if (end == n) return code == 0xFF ? -1 : (int32_t)o;
        if (code != 0xFF) {
            if (o >= cap) return -1;
            out[o++] = 0;
        }
        i = end;
    }
}

static void put_u16(uint8_t *p, uint16_t v) {
    p[0] = (uint8_t)v;
    p[1] = (uint8_t)(v >> 8);
}

static void put_u32(uint8_t *p, uint32_t v) {
    put_u16(p, (uint16_t)v);
    put_u16(p + 2, (uint16_t)(v >> 16));
}

static void put_u64(uint8_t *p, uint64_t v) {
    put_u32(p, (uint32_t)v);
    put_u32(p + 4, (uint32_t)(v >> 32));
}

static size_t put_header(uint8_t *p, uint8_t type, uint16_t seq, uint64_t timestamp_us) {
    p[0] = GP_PROTOCOL_MAJOR;
    p[1] = GP_PROTOCOL_MINOR;
    p[2] = type;
    put_u16(p + 3, seq);
    put_u64(p + 5, timestamp_us);
    return GP_HEADER_SIZE;
}

/* CRC the packet built in pkt[0..n), then frame it into out: 0x00, COBS, 0x00. */
static size_t finish(uint8_t *pkt, size_t n, uint8_t *out, size_t cap) {
    size_t enc;
    put_u32(pkt + n, gp_crc32(pkt, n));
    n += GP_CRC_SIZE;
    if (cap < n + n / 254 + 1 + 2) return 0;
    out[0] = 0;
    enc = gp_cobs_encode(pkt, n, out + 1);
    out[1 + enc] = 0;
    return enc + 2;
}

static size_t put_text(uint8_t *p, const char *s, int *ok) {
    size_t len = s ? strlen(s) : 0;
    if (len > GP_MAX_TEXT) {
        *ok = 0;
        return 0;
    }
    p[0] = (uint8_t)len;
    if (len) memcpy(p + 1, s, len);
    return 1 + len;
}

size_t gp_frame_hello(const gp_hello *h, uint16_t seq, uint64_t timestamp_us, uint8_t *out, size_t cap) {
    uint8_t pkt[GP_MAX_PACKET];
    size_t n;
    int ok = 1;
    if (h->n_imus < 1 || h->n_imus > GP_MAX_IMUS) return 0;
    if (h->side != GP_SIDE_RIGHT && h->side != GP_SIDE_LEFT) return 0;
    n = put_header(pkt, GP_MSG_HELLO, seq, timestamp_us);
    pkt[n++] = h->n_imus;
    memcpy(pkt + n, h->segments, h->n_imus);
    n += h->n_imus;
    put_u32(pkt + n, h->rate_mhz);
    put_u16(pkt + n + 4, h->gyr_full_scale_dps);
    pkt[n + 6] = h->acc_full_scale_g;
    put_u16(pkt + n + 7, h->mag_nt_per_lsb);
    n += 9;
    n += put_text(pkt + n, h->firmware_version, &ok);
    if (ok) n += put_text(pkt + n, h->serial_number, &ok);
    if (ok) n += put_text(pkt + n, h->layout, &ok);
    if (!ok) return 0;
    pkt[n++] = h->side;
    return finish(pkt, n, out, cap);
}

size_t gp_frame_data(uint16_t seq, uint64_t timestamp_us, const gp_imu_sample *imus, uint8_t n_imus,
                     uint8_t *out, size_t cap) {
    uint8_t pkt[GP_MAX_PACKET];
    size_t n;
    uint8_t i, k;
    if (n_imus < 1 || n_imus > GP_MAX_IMUS) return 0;
    n = put_header(pkt, GP_MSG_DATA, seq, timestamp_us);
    pkt[n++] = n_imus;
    for (i = 0; i < n_imus; i++) {
        const gp_imu_sample *s = &imus[i];
        pkt[n++] = s->status;
        for (k = 0; k < 3; k++, n += 2) put_u16(pkt + n, (uint16_t)s->gyr[k]);
        for (k = 0; k < 3; k++, n += 2) put_u16(pkt + n, (uint16_t)s->acc[k]);
        for (k = 0; k < 3; k++, n += 2) put_u16(pkt + n, (uint16_t)s->mag[k]);
    }
    return finish(pkt, n, out, cap);
}

void gp_receiver_init(gp_receiver *rx) {
    rx->len = 0;
    rx->discarding = 0;
}

static int check_packet(const uint8_t *pkt, int32_t n) {
    uint32_t crc;
    if (n < GP_HEADER_SIZE + GP_CRC_SIZE) return GP_RX_ERR_CRC;
    crc = (uint32_t)pkt[n - 4] | ((uint32_t)pkt[n - 3] << 8) | ((uint32_t)pkt[n - 2] << 16) | ((uint32_t)pkt[n - 1] << 24);
    if (gp_crc32(pkt, (size_t)n - GP_CRC_SIZE) != crc) return GP_RX_ERR_CRC;
    if (pkt[0] != GP_PROTOCOL_MAJOR) return GP_RX_ERR_VERSION;
    switch (pkt[2]) {
    case GP_MSG_REQUEST_HELLO:
        /* No payload, unless a newer minor appended fields. */
        if (pkt[1] <= GP_PROTOCOL_MINOR && n != GP_HEADER_SIZE + GP_CRC_SIZE) return GP_RX_ERR_LAYOUT;
        return GP_MSG_REQUEST_HELLO;
    case GP_MSG_HELLO:
    case GP_MSG_DATA:
        return pkt[2]; /* valid, though a device has no use for them (another device on a loopback) */
    default:
        return GP_RX_ERR_TYPE;
    }
}

int gp_receiver_feed(gp_receiver *rx, uint8_t byte) {
    uint8_t pkt[GP_MAX_PACKET];
    int32_t n;
    size_t len;
    if (byte != 0) {
        if (rx->discarding) return GP_RX_NONE;
        if (rx->len == sizeof rx->buf) {
            rx->discarding = 1;
            rx->len = 0;
            return GP_RX_ERR_OVERRUN;
        }
        rx->buf[rx->len++] = byte;
        return GP_RX_NONE;
    }
    len = rx->len;
    rx->len = 0;
    if (rx->discarding) {
        rx->discarding = 0;
        return GP_RX_NONE;
    }
    if (len == 0) return GP_RX_NONE; /* between two frames' delimiters */
    n = gp_cobs_decode(rx->buf, len, pkt, sizeof pkt);
    if (n < 0) return GP_RX_ERR_COBS;
    return check_packet(pkt, n);
}
