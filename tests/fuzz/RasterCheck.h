#pragma once
// Invariants of a decoded raster image (map layer's private RasterImage).

#include "FuzzSupport.h"
#include "../../src/map/RasterImage.h"
#include "kinonav/common/InputLimits.h"

namespace kinonav::fuzz {

inline void checkRaster(const detail::RasterImage& img) {
  if (img.width <= 0 || img.height <= 0) bug("image has a non-positive size");
  if (img.channels < 1 || img.channels > 4) bug("image has " + std::to_string(img.channels) + " channels");
  if (img.maxval == 0 || img.maxval > 65535) bug("image maxval out of range");
  if (static_cast<std::uint64_t>(img.width) * img.height > InputLimits::current().max_map_cells)
    bug("image larger than the map cell budget");
  if (img.samples.size() != static_cast<std::size_t>(img.width) * img.height * img.channels)
    bug("sample count does not match width x height x channels");
  for (const std::uint16_t s : img.samples)
    if (s > img.maxval) bug("sample above maxval");
}

}  // namespace kinonav::fuzz
