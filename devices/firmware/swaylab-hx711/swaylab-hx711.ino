// SwayLab reference firmware: a DIY force plate of four load cells on four HX711 amplifiers, with an
// optional MPU-6050 IMU, speaking SwayLab serial protocol version 2 (docs/serial-protocol.md).
// Wiring, parts and calibration: docs/firmware.md. Board: Arduino Uno or Nano (ATmega328P, 16 MHz).
//
// The four HX711 share one clock line, so that the four cells are read in the same conversion; each
// has its own data line. Their RATE pin is tied high: 80 conversions a second (the chip's own
// oscillator: the firmware measures the real rate at power-up and declares it). The MPU-6050, when
// one answers on I2C, is sampled at 50 Hz on the microcontroller's clock.
#include <EEPROM.h>
#include <Wire.h>

// ---- pins (docs/firmware.md, "Wiring")
const uint8_t kSck = 2;                     // shared HX711 clock (PD_SCK)
const uint8_t kDout[4] = {3, 4, 5, 6};      // HX711 data: tl, tr, bl, br (subject's view)
const char* const kCell[4] = {"tl", "tr", "bl", "br"};
// ---- the plate (docs/firmware.md, "Build"): the distances between the cells' centres [m]
const char* const kCells = "0.400x0.400";  // ap x ml
const long kBaud = 115200;
const float kImuRate = 50.0;  // [Hz]
const uint8_t kMpu = 0x68;

// ---- calibration, kept in EEPROM: offsets [counts] and gains [kg per count]
struct Calibration {
  uint32_t magic;
  long offset[4];
  float gain[4];
};
const uint32_t kMagic = 0x53574131;  // "SWA1"
Calibration cal;

float plateRate = 80.0;  // measured at power-up
bool imu = false;
bool streaming = false;
uint32_t seqP = 0, seqI = 0;
unsigned long startMicros = 0;
char line[320];  // the header with the IMU is about 250 characters
char command[24];
uint8_t commandLength = 0;

// ---- HX711: 24 bits, two's complement, MSB first; a 25th clock selects channel A at gain 128.
bool hxReady() {
  for (uint8_t i = 0; i < 4; ++i)
    if (digitalRead(kDout[i]) == HIGH) return false;
  return true;
}

void hxRead(long raw[4]) {
  long v[4] = {0, 0, 0, 0};
  // Interrupts stay on: the serial port's receive interrupt is a few µs, far below the 60 µs of a
  // high clock after which an HX711 powers down.
  for (uint8_t b = 0; b < 24; ++b) {
    digitalWrite(kSck, HIGH);
    delayMicroseconds(1);
    for (uint8_t i = 0; i < 4; ++i) v[i] = (v[i] << 1) | (digitalRead(kDout[i]) == HIGH ? 1 : 0);
    digitalWrite(kSck, LOW);
    delayMicroseconds(1);
  }
  digitalWrite(kSck, HIGH);  // the 25th pulse: channel A, gain 128, for the next conversion
  delayMicroseconds(1);
  digitalWrite(kSck, LOW);
  for (uint8_t i = 0; i < 4; ++i) raw[i] = (v[i] & 0x800000L) ? (v[i] | 0xFF000000L) : v[i];
}

// Averages n conversions of each cell (offsets removed when `zeroed`).
void hxAverage(uint16_t n, bool zeroed, float out[4]) {
  float sum[4] = {0, 0, 0, 0};
  long raw[4];
  for (uint16_t k = 0; k < n; ++k) {
    while (!hxReady()) {
    }
    hxRead(raw);
    for (uint8_t i = 0; i < 4; ++i) sum[i] += raw[i] - (zeroed ? cal.offset[i] : 0);
  }
  for (uint8_t i = 0; i < 4; ++i) out[i] = sum[i] / n;
}

// ---- MPU-6050: ±2 g (16384 counts/g), ±250 °/s (131 counts per °/s), low-pass 44 Hz.
void mpuWrite(uint8_t reg, uint8_t value) {
  Wire.beginTransmission(kMpu);
  Wire.write(reg);
  Wire.write(value);
  Wire.endTransmission();
}

