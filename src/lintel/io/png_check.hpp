#pragma once
// A structural check of PNG files before they reach libpng, which prints its own "libpng
// error: ..." lines on stderr beside Lintel's one-line error when a file is corrupt.
#include <cstdint>
#include <filesystem>
#include <utility>
#include <vector>

namespace lintel::io {

/// True when `bytes` start with the 8-byte PNG signature.
bool hasPngSignature(const std::vector<unsigned char>& bytes);

/// Checks the chunk layout of a PNG file in memory: the signature, IHDR first with a valid size,
/// bit depth and colour type, every chunk inside the file with a matching CRC, no unknown
/// critical chunk, at least one IDAT (the first starting a zlib stream), and IEND. Throws
/// ParseError "file: not a readable image: corrupt PNG: ..." (or "truncated PNG: ...") naming
/// the chunk and its byte offset.
void checkPngStructure(const std::vector<unsigned char>& bytes, const std::filesystem::path& file);

/// Width and height from the IHDR of a PNG that passed checkPngStructure.
std::pair<std::uint32_t, std::uint32_t> pngDimensions(const std::vector<unsigned char>& bytes);

/// CRC-32 (ISO 3309, as PNG and zlib use) of `size` bytes.
std::uint32_t crc32(const unsigned char* data, std::size_t size, std::uint32_t crc = 0);

}  // namespace lintel::io
