// libFuzzer target: the ROS map_server loader. The input is the YAML text, a NUL byte, then the
// image bytes; both are written to the scratch folder as map.yaml and map.img (seeds say
// "image: map.img", the fuzzer may name anything).
#include "GridCheck.h"
#include "kinonav/map/MapIO.h"

#include <algorithm>

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::uint8_t* split = std::find(data, data + size, std::uint8_t{0});
  const std::size_t yamlSize = static_cast<std::size_t>(split - data);
  const std::size_t imageOffset = std::min(size, yamlSize + 1);
  kinonav::fuzz::writeScratch("map.img", data + imageOffset, size - imageOffset);
  const std::string yaml = kinonav::fuzz::writeScratch("map.yaml", data, yamlSize);
  kinonav::fuzz::acceptOnlyInputError([&] { kinonav::fuzz::checkGrid(kinonav::loadRosMap(yaml)); });
  return 0;
}