bool mpuStart() {
  Wire.beginTransmission(kMpu);
  Wire.write(0x75);  // WHO_AM_I
  if (Wire.endTransmission(false) != 0) return false;
  if (Wire.requestFrom(kMpu, (uint8_t)1) != 1 || Wire.read() != 0x68) return false;
  mpuWrite(0x6B, 0x01);  // PWR_MGMT_1: awake, gyroscope X clock
  mpuWrite(0x1A, 0x03);  // CONFIG: digital low-pass 44 Hz
  mpuWrite(0x1B, 0x00);  // GYRO_CONFIG: ±250 °/s
  mpuWrite(0x1C, 0x00);  // ACCEL_CONFIG: ±2 g
  return true;
}

void mpuRead(int16_t v[7]) {
  Wire.beginTransmission(kMpu);
  Wire.write(0x3B);  // ACCEL_XOUT_H … GYRO_ZOUT_L
  Wire.endTransmission(false);
  Wire.requestFrom(kMpu, (uint8_t)14);
  for (uint8_t i = 0; i < 7; ++i) v[i] = (int16_t)((Wire.read() << 8) | Wire.read());
}

// ---- the protocol's lines: the payload, then *hh (the XOR of its bytes)
void sendLine(char* payload) {
  uint8_t x = 0;
  for (char* p = payload; *p; ++p) x ^= (uint8_t)*p;
  const char hex[] = "0123456789ABCDEF";
  Serial.print(payload);
  Serial.write('*');
  Serial.write(hex[x >> 4]);
  Serial.write(hex[x & 15]);
  Serial.write('\n');
}

void append(const char* s) {
  strncat(line, s, sizeof(line) - strlen(line) - 1);
}

void appendNumber(float v, uint8_t decimals) {
  char b[20];
  dtostrf(v, 0, decimals, b);
  // dtostrf prints "-0.000" for small negatives: the grammar allows it (a minus and digits).
  append(",");
  append(b);
}

void sendHeader() {
  line[0] = 0;
  append("#SWAYLAB,2,DEVICE=SwayLab-HX711 1.0,PLATE=");
  char b[16];
  dtostrf(plateRate, 0, 2, b);
  append(b);
  append(",PCH=tl[kg]:0.001;tr[kg]:0.001;bl[kg]:0.001;br[kg]:0.001,CELLS=");
  append(kCells);
  if (imu)
    append(",IMU=50,ICH=acc_ap[g]:0.00006;acc_ml[g]:0.00006;acc_v[g]:0.00006;"
           "gyro_ap[deg/s]:0.0076;gyro_ml[deg/s]:0.0076;gyro_v[deg/s]:0.0076");
  sendLine(line);
}

void sendPlate(const long raw[4]) {
  line[0] = 'P';
  ultoa(seqP++, line + 1, 10);
  for (uint8_t i = 0; i < 4; ++i) appendNumber((raw[i] - cal.offset[i]) * cal.gain[i], 3);
  sendLine(line);
}

void sendImu() {
  int16_t v[7];
  mpuRead(v);
  // The breakout worn with its x axis forward, y to the left, z up (docs/firmware.md): ap = x,
  // ml (right +) = −y, v = z; the forward lean turns about +y, the lean to the right about +x.
  line[0] = 'I';
  ultoa(seqI++, line + 1, 10);
  appendNumber(v[0] / 16384.0, 5);
  appendNumber(-v[1] / 16384.0, 5);
  appendNumber(v[2] / 16384.0, 5);
  appendNumber(v[5] / 131.0, 4);  // gyro y: the forward lean's rate
  appendNumber(v[4] / 131.0, 4);  // gyro x: the lean to the right's rate
  appendNumber(v[6] / 131.0, 4);  // gyro z: yaw
  sendLine(line);
}

// ---- calibration (docs/firmware.md, "Calibration"): z, m<kg>, c<1-4>, w; answers start with #CAL
float massKg = 0;
float placement[4][4];  // counts above zero of each cell, per placement of the mass
bool placed[4] = {false, false, false, false};

void calLine(const char* what) {
  line[0] = 0;
  append("#CAL,");
  append(what);
  sendLine(line);
}

