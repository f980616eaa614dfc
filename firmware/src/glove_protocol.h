/*
 * Glove Rehab wire protocol, version 1.0: the device side, in plain C99 (no allocation, no Arduino).
 *
 * Specification: docs/wire-protocol.md. The Python encoder (glove/protocol/messages.py) is the reference;
 * tests/glove/test_firmware_encoder.py compiles this file with gcc on the host and checks it produces the
 * same bytes for the same messages, and that its receiver accepts and refuses what the Python side does.
 *
 * On the wire every frame is 0x00, COBS(packet), 0x00. A packet is a 13-byte little-endian header
 * (major, minor, type, u16 sequence, u64 device time in us), a payload, and the CRC-32 (IEEE 802.3,
 * reflected polynomial 0xEDB88320, as zlib.crc32) of header and payload, little-endian.
 */
#ifndef GLOVE_PROTOCOL_H
#define GLOVE_PROTOCOL_H

#include <stddef.h>
#include <stdint.h>

#ifdef __cplusplus
extern "C" {
#endif

#define GP_PROTOCOL_MAJOR 1
#define GP_PROTOCOL_MINOR 1 /* 1.1: the hello ends with the side the glove is made for */

#define GP_MSG_HELLO 0x01         /* device -> host */
#define GP_MSG_DATA 0x02          /* device -> host */
#define GP_MSG_REQUEST_HELLO 0x10 /* host -> device */

#define GP_HEADER_SIZE 13
#define GP_CRC_SIZE 4
#define GP_MAX_PACKET 512
#define GP_MAX_IMUS 16 /* one per hand segment */
#define GP_MAX_TEXT 64 /* bytes of UTF-8 per hello string */
#define GP_SIDE_RIGHT 1 /* the hello's side byte (protocol 1.1) */
#define GP_SIDE_LEFT 2
#define GP_IMU_RECORD_SIZE 19
/* Longest frame on the wire: COBS adds one byte per 254, plus the two delimiters. */
#define GP_MAX_FRAME (GP_MAX_PACKET + GP_MAX_PACKET / 254 + 1 + 2)

/* Per-IMU status bits (glove/hardware/device.py). */
#define GP_STATUS_MISSING 0x01
#define GP_STATUS_GYR_SATURATED 0x02
#define GP_STATUS_ACC_SATURATED 0x04
#define GP_STATUS_MAG_OVERFLOW 0x08

/* Receiver results (negative: the frame was discarded, and why). */
#define GP_RX_NONE 0
#define GP_RX_ERR_COBS (-1)
#define GP_RX_ERR_CRC (-2)
#define GP_RX_ERR_VERSION (-3)
#define GP_RX_ERR_TYPE (-4)
#define GP_RX_ERR_OVERRUN (-5)
#define GP_RX_ERR_LAYOUT (-6)

/* One IMU's sample: raw counts in the accelerometer's axes (magnetometer already mapped onto them). */
typedef struct {
    uint8_t status;
    int16_t gyr[3];
    int16_t acc[3];
    int16_t mag[3];
} gp_imu_sample;

/* What the hello says about the glove. Strings are NUL-terminated UTF-8 of at most GP_MAX_TEXT bytes. */
typedef struct {
    uint8_t n_imus;
    uint8_t segments[GP_MAX_IMUS]; /* index into glove.joints.SEGMENT_NAMES, one per IMU in wire order */
    uint32_t rate_mhz;             /* sample rate in millihertz: 100 Hz = 100000 */
    uint16_t gyr_full_scale_dps;   /* 250, 500, 1000 or 2000 */
    uint8_t acc_full_scale_g;      /* 2, 4, 8 or 16 */
    uint16_t mag_nt_per_lsb;       /* 150 (16-bit AK8963) or 600 (14-bit) */
    const char *firmware_version;
    const char *serial_number; /* the USB serial number, so the host finds the glove again after a replug */
    const char *layout;        /* "full" or "reduced" */
    uint8_t side;              /* GP_SIDE_RIGHT or GP_SIDE_LEFT: the hand the glove is made for */
} gp_hello;

/* CRC-32 (IEEE 802.3) of n bytes; gp_crc32("123456789", 9) == 0xCBF43926. */
uint32_t gp_crc32(const uint8_t *data, size_t n);

/* COBS-encode n bytes into out (room for n + n / 254 + 1 bytes); returns the encoded length. */
size_t gp_cobs_encode(const uint8_t *in, size_t n, uint8_t *out);

/* Undo COBS (delimiters excluded); returns the decoded length, or -1 for input no encoder produces. */
int32_t gp_cobs_decode(const uint8_t *in, size_t n, uint8_t *out, size_t cap);

/* The wire bytes of a hello (delimiters included) in out; returns their number, 0 if invalid (a side other
 * than GP_SIDE_RIGHT or GP_SIDE_LEFT included) or cap too small.
 * seq is the sequence number the next data frame will carry. */
size_t gp_frame_hello(const gp_hello *hello, uint16_t seq, uint64_t timestamp_us, uint8_t *out, size_t cap);

/* The wire bytes of a data frame of n_imus samples; returns their number, 0 if invalid or cap too small. */
size_t gp_frame_data(uint16_t seq, uint64_t timestamp_us, const gp_imu_sample *imus, uint8_t n_imus,
                     uint8_t *out, size_t cap);

/* A byte-at-a-time receiver for the host's messages (request-hello). */
typedef struct {
    uint8_t buf[GP_MAX_FRAME];
    size_t len;
    uint8_t discarding; /* after an overrun: drop bytes up to the next delimiter */
} gp_receiver;

void gp_receiver_init(gp_receiver *rx);

/* Feed one byte. Returns the message type when it completes a valid frame, GP_RX_NONE when nothing
 * completed, or a negative GP_RX_ERR_* when a frame was discarded. */
int gp_receiver_feed(gp_receiver *rx, uint8_t byte);

#ifdef __cplusplus
}
#endif

#endif /* GLOVE_PROTOCOL_H */
