#pragma once
// Compact encoding of claimed voxel keys for the radio: 21 bits per axis (offset binary) in one
// int64, 8 bytes per voxel instead of 12. Keys must lie in [-2^20, 2^20) on every axis (with
// 0.05 m voxels that is +/- 52 km).
#include <cstdint>
#include <vector>

#include "mapnbv/mapping/voxel_cloud.h"

namespace mapnbv {

constexpr std::int64_t kClaimKeyOffset = 1 << 20;

inline bool packableKey(const VoxelKey& k) {
  return (k.array() >= -kClaimKeyOffset).all() && (k.array() < kClaimKeyOffset).all();
}

inline std::int64_t packVoxelKey(const VoxelKey& k) {
  const std::uint64_t x = static_cast<std::uint64_t>(k.x() + kClaimKeyOffset);
  const std::uint64_t y = static_cast<std::uint64_t>(k.y() + kClaimKeyOffset);
  const std::uint64_t z = static_cast<std::uint64_t>(k.z() + kClaimKeyOffset);
  return static_cast<std::int64_t>((x << 42) | (y << 21) | z);
}

inline VoxelKey unpackVoxelKey(std::int64_t packed) {
  const std::uint64_t v = static_cast<std::uint64_t>(packed);
  const std::uint64_t mask = (1ULL << 21) - 1;
  return VoxelKey(static_cast<int>(static_cast<std::int64_t>((v >> 42) & mask) - kClaimKeyOffset),
                  static_cast<int>(static_cast<std::int64_t>((v >> 21) & mask) - kClaimKeyOffset),
                  static_cast<int>(static_cast<std::int64_t>(v & mask) - kClaimKeyOffset));
}

}  // namespace mapnbv