// Gains g_i such that Σ_i g_i·c_ij = m for the four placements j: a 4×4 system, Gaussian elimination.
bool solveGains() {
  float a[4][5];
  for (uint8_t j = 0; j < 4; ++j) {
    for (uint8_t i = 0; i < 4; ++i) a[j][i] = placement[j][i];
    a[j][4] = massKg;
  }
  for (uint8_t c = 0; c < 4; ++c) {
    uint8_t p = c;
    for (uint8_t r = c + 1; r < 4; ++r)
      if (fabs(a[r][c]) > fabs(a[p][c])) p = r;
    if (fabs(a[p][c]) < 1.0) return false;  // placements too alike: move the mass over each cell
    for (uint8_t k = 0; k < 5; ++k) {
      const float t = a[c][k];
      a[c][k] = a[p][k];
      a[p][k] = t;
    }
    for (uint8_t r = 0; r < 4; ++r)
      if (r != c) {
        const float f = a[r][c] / a[c][c];
        for (uint8_t k = c; k < 5; ++k) a[r][k] -= f * a[c][k];
      }
  }
  for (uint8_t i = 0; i < 4; ++i) cal.gain[i] = a[i][4] / a[i][i];
  return true;
}

void handleCommand(const char* c) {
  if (strcmp(c, "?") == 0) {
    sendHeader();
  } else if (strcmp(c, "S") == 0) {
    sendHeader();
    seqP = seqI = 0;
    startMicros = micros();
    streaming = true;
  } else if (strcmp(c, "X") == 0) {
    streaming = false;
  } else if (strcmp(c, "T") == 0) {
    // reserved: the host tares in software
  } else if (!streaming && c[0] == 'z') {
    float zero[4];
    hxAverage(160, false, zero);  // 2 s, plate empty
    for (uint8_t i = 0; i < 4; ++i) cal.offset[i] = (long)zero[i];
    calLine("ZERO,OK");
  } else if (!streaming && c[0] == 'm') {
    massKg = atof(c + 1);
    calLine(massKg > 0 ? "MASS,OK" : "MASS,FAIL");
  } else if (!streaming && c[0] == 'c' && c[1] >= '1' && c[1] <= '4') {
    const uint8_t j = c[1] - '1';
    hxAverage(160, true, placement[j]);
    placed[j] = true;
    calLine("PLACEMENT,OK");
  } else if (!streaming && c[0] == 'w') {
    if (massKg > 0 && placed[0] && placed[1] && placed[2] && placed[3] && solveGains()) {
      cal.magic = kMagic;
      EEPROM.put(0, cal);
      calLine("SAVED,OK");
    } else {
      calLine("SAVED,FAIL");
    }
  }
}

void setup() {
  pinMode(kSck, OUTPUT);
  digitalWrite(kSck, LOW);
  for (uint8_t i = 0; i < 4; ++i) pinMode(kDout[i], INPUT);
  Serial.begin(kBaud);
  Wire.begin();
  Wire.setClock(400000);
  EEPROM.get(0, cal);
  if (cal.magic != kMagic)
    for (uint8_t i = 0; i < 4; ++i) cal.offset[i] = 0, cal.gain[i] = 1e-4;  // uncalibrated
  imu = mpuStart();
  // The HX711s' real rate: 80 conversions timed on the microcontroller's clock.
  long raw[4];
  while (!hxReady()) {
  }
  hxRead(raw);
  const unsigned long t0 = micros();
  for (uint8_t k = 0; k < 80; ++k) {
    while (!hxReady()) {
    }
    hxRead(raw);
  }
  plateRate = 80.0 * 1e6 / (float)(micros() - t0);
  sendHeader();  // once at power-up; then it waits for S
}

void loop() {
  while (Serial.available() > 0) {
    const char ch = (char)Serial.read();
    if (ch == '\n') {
      command[commandLength] = 0;
      if (commandLength > 0 && command[commandLength - 1] == '\r') command[commandLength - 1] = 0;
      handleCommand(command);
      commandLength = 0;
    } else if ((size_t)commandLength + 1 < sizeof(command)) {
      command[commandLength++] = ch;
    }
  }
  if (!streaming) return;
  if (hxReady()) {
    long raw[4];
    hxRead(raw);
    sendPlate(raw);
  }
  // IMU sample k is due at k / 50 s after S.
  if (imu && (long)(micros() - startMicros) >= (long)(seqI * (1e6 / kImuRate))) sendImu();
}
