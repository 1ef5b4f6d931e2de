#pragma once
// CRC-32 (computed by zlib; ISO-HDLC / IEEE 802.3: reflected polynomial 0xEDB88320, initial value
// and final xor 0xFFFFFFFF), the checksum of checkpoint files. It detects every burst error of up
// to 32 bits and any truncation or corruption of a file with probability 1 - 2^-32. Its check
// value, the CRC of the nine bytes "123456789", is 0xCBF43926.
#include <cstddef>
#include <cstdint>
#include <string_view>

namespace houle {

/// CRC-32 of `n` bytes at `data`. To checksum a stream in pieces, pass the CRC of the previous
/// pieces as `crc`: crc32(b, nb, crc32(a, na)) == crc32 of a followed by b.
std::uint32_t crc32(const void* data, std::size_t n, std::uint32_t crc);

inline std::uint32_t crc32(std::string_view bytes, std::uint32_t crc = 0) {
  return crc32(bytes.data(), bytes.size(), crc);
}

} // namespace houle
