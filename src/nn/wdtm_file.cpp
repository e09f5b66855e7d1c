#include "wdt/nn/wdtm_file.hpp"

#include <bit>
#include <cstring>

#include "wdt/core/error.hpp"
#include "wdt/core/file_io.hpp"

namespace wdt {
namespace {

static_assert(std::endian::native == std::endian::little,
              "the .wdtm reader copies little-endian floats directly; add byte swapping first");

std::uint32_t get_u32(std::string_view b, std::size_t at) {
  std::uint32_t v = 0;
  for (int i = 3; i >= 0; --i) v = (v << 8) | static_cast<unsigned char>(b[at + static_cast<std::size_t>(i)]);
  return v;
}
std::uint64_t get_u64(std::string_view b, std::size_t at) {
  std::uint64_t v = 0;
  for (int i = 7; i >= 0; --i) v = (v << 8) | static_cast<unsigned char>(b[at + static_cast<std::size_t>(i)]);
  return v;
}
void put_u32(std::string& out, std::uint32_t v) {
  for (int i = 0; i < 4; ++i) out += static_cast<char>((v >> (8 * i)) & 0xFFu);
}
void put_u64(std::string& out, std::uint64_t v) {
  for (int i = 0; i < 8; ++i) out += static_cast<char>((v >> (8 * i)) & 0xFFu);
}
std::size_t align_up(std::size_t n) { return (n + kWdtmDataAlign - 1) / kWdtmDataAlign * kWdtmDataAlign; }

}  // namespace

std::uint64_t wdtm_checksum(std::string_view bytes_before_checksum) {
  return hash64(bytes_before_checksum.data(), bytes_before_checksum.size(), kWdtmChecksumSeed);
}

WdtmContainer parse_wdtm_container(std::string_view b, const std::string& file) {
  if (b.size() < 4) throw Error(file, "header", "truncated: " + std::to_string(b.size()) + " bytes, not a .wdtm file");
  if (std::memcmp(b.data(), kWdtmMagic, 4) != 0) throw Error(file, "header.magic", "bad magic (expected \"WDTM\")");
  if (b.size() < kWdtmHeaderBytes)
    throw Error(file, "header", "truncated: " + std::to_string(b.size()) + " bytes, header needs 32");
  WdtmContainer c;
  c.version = get_u32(b, 4);
  if (c.version != kWdtmVersion)
    throw Error(file, "header.version", "unknown version " + std::to_string(c.version) +
                                            " (this runtime reads version " + std::to_string(kWdtmVersion) + ")");
  const std::uint32_t marker = get_u32(b, 8);
  if (marker == 0x04030201u) throw Error(file, "header.endianness", "big-endian file; only little-endian is supported");
  if (marker != kWdtmEndianMarker) throw Error(file, "header.endianness", "bad endianness marker");
  if (get_u32(b, 12) != 0) throw Error(file, "header.reserved", "must be 0");
  const std::uint64_t manifest_bytes = get_u64(b, 16);
  const std::uint64_t data_bytes = get_u64(b, 24);
  if (manifest_bytes > kWdtmMaxSectionBytes) throw Error(file, "header.manifest_bytes", "too large");
  if (data_bytes > kWdtmMaxSectionBytes) throw Error(file, "header.data_bytes", "too large");
  if (data_bytes % 4 != 0) throw Error(file, "header.data_bytes", "not a multiple of 4 (float32 data)");
  const std::size_t data_offset = align_up(kWdtmHeaderBytes + manifest_bytes);
  const std::size_t total = data_offset + data_bytes + 8;
  if (b.size() < total)
    throw Error(file, "file", "truncated: " + std::to_string(b.size()) + " bytes, header announces " +
                                  std::to_string(total));
  if (b.size() > total)
    throw Error(file, "file", std::to_string(b.size() - total) + " unexpected trailing bytes");
  const std::uint64_t stored = get_u64(b, total - 8);
  const std::uint64_t computed = wdtm_checksum(b.substr(0, total - 8));
  if (stored != computed)
    throw Error(file, "checksum", "mismatch (stored " + hex64(stored) + ", computed " + hex64(computed) +
                                      "): file is corrupt");
  for (std::size_t i = kWdtmHeaderBytes + manifest_bytes; i < data_offset; ++i)
    if (b[i] != 0) throw Error(file, "padding", "non-zero padding byte");
  c.manifest.assign(b.substr(kWdtmHeaderBytes, manifest_bytes));
  c.data.assign(b.substr(data_offset, data_bytes));
  return c;
}

std::string write_wdtm_container(std::string_view manifest, std::string_view data) {
  std::string out;
  const std::size_t data_offset = align_up(kWdtmHeaderBytes + manifest.size());
  out.reserve(data_offset + data.size() + 8);
  out.append(kWdtmMagic, 4);
  put_u32(out, kWdtmVersion);
  put_u32(out, kWdtmEndianMarker);
  put_u32(out, 0);
  put_u64(out, manifest.size());
  put_u64(out, data.size());
  out.append(manifest);
  out.append(data_offset - out.size(), '\0');
  out.append(data);
  put_u64(out, wdtm_checksum(out));
  return out;
}

}  // namespace wdt
