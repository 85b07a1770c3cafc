// libFuzzer target: the PNG reader (libpng) and the magic-byte dispatch of the map layer.
#include "RasterCheck.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string path = kinonav::fuzz::writeScratch("image.png", data, size);
  kinonav::fuzz::acceptOnlyInputError([&] { kinonav::fuzz::checkRaster(kinonav::detail::readRasterImage(path)); });
  return 0;
}
