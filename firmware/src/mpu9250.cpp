#include "mpu9250.h"

#include <Arduino.h>

namespace {
/* MPU9250 registers (register map rev. 1.6). */
constexpr uint8_t SMPLRT_DIV = 0x19, CONFIG = 0x1A, GYRO_CONFIG = 0x1B, ACCEL_CONFIG = 0x1C, ACCEL_CONFIG2 = 0x1D;
constexpr uint8_t I2C_MST_CTRL = 0x24, I2C_SLV0_ADDR = 0x25, I2C_SLV0_REG = 0x26, I2C_SLV0_CTRL = 0x27;
constexpr uint8_t ACCEL_XOUT_H = 0x3B, EXT_SENS_DATA_00 = 0x49, I2C_SLV0_DO = 0x63, USER_CTRL = 0x6A;
constexpr uint8_t PWR_MGMT_1 = 0x6B, PWR_MGMT_2 = 0x6C, WHO_AM_I = 0x75;
/* AK8963 registers. */
constexpr uint8_t AK8963_ADDRESS = 0x0C, AK_HXL = 0x03, AK_CNTL1 = 0x0A, AK_CNTL2 = 0x0B, AK_ASAX = 0x10;
constexpr uint8_t AK_ST2_HOFL = 0x08;

int16_t clamp16(int32_t v) { return v > 32767 ? 32767 : (v < -32768 ? -32768 : (int16_t)v); }

bool saturated(const int16_t v[3]) {
    for (int k = 0; k < 3; k++)
        if (v[k] == 32767 || v[k] == -32768) return true;
    return false;
}
}  // namespace

bool Mpu9250::write_reg(uint8_t reg, uint8_t value) {
    bus_->beginTransmission(address_);
    bus_->write(reg);
    bus_->write(value);
    return bus_->endTransmission() == 0;
}

bool Mpu9250::read_regs(uint8_t reg, uint8_t *buf, uint8_t n) {
    bus_->beginTransmission(address_);
    bus_->write(reg);
    if (bus_->endTransmission(false) != 0) return false;  // repeated start
    if (bus_->requestFrom(address_, n) != n) return false;
    for (uint8_t i = 0; i < n; i++) buf[i] = (uint8_t)bus_->read();
    return true;
}

bool Mpu9250::ak8963_write(uint8_t reg, uint8_t value) {
    // One byte written by the MPU9250's I2C master through slave 0.
    bool ok = write_reg(I2C_SLV0_ADDR, AK8963_ADDRESS) && write_reg(I2C_SLV0_REG, reg) &&
              write_reg(I2C_SLV0_DO, value) && write_reg(I2C_SLV0_CTRL, 0x81);
    delay(10);
    return ok;
}

bool Mpu9250::ak8963_read(uint8_t reg, uint8_t *buf, uint8_t n) {
    bool ok = write_reg(I2C_SLV0_ADDR, 0x80 | AK8963_ADDRESS) && write_reg(I2C_SLV0_REG, reg) &&
              write_reg(I2C_SLV0_CTRL, 0x80 | n);
    delay(10);
    return ok && read_regs(EXT_SENS_DATA_00, buf, n);
}

bool Mpu9250::begin(TwoWire &bus, uint8_t address) {
    bus_ = &bus;
    address_ = address;
    ready_ = false;
    uint8_t who = 0;
    if (!write_reg(PWR_MGMT_1, 0x80)) return false;  // reset
    delay(100);
    if (!read_regs(WHO_AM_I, &who, 1) || (who != 0x71 && who != 0x73)) return false;  // MPU9250 or MPU9255
    bool ok = write_reg(PWR_MGMT_1, 0x01)          // clock from the gyroscope PLL
              && write_reg(PWR_MGMT_2, 0x00)       // all axes on
              && write_reg(CONFIG, 0x03)           // gyroscope DLPF 41 Hz, 1 kHz internal rate
              && write_reg(SMPLRT_DIV, 9)          // 1 kHz / (1 + 9) = 100 Hz
              && write_reg(GYRO_CONFIG, 0x18)      // +-2000 dps
              && write_reg(ACCEL_CONFIG, 0x10)     // +-8 g
              && write_reg(ACCEL_CONFIG2, 0x03)    // accelerometer DLPF 41 Hz
              && write_reg(USER_CTRL, 0x20)        // I2C master on (the AK8963 hangs off it)
              && write_reg(I2C_MST_CTRL, 0x0D);    // I2C master at 400 kHz
    ok = ok && ak8963_write(AK_CNTL2, 0x01);       // AK8963 soft reset
    ok = ok && ak8963_write(AK_CNTL1, 0x00);       // power down before changing mode
    ok = ok && ak8963_write(AK_CNTL1, 0x0F);       // fuse ROM access
    ok = ok && ak8963_read(AK_ASAX, asa_, 3);
    ok = ok && ak8963_write(AK_CNTL1, 0x00);
    ok = ok && ak8963_write(AK_CNTL1, 0x16);       // 16-bit output, continuous mode 2 (100 Hz)
    // From now on the master copies HXL..ST2 (7 bytes; reading ST2 releases the next sample) at every sample.
    ok = ok && write_reg(I2C_SLV0_ADDR, 0x80 | AK8963_ADDRESS) && write_reg(I2C_SLV0_REG, AK_HXL) &&
         write_reg(I2C_SLV0_CTRL, 0x87);
    ready_ = ok;
    return ok;
}

void Mpu9250::read(gp_imu_sample &out) {
    uint8_t b[21];
    out = gp_imu_sample{};
    if (!ready_ || !read_regs(ACCEL_XOUT_H, b, sizeof b)) {
        out.status = GP_STATUS_MISSING;
        return;
    }
    for (int k = 0; k < 3; k++) {
        out.acc[k] = (int16_t)((b[2 * k] << 8) | b[2 * k + 1]);       // big-endian
        out.gyr[k] = (int16_t)((b[8 + 2 * k] << 8) | b[9 + 2 * k]);   // after 2 bytes of temperature
    }
    int16_t m[3];
    for (int k = 0; k < 3; k++) {
        int16_t raw = (int16_t)(b[14 + 2 * k] | (b[15 + 2 * k] << 8));  // the AK8963 is little-endian
        // Factory sensitivity adjustment (AK8963 datasheet 8.3.11): H * ((ASA - 128) / 256 + 1).
        m[k] = clamp16((int32_t)raw * ((int32_t)asa_[k] + 128) / 256);
    }
    // The AK8963's axes in the accelerometer's frame: x = my, y = mx, z = -mz (MPU9250 datasheet fig. 4).
    out.mag[0] = m[1];
    out.mag[1] = m[0];
    out.mag[2] = clamp16(-(int32_t)m[2]);
    uint8_t st2 = b[20];
    if (saturated(out.gyr)) out.status |= GP_STATUS_GYR_SATURATED;
    if (saturated(out.acc)) out.status |= GP_STATUS_ACC_SATURATED;
    if (st2 & AK_ST2_HOFL) out.status |= GP_STATUS_MAG_OVERFLOW;
}
