# Builds the reference firmware with Debian's arduino-mk (arduino-core-avr): `make` here, or
# `make -C devices/firmware/swaylab-hx711 OBJDIR=/tmp/fw`. `make upload` flashes an Uno on
# /dev/ttyACM0 (MONITOR_PORT=... for another port).
BOARD_TAG    = uno
ARDUINO_LIBS = Wire EEPROM
OBJDIR      ?= build-$(BOARD_TAG)
# Debian 12's avr-gcc 5.4 defines DECIMAL_DIG for C99 but not for C++11, which the Arduino core's
# WString.cpp needs: give it the compiler's own value.
CPPFLAGS    += -DDECIMAL_DIG=__DECIMAL_DIG__
include /usr/share/arduino/Arduino.mk
