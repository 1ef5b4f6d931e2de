#include "io/crc32.hpp"

#include <zlib.h>

namespace houle {

// zlib's crc32_z is this CRC (the one of gzip and PNG), with the same chaining convention.
std::uint32_t crc32(const void* data, std::size_t n, std::uint32_t crc) {
  // zlib returns its initial value for a null buffer whatever `crc` is: no bytes, no change.
  if (n == 0) return crc;
  return static_cast<std::uint32_t>(
      crc32_z(static_cast<uLong>(crc), static_cast<const Bytef*>(data), static_cast<z_size_t>(n)));
}

} // namespace houle
