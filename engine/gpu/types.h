#pragma once
// Plain enums and small structs shared by the descriptors, named after the WebGPU dictionaries.
#include <cstdint>
#include <type_traits>

namespace specula::gpu {

// Bit-flag enums: BufferUsage::Vertex | BufferUsage::CopyDst, tested with has(flags, bit).
template <typename E>
concept FlagEnum = requires { E::None; } && std::is_enum_v<E>;
template <FlagEnum E> constexpr E operator|(E a, E b) {
  using U = std::underlying_type_t<E>;
  return E(U(a) | U(b));
}
template <FlagEnum E> constexpr E operator&(E a, E b) {
  using U = std::underlying_type_t<E>;
  return E(U(a) & U(b));
}
template <FlagEnum E> constexpr E operator~(E a) {
  using U = std::underlying_type_t<E>;
  return E(~U(a));
}
template <FlagEnum E> constexpr bool has(E flags, E bit) { return (flags & bit) == bit && bit != E::None; }

enum class BufferUsage : uint32_t {
  None = 0, MapRead = 1, MapWrite = 2, CopySrc = 4, CopyDst = 8, Index = 16, Vertex = 32,
  Uniform = 64, Storage = 128, Indirect = 256, QueryResolve = 512,
};
enum class TextureUsage : uint32_t {
  None = 0, CopySrc = 1, CopyDst = 2, TextureBinding = 4, StorageBinding = 8, RenderAttachment = 16,
};
enum class ShaderStage : uint32_t { None = 0, Vertex = 1, Fragment = 2, Compute = 4 };

struct Extent3d {
  uint32_t width = 1;
  uint32_t height = 1;
  uint32_t depth_or_array_layers = 1;
};
struct Origin3d {
  uint32_t x = 0, y = 0, z = 0;  // z is the array layer for 2D textures
};

enum class TextureDimension { D1, D2, D3 };
enum class TextureViewDimension { Undefined, D1, D2, D2Array, Cube, CubeArray, D3 };
enum class TextureAspect { All, DepthOnly, StencilOnly };

enum class AddressMode { ClampToEdge, Repeat, MirrorRepeat, ClampToBorder };
enum class FilterMode { Nearest, Linear };
enum class BorderColor { TransparentBlack, OpaqueBlack, OpaqueWhite };
enum class CompareFunction { Undefined, Never, Less, Equal, LessEqual, Greater, NotEqual, GreaterEqual, Always };

enum class LoadOp { Clear, Load };
enum class StoreOp { Store, Discard };

enum class PrimitiveTopology { PointList, LineList, LineStrip, TriangleList, TriangleStrip };
enum class FrontFace { Ccw, Cw };
enum class CullMode { None, Front, Back };
enum class IndexFormat { Uint16, Uint32 };
enum class VertexStepMode { Vertex, Instance };
enum class VertexFormat {
  Uint8x4, Unorm8x4, Uint32, Uint32x2, Uint32x4, Float32, Float32x2, Float32x3, Float32x4, Float16x2, Float16x4,
};
uint32_t vertex_format_size(VertexFormat format);

enum class BlendFactor { Zero, One, Src, OneMinusSrc, SrcAlpha, OneMinusSrcAlpha, Dst, OneMinusDst, DstAlpha, OneMinusDstAlpha };
enum class BlendOperation { Add, Subtract, ReverseSubtract, Min, Max };
enum class ColorWrites : uint32_t { None = 0, Red = 1, Green = 2, Blue = 4, Alpha = 8, All = 15 };

struct Color {
  double r = 0, g = 0, b = 0, a = 1;
};

}  // namespace specula::gpu
