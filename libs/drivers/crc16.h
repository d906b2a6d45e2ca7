#pragma once

#include <cstddef>
#include <cstdint>

namespace cairn::drivers {

// CRC-16/CCITT-FALSE: polynomial 0x1021, initial value 0xFFFF, no reflection, no final
// XOR. Check value: crc16Ccitt("123456789") == 0x29B1.
uint16_t crc16Ccitt(const uint8_t* data, size_t size, uint16_t crc = 0xFFFF);

}  // namespace cairn::drivers
