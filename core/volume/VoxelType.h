// SPDX-License-Identifier: MIT
#pragma once
// The scalar types a volume can hold. One component per voxel.
#include <cstddef>
#include <cstdint>
#include <optional>
#include <string_view>

namespace tessera::volume {

enum class VoxelType { UInt8, Int16, UInt16, Float32 };

constexpr std::size_t voxelSize(VoxelType t) {
  switch (t) {
    case VoxelType::UInt8: return 1;
    case VoxelType::Int16:
    case VoxelType::UInt16: return 2;
    case VoxelType::Float32: return 4;
  }
  return 0;
}

constexpr std::string_view voxelTypeName(VoxelType t) {
  switch (t) {
    case VoxelType::UInt8: return "uint8";
    case VoxelType::Int16: return "int16";
    case VoxelType::UInt16: return "uint16";
    case VoxelType::Float32: return "float32";
  }
  return "?";
}

inline std::optional<VoxelType> voxelTypeFromName(std::string_view n) {
  if (n == "uint8" || n == "u8") return VoxelType::UInt8;
  if (n == "int16" || n == "i16") return VoxelType::Int16;
  if (n == "uint16" || n == "u16") return VoxelType::UInt16;
  if (n == "float32" || n == "f32" || n == "float") return VoxelType::Float32;
  return std::nullopt;
}

template <typename T>
constexpr VoxelType voxelTypeOf();
template <>
constexpr VoxelType voxelTypeOf<std::uint8_t>() { return VoxelType::UInt8; }
template <>
constexpr VoxelType voxelTypeOf<std::int16_t>() { return VoxelType::Int16; }
template <>
constexpr VoxelType voxelTypeOf<std::uint16_t>() { return VoxelType::UInt16; }
template <>
constexpr VoxelType voxelTypeOf<float>() { return VoxelType::Float32; }

// Calls f(T{}) with the C++ type that holds voxels of type t: one switch, used wherever code is
// templated over the voxel type.
template <typename F>
decltype(auto) dispatchVoxelType(VoxelType t, F&& f) {
  switch (t) {
    case VoxelType::UInt8: return f(std::uint8_t{});
    case VoxelType::Int16: return f(std::int16_t{});
    case VoxelType::UInt16: return f(std::uint16_t{});
    case VoxelType::Float32: break;
  }
  return f(float{});
}

}  // namespace tessera::volume
