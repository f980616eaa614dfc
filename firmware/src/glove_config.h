/*
 * Which IMU sits where: multiplexer channel, I2C address, and the hand segment it is glued to.
 *
 * Segment indices are positions in glove.joints.SEGMENT_NAMES; the order of the rows is the wire order and
 * must match resources/layouts.json (tests/glove/test_firmware_encoder.py checks both layouts).
 * Each TCA9548A channel carries two MPU9250: AD0 low (0x68) and AD0 high (0x69).
 */
#ifndef GLOVE_CONFIG_H
#define GLOVE_CONFIG_H

#include <stdint.h>

#define GLOVE_FIRMWARE_VERSION "1.0.0"
#define GLOVE_RATE_HZ 100
#define GLOVE_MUX_ADDRESS 0x70 /* TCA9548A with A0..A2 low */
#define GLOVE_I2C_HZ 400000    /* the MPU9250's fast mode: a 12-IMU sweep takes about 7 ms of the 10 */

/* The hand the glove is sewn for, sent in the hello (protocol 1.1): a left glove is the mirror image of a
 * right one, with the same wire order of segments. Chosen at build time (see platformio.ini). */
#if defined(GLOVE_HAND_LEFT) && !defined(GLOVE_HAND_RIGHT)
#define GLOVE_SIDE 2 /* GP_SIDE_LEFT */
#elif defined(GLOVE_HAND_RIGHT) && !defined(GLOVE_HAND_LEFT)
#define GLOVE_SIDE 1 /* GP_SIDE_RIGHT */
#else
#error "define exactly one of GLOVE_HAND_RIGHT or GLOVE_HAND_LEFT (see platformio.ini)"
#endif

typedef struct {
    uint8_t mux_channel;
    uint8_t i2c_address;
    uint8_t segment;
} glove_imu_slot;

#if defined(GLOVE_LAYOUT_FULL)
#define GLOVE_LAYOUT "full"
#define GLOVE_N_IMUS 12
static const glove_imu_slot GLOVE_SLOTS[GLOVE_N_IMUS] = {
    /* channel, address, segment */
    {0, 0x68, 0},  /* palm */
    {0, 0x69, 1},  /* thumb_metacarpal */
    {1, 0x68, 2},  /* thumb_proximal */
    {1, 0x69, 3},  /* thumb_distal */
    {2, 0x68, 4},  /* index_proximal */
    {2, 0x69, 5},  /* index_middle */
    {3, 0x68, 7},  /* middle_proximal */
    {3, 0x69, 8},  /* middle_middle */
    {4, 0x68, 10}, /* ring_proximal */
    {4, 0x69, 11}, /* ring_middle */
    {5, 0x68, 13}, /* little_proximal */
    {5, 0x69, 14}, /* little_middle */
};
#elif defined(GLOVE_LAYOUT_REDUCED)
#define GLOVE_LAYOUT "reduced"
#define GLOVE_N_IMUS 6
static const glove_imu_slot GLOVE_SLOTS[GLOVE_N_IMUS] = {
    /* channel, address, segment */
    {0, 0x68, 0},  /* palm */
    {0, 0x69, 1},  /* thumb_metacarpal */
    {1, 0x68, 3},  /* thumb_distal */
    {1, 0x69, 5},  /* index_middle */
    {2, 0x68, 8},  /* middle_middle */
    {2, 0x69, 10}, /* ring_proximal */
};
#else
#error "define GLOVE_LAYOUT_FULL or GLOVE_LAYOUT_REDUCED (see platformio.ini)"
#endif

#endif /* GLOVE_CONFIG_H */
