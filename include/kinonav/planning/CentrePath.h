#pragma once
/// \file
/// The continuous centre test of Kinodynamic A*'s motions (paper §III, the hard constraint after
/// eq. 14, every point of the path, not only its samples): between two consecutive samples of a
/// motion the centre's path is valid when the clear discs of the two samples cover it, else when
/// every cell it can visit is valid (the chord's cells, widened by how far the path can bend away
/// from the chord). Both models' primitives and shots, and the guidance jumps, go through it.

#include <functional>

namespace kinonav {

class DoubleIntegratorValidityChecker;

/// How far a motion's centre path may leave the chord of two of its samples dt apart, per axis:
/// accel dt^2 / 8 (accel bounds |d^2 p / dt^2|), plus offset (the samples' own error).
struct ChordBend {
  double accel = 0.0;   ///< [m/s^2]
  double offset = 0.0;  ///< [m]
};

/// The state of a motion at time s [s] (x, y first).
using MotionStateAt = std::function<void(double s, double* x)>;

/// Largest widening [m] of a chord walk: a millimetre, or an eighth of a cell on finer maps.
double chordTolerance(double resolution);

/// The centre's path of a motion (states from \p stateAt, speed at most \p vmax, bend \p bend)
/// between its samples \p p0 at time \p s0 and \p p1 at s0 + \p dt, whose clear radii
/// (DoubleIntegratorValidityChecker::clearRadius) are \p r0 and \p r1, is valid at every point:
/// - vouched for by the discs when r0 + r1 > vmax dt + 2 sqrt(2) offset (a point at time s is within
///   vmax (s - s0) of the path at s0 and vmax (s0 + dt - s) of the path at s0 + dt);
/// - else split into k pieces with accel (dt / k)^2 / 8 <= chordTolerance, each piece's chord
///   widened by its bend and walked (DoubleIntegratorValidityChecker::centreSegmentValid); a
///   piece that fails is halved (its bend a quarter) up to four times before the path counts as
///   invalid, so that a path ending beside an invalid cell is not rejected for the widening alone.
/// Conservative: rejects only paths that come within the widening of an invalid cell.
bool centreIntervalValid(const DoubleIntegratorValidityChecker& checker, const double* p0, double r0, const double* p1,
                         double r1, double s0, double dt, double vmax, const ChordBend& bend,
                         const MotionStateAt& stateAt);

}  // namespace kinonav
