#pragma once
/// \file
/// The constant-control pieces the omni shots (OmniLineShot, OmniArcShot) are made of, and how they
/// are built: each body axis (forward acceleration ux, lateral uy, yaw acceleration alpha) is a
/// sequence of constant-acceleration phases (a QuantizedRamp, a brake, a hold); the pieces are the
/// intervals between the switching times of all three, each an exact OmniMotion primitive.

#include "kinonav/planning/QuantizedRamp.h"

#include <vector>

namespace kinonav {

struct OmniPiece {
  double u[3] = {0.0, 0.0, 0.0};  ///< body acceleration ux, uy and yaw acceleration alpha
  double duration = 0.0;          ///< [s], whole steps
};

/// One axis: constant accelerations over consecutive phases (0 after the last).
struct OmniAxisProfile {
  std::vector<RampPhase> phases;
  /// Acceleration at time \p t.
  double at(double t) const;
  /// Sum of the phases' durations.
  double duration() const;
  /// Appends a phase (none for a duration <= 0).
  void add(double duration, double acceleration);
};

/// Appends the phase that brakes velocity \p v to 0 within \p aMax in whole \p step s (none for
/// v = 0); false when it cannot (aMax <= 0 and v != 0).
bool appendBrake(double v, double aMax, double step, OmniAxisProfile& axis);

/// Appends control \p u held for \p duration, split into pieces of at most 1 s (whole steps when
/// the duration is a whole number of \p step s: nodes stay short, and the cubic Hermite samples of
/// OmniMotion::sampleBetween stay within a millimetre on arcs).
void appendSplit(const double* u, double duration, double step, std::vector<OmniPiece>& pieces);

/// Appends the pieces of the three axes (ux, uy, alpha) run together from time 0 to the end of
/// the longest. \p cuts, when given, is the buffer of the switching times (reused by a caller
/// that merges many times: no allocation per merge).
void appendMerged(const OmniAxisProfile& ux, const OmniAxisProfile& uy, const OmniAxisProfile& alpha, double step,
                  std::vector<OmniPiece>& pieces, std::vector<double>* cuts = nullptr);

/// The end state of \p pieces from \p x (OmniMotion::integrate piece by piece); \p end may alias \p x.
void endOfPieces(const double* x, const std::vector<OmniPiece>& pieces, double* end);

}  // namespace kinonav
