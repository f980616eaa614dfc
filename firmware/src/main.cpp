/*
 * Glove Rehab reference firmware: Teensy 4.0, TCA9548A multiplexer, 6 or 12 MPU9250, wire protocol 1.0.
 *
 * Every 10 ms: timestamp, sweep the IMUs through the multiplexer, send one data frame. A hello goes out when
 * the host opens the port (DTR rises) and whenever it sends a request-hello. The device clock is micros()
 * extended to 64 bits, so timestamps never wrap; the sequence number counts every sampled frame, sent or
 * not, so the host can count what it missed.
 */
#include <Arduino.h>
#include <Wire.h>

#include "glove_config.h"
#include "glove_protocol.h"
#include "mpu9250.h"

namespace {
constexpr uint32_t PERIOD_US = 1000000UL / GLOVE_RATE_HZ;

Mpu9250 imus[GLOVE_N_IMUS];
gp_imu_sample samples[GLOVE_N_IMUS];
gp_receiver rx;
uint8_t wire_buf[GP_MAX_FRAME];
char serial_number[16];
gp_hello hello;

uint16_t seq = 0;
bool hello_due = false;
bool host_was_open = false;
uint32_t next_sample_us = 0;
uint32_t unsent_frames = 0;  // frames the USB buffer had no room for (the host stopped reading)

uint64_t micros64() {
    // micros() wraps every 71.6 minutes; count the wraps. Called at least every 10 ms, far more often.
    static uint32_t last = 0, high = 0;
    uint32_t now = micros();
    if (now < last) high++;
    last = now;
    return ((uint64_t)high << 32) | now;
}

void select_channel(uint8_t channel) {
    static int current = -1;
    if (channel == current) return;
    Wire.beginTransmission(GLOVE_MUX_ADDRESS);
    Wire.write((uint8_t)(1u << channel));
    current = Wire.endTransmission() == 0 ? channel : -1;
}

void init_imus() {
    // Once, at boot: configuring an MPU9250 takes ~150 ms of delays, which would cost frames later on.
    // An IMU that does not answer here stays GP_STATUS_MISSING until the glove is restarted.
    for (int i = 0; i < GLOVE_N_IMUS; i++) {
        select_channel(GLOVE_SLOTS[i].mux_channel);
        imus[i].begin(Wire, GLOVE_SLOTS[i].i2c_address);
    }
}

void make_serial_number() {
    // The same number Teensyduino puts in the USB iSerial string (usb_init_serialnumber), so the host
    // can find this glove again by it whatever port name it comes back under.
    uint32_t num = HW_OCOTP_MAC0 & 0xFFFFFF;
    if (num < 10000000) num *= 10;
    snprintf(serial_number, sizeof serial_number, "%lu", (unsigned long)num);
}

bool send(size_t n) {
    if (n == 0 || (size_t)Serial.availableForWrite() < n) return false;  // never block the sampling
    Serial.write(wire_buf, n);
    return true;
}

void service_host() {
    bool open = Serial.dtr();
    if (open && !host_was_open) {
        hello_due = true;  // a host opened the port: greet it
        gp_receiver_init(&rx);
    }
    host_was_open = open;
    while (Serial.available() > 0) {
        if (gp_receiver_feed(&rx, (uint8_t)Serial.read()) == GP_MSG_REQUEST_HELLO) hello_due = true;
    }
}
}  // namespace

void setup() {
    Serial.begin(921600);  // USB CDC ignores the rate; a UART build would need it (docs/wire-protocol.md)
    Wire.begin();
    Wire.setClock(GLOVE_I2C_HZ);
    make_serial_number();
    hello.n_imus = GLOVE_N_IMUS;
    for (int i = 0; i < GLOVE_N_IMUS; i++) hello.segments[i] = GLOVE_SLOTS[i].segment;
    hello.rate_mhz = GLOVE_RATE_HZ * 1000UL;
    hello.gyr_full_scale_dps = 2000;
    hello.acc_full_scale_g = 8;
    hello.mag_nt_per_lsb = 150;
    hello.firmware_version = GLOVE_FIRMWARE_VERSION;
    hello.serial_number = serial_number;
    hello.layout = GLOVE_LAYOUT;
    hello.side = GLOVE_SIDE;
    gp_receiver_init(&rx);
    init_imus();
    next_sample_us = micros();
}

void loop() {
    service_host();
    if ((int32_t)(micros() - next_sample_us) < 0) return;
    next_sample_us += PERIOD_US;
    uint64_t t_us = micros64();
    for (int i = 0; i < GLOVE_N_IMUS; i++) {
        select_channel(GLOVE_SLOTS[i].mux_channel);
        imus[i].read(samples[i]);
    }
    if (Serial.dtr()) {
        if (hello_due && send(gp_frame_hello(&hello, seq, t_us, wire_buf, sizeof wire_buf))) hello_due = false;
        if (!send(gp_frame_data(seq, t_us, samples, GLOVE_N_IMUS, wire_buf, sizeof wire_buf))) unsent_frames++;
    }
    seq++;  // counts sampled frames: the host sees a gap for every frame it did not get
    // Late by more than a period (a long I2C stall): skip ahead rather than burst frames out.
    if ((int32_t)(micros() - next_sample_us) > (int32_t)PERIOD_US) next_sample_us = micros() + PERIOD_US;
}
