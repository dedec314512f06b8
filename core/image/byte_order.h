// Unsigned integers stored most significant byte first, as PNG, JPEG and
// GIMP pattern headers store them.
#pragma once

#include <cstdint>

namespace curio {

inline std::uint32_t big_endian16(const unsigned char* p) { return static_cast<std::uint32_t>(p[0]) << 8 | p[1]; }
inline std::uint32_t big_endian32(const unsigned char* p) { return big_endian16(p) << 16 | big_endian16(p + 2); }

}  // namespace curio
