// Checks a glTF 2.0 file before tinygltf reads it: tinygltf is lenient (it takes wrong types,
// leaves indices unchecked and reads past buffers for some), so everything Speculum reads is
// validated here first and reported at its JSON path, e.g.
// "meshes[0].primitives[0].attributes.POSITION: accessor -5 does not exist".
#pragma once

#include <cstddef>
#include <cstdint>
#include <string>
#include <string_view>
#include <vector>

namespace speculum::gltf {

// Resource bounds of model files (documented in docs/scene-format.md, "Model files").
inline constexpr std::size_t kMaxNodes = 1'000'000;        // nodes[] entries
inline constexpr std::size_t kMaxNodeDepth = 1024;         // root to deepest node
inline constexpr std::size_t kMaxParts = 1'000'000;        // drawn primitives (node × primitive)
inline constexpr std::size_t kMaxVertices = 1u << 24;      // 16,777,216 over a model's meshes
inline constexpr std::size_t kMaxTriangles = 1u << 24;     // 16,777,216 over a model's meshes
inline constexpr std::size_t kMaxTextureBytes = std::size_t(1) << 30;  // decoded RGBA, per model
inline constexpr std::size_t kMaxJsonDepth = 256;          // nesting of arrays and objects
inline constexpr std::size_t kMaxBuffers = 4096;           // buffers[] entries
inline constexpr std::uint64_t kMaxBufferBytes = std::uint64_t(2) << 30;  // byteLength of all buffers together
// Bytes of external files (buffers and images) handed to tinygltf in one import, a file named
// twice counted twice (it is read from disk once).
inline constexpr std::uint64_t kMaxExternalFileBytes = std::uint64_t(4) << 30;

// The parts of a .glb file (glTF 2.0 §4.4, "Binary glTF Layout").
struct GlbChunks {
    std::string_view json;
    std::size_t bin_size = 0;
    bool has_bin = false;
};

// Validates the 12-byte header and the chunk headers of a .glb against the file's size.
// Throws Error(file, "GLB header", reason).
GlbChunks checkGlbLayout(const std::vector<std::uint8_t>& bytes, const std::string& file);

// Parses the glTF JSON and checks the schema types, index references, ranges and the limits
// above for every object Speculum reads, and that external buffer files exist in `base_dir`.
// `glb` is null for a .gltf file. Throws Error(file, key, reason) with key the JSON path of the
// offending value.
void checkGltfJson(std::string_view json_text, const GlbChunks* glb, const std::string& file,
                   const std::string& base_dir);

// "1,234,567": byte counts in messages.
std::string withThousands(std::uint64_t n);

// Whether Speculum implements a glTF extension (those in extensionsRequired must be).
bool implementsExtension(const std::string& name);

}  // namespace speculum::gltf
