#pragma once
// Invariants of a loaded occupancy grid.

#include "FuzzSupport.h"
#include "kinonav/map/GridGeometry.h"
#include "kinonav/map/OccupancyGrid.h"

namespace kinonav::fuzz {

inline void checkGrid(const OccupancyGrid& g) {
  if (g.width() <= 0 || g.height() <= 0) bug("grid has a non-positive size");
  if (g.cells().size() != static_cast<std::size_t>(g.width()) * g.height()) bug("cell count does not match the size");
  if (!(g.resolution() > 0.0)) bug("resolution is not positive");
  requireFinite(g.resolution(), "resolution");
  requireFinite(g.originX(), "origin x");
  requireFinite(g.originY(), "origin y");
  requireFinite(g.widthMeters(), "width in metres");
  requireFinite(g.heightMeters(), "height in metres");
  // Within the documented limits, so that every layer above can convert without overflow.
  if (checkGridGeometry(g.width(), g.height(), g.resolution(), g.originX(), g.originY()))
    bug("grid geometry outside GridGeometryLimits");
  if (g.originX() + g.widthMeters() > 2 * GridGeometryLimits::kMaxAbsOrigin) bug("grid extent is too large");
  for (const CellState c : g.cells())
    if (c != CellState::Free && c != CellState::Occupied && c != CellState::Unknown) bug("cell state out of range");
  if (g.count(CellState::Free) + g.count(CellState::Occupied) + g.count(CellState::Unknown) != g.cells().size())
    bug("cell counts do not add up");
}

}  // namespace kinonav::fuzz
