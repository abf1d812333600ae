// The one zlib function the container calls (crc32, for the section
// checksums), for the WebAssembly build: Debian's emscripten has no zlib in
// its sysroot, and its zlib port is downloaded at build time. Same signature
// and result as zlib's: the CRC-32 of ISO 3309 / ITU-T V.42 (polynomial
// 0xEDB88320 reflected), the value `crc` continued over `len` bytes.
#pragma once

using Bytef = unsigned char;
using uInt = unsigned int;
using uLong = unsigned long;

extern "C" uLong crc32(uLong crc, const Bytef* buf, uInt len);
