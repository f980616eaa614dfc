/*
 * MPU9250 over I2C, with its AK8963 magnetometer read through the MPU9250's own I2C master, so one 21-byte
 * burst from ACCEL_XOUT_H returns accelerometer, temperature, gyroscope and magnetometer together.
 *
 * Settings match the hello: gyroscope +-2000 dps, accelerometer +-8 g, magnetometer 16-bit (0.15 uT/LSB),
 * digital low-pass 41 Hz, internal sample rate 100 Hz.
 */
#ifndef MPU9250_H
#define MPU9250_H

#include <Wire.h>
#include <stdint.h>

#include "glove_protocol.h"

class Mpu9250 {
public:
    /* Reset and configure the IMU at address on bus; false when it does not answer or is no MPU9250. */
    bool begin(TwoWire &bus, uint8_t address);

    /* One sample in the accelerometer's axes; status bits GP_STATUS_*. A failed read gives zero counts
     * and GP_STATUS_MISSING. */
    void read(gp_imu_sample &out);

    bool ready() const { return ready_; }

private:
    bool write_reg(uint8_t reg, uint8_t value);
    bool read_regs(uint8_t reg, uint8_t *buf, uint8_t n);
    bool ak8963_write(uint8_t reg, uint8_t value);
    bool ak8963_read(uint8_t reg, uint8_t *buf, uint8_t n);

    TwoWire *bus_ = nullptr;
    uint8_t address_ = 0x68;
    uint8_t asa_[3] = {128, 128, 128}; /* AK8963 factory sensitivity adjustment */
    bool ready_ = false;
};

#endif /* MPU9250_H */
