#pragma once
// Procedural solid texture: hashed-lattice value noise, so surfaces carry
// fine detail that stereo matching can lock onto. Evaluated at rest-frame
// positions, so texture moves with a cluster in the wind.

#include <cmath>
#include <cstdint>

namespace fvp::sim {

inline float latticeValue(std::int32_t x, std::int32_t y, std::int32_t z) {
  std::uint32_t h = static_cast<std::uint32_t>(x) * 0x8da6b343u ^
                    static_cast<std::uint32_t>(y) * 0xd8163841u ^
                    static_cast<std::uint32_t>(z) * 0xcb1ab31fu;
  h ^= h >> 13;
  h *= 0x5bd1e995u;
  h ^= h >> 15;
  return static_cast<float>(h & 0xffffu) * (1.0f / 65535.0f);
}

/// Smooth value noise in [0, 1] with unit lattice spacing.
inline float valueNoise(float x, float y, float z) {
  const float fx = std::floor(x), fy = std::floor(y), fz = std::floor(z);
  const auto ix = static_cast<std::int32_t>(fx), iy = static_cast<std::int32_t>(fy),
             iz = static_cast<std::int32_t>(fz);
  auto smooth = [](float t) { return t * t * (3.0f - 2.0f * t); };
  const float tx = smooth(x - fx), ty = smooth(y - fy), tz = smooth(z - fz);
  auto lerp = [](float a, float b, float t) { return a + (b - a) * t; };
  const float c00 = lerp(latticeValue(ix, iy, iz), latticeValue(ix + 1, iy, iz), tx);
  const float c10 = lerp(latticeValue(ix, iy + 1, iz), latticeValue(ix + 1, iy + 1, iz), tx);
  const float c01 = lerp(latticeValue(ix, iy, iz + 1), latticeValue(ix + 1, iy, iz + 1), tx);
  const float c11 =
      lerp(latticeValue(ix, iy + 1, iz + 1), latticeValue(ix + 1, iy + 1, iz + 1), tx);
  return lerp(lerp(c00, c10, ty), lerp(c01, c11, ty), tz);
}

/// Two octaves: features of `scale` metres and a third of that.
inline float solidTexture(float x, float y, float z, float scale) {
  const float s = 1.0f / scale;
  return 0.6f * valueNoise(x * s, y * s, z * s) +
         0.4f * valueNoise(x * s * 3.1f + 17.0f, y * s * 3.1f, z * s * 3.1f);
}

}  // namespace fvp::sim
