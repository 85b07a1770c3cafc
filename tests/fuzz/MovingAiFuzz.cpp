// libFuzzer target: the MovingAI .map loader.
#include "GridCheck.h"
#include "kinonav/map/MapIO.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string path = kinonav::fuzz::writeScratch("grid.map", data, size);
  kinonav::fuzz::acceptOnlyInputError([&] { kinonav::fuzz::checkGrid(kinonav::loadMovingAiMap(path, 0.05)); });
  return 0;
}
