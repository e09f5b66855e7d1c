#pragma once
/// The `.wdtm` container (docs/wdtm_format.md): a 32-byte little-endian header, a JSON manifest,
/// zero padding to a 16-byte boundary, raw float32 tensor data, and an xxHash64 checksum of
/// everything before it. This header knows the byte layout only; the manifest's meaning is
/// checked by load_model (wdt/nn/model.hpp).
#include <cstdint>
#include <string>
#include <string_view>

namespace wdt {

/// "WDTM" as the first four bytes of every file.
inline constexpr char kWdtmMagic[4] = {'W', 'D', 'T', 'M'};
/// The only format version this runtime reads and writes.
inline constexpr std::uint32_t kWdtmVersion = 1;
/// Endianness marker, stored as the little-endian bytes 04 03 02 01.
inline constexpr std::uint32_t kWdtmEndianMarker = 0x01020304u;
/// Header size in bytes; the manifest starts right after it.
inline constexpr std::size_t kWdtmHeaderBytes = 32;
/// The data section starts at a multiple of this many bytes from the start of the file.
inline constexpr std::size_t kWdtmDataAlign = 16;
/// Seed of the xxHash64 checksum.
inline constexpr std::uint64_t kWdtmChecksumSeed = 0;
/// Largest manifest or data section accepted (bytes), so a hostile header cannot ask for
/// absurd allocations.
inline constexpr std::uint64_t kWdtmMaxSectionBytes = std::uint64_t{1} << 30;

/// The two sections of a `.wdtm` file, byte for byte (no interpretation).
struct WdtmContainer {
  std::uint32_t version = kWdtmVersion;  ///< header version field
  std::string manifest;                  ///< UTF-8 JSON text
  std::string data;                      ///< raw little-endian float32 tensor bytes
};

/// Splits file bytes into sections, checking size, magic, version, endianness, padding and
/// checksum. `file` names the source in error messages. Throws wdt::Error
/// ("<file>: <field>: <problem>") on the first problem found.
WdtmContainer parse_wdtm_container(std::string_view bytes, const std::string& file);

/// Serialises sections into file bytes (header, padding and a fresh checksum).
std::string write_wdtm_container(std::string_view manifest, std::string_view data);

/// Checksum as stored in the file: xxHash64 (seed kWdtmChecksumSeed) of bytes [0, size).
std::uint64_t wdtm_checksum(std::string_view bytes_before_checksum);

}  // namespace wdt
