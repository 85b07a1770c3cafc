// libFuzzer target: the PGM decoder (P5/P2) of the map layer, fed bytes in memory.
#include "RasterCheck.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string bytes(reinterpret_cast<const char*>(data), size);
  kinonav::fuzz::acceptOnlyInputError([&] { kinonav::fuzz::checkRaster(kinonav::detail::decodePgm(bytes, "fuzz.pgm")); });
  return 0;
}
