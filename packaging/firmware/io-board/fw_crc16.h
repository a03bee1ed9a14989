#pragma once
/// CRC-16/CCITT-FALSE (polynomial 0x1021, initial value 0xFFFF, no reflection, no final XOR), the
/// checksum of every IO-board frame. Check value: crc16Ccitt("123456789") == 0x29B1.
///
/// Plain C++11 without the standard library: this file is compiled by avr-gcc for the Uno and by
/// the host compiler for the firmware's unit tests and fuzz target.

#include <stddef.h>
#include <stdint.h>

namespace iofw {

/// Initial value of the running CRC.
const uint16_t kCrcInit = 0xFFFFu;

/// Folds one byte into the running CRC `crc`.
uint16_t crc16Update(uint16_t crc, uint8_t byte);

/// CRC of `length` bytes at `data`.
uint16_t crc16Ccitt(const char *data, size_t length);

} // namespace iofw
